// The atomic writer (review D4): planted symlinks, devices, concurrent writers, errno in the
// message, temporaries removed on every path and stale ones cleaned.
#include "session/AtomicFile.h"
#include "session/PoseCsv.h"
#include "session/SessionImport.h"
#include "session/SessionJson.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <sstream>
#include <string>
#include <sys/stat.h>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>
#include <vector>

namespace fs = std::filesystem;
using hew::Status;
using hew::session::FileLock;
using hew::session::writeFileAtomically;

namespace {

fs::path freshDir(const std::string& name) {
  fs::path p =
      fs::temp_directory_path() / ("hew_atomic_test_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void spit(const fs::path& p, const std::string& s) { std::ofstream(p, std::ios::binary) << s; }

// Everything in `dir` but the names given.
std::vector<std::string> leftovers(const fs::path& dir, const std::vector<std::string>& keep) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string f = e.path().filename().string();
    if (std::find(keep.begin(), keep.end(), f) == keep.end()) out.push_back(f);
  }
  return out;
}

}  // namespace

TEST(AtomicFile, WritesAndLeavesNothingBehind) {
  const fs::path d = freshDir("plain");
  ASSERT_TRUE(writeFileAtomically((d / "s.json").string(), "one\n"));
  ASSERT_TRUE(writeFileAtomically((d / "s.json").string(), "two\n"));
  EXPECT_EQ(slurp(d / "s.json"), "two\n");
  EXPECT_TRUE(leftovers(d, {"s.json"}).empty());
}

TEST(AtomicFile, KeepsThePermissionsOfTheFileItReplaces) {
  const fs::path d = freshDir("mode");
  spit(d / "s.json", "old");
  ::chmod((d / "s.json").c_str(), 0600);
  ASSERT_TRUE(writeFileAtomically((d / "s.json").string(), "new"));
  struct stat st {};
  ASSERT_EQ(::stat((d / "s.json").c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0600u);
}

// Before: `.s.json.tmp -> victim.txt` was followed, the victim overwritten and s.json left
// as a symlink to it.
TEST(AtomicFile, NeverFollowsAPlantedSymlinkAtTheOldTemporaryName) {
  const fs::path d = freshDir("planted");
  spit(d / "victim.txt", "precious\n");
  fs::create_symlink(d / "victim.txt", d / ".s.json.tmp");
  ASSERT_TRUE(writeFileAtomically((d / "s.json").string(), "session\n"));
  EXPECT_EQ(slurp(d / "victim.txt"), "precious\n");
  EXPECT_FALSE(fs::is_symlink(d / "s.json"));
  EXPECT_EQ(slurp(d / "s.json"), "session\n");
}

// Before: the symlink was replaced by a regular file.
TEST(AtomicFile, RefusesATargetThatIsASymlinkToAFile) {
  const fs::path d = freshDir("link");
  spit(d / "real.json", "real\n");
  fs::create_symlink(d / "real.json", d / "s.json");
  const auto st = writeFileAtomically((d / "s.json").string(), "new\n");
  ASSERT_FALSE(st);
  EXPECT_NE(st.message().find("symbolic link"), std::string::npos) << st.message();
  EXPECT_TRUE(fs::is_symlink(d / "s.json"));
  EXPECT_EQ(slurp(d / "real.json"), "real\n");
  EXPECT_TRUE(leftovers(d, {"s.json", "real.json"}).empty());
}

TEST(AtomicFile, RefusesAFolder) {
  const fs::path d = freshDir("folder");
  fs::create_directory(d / "s.json");
  const auto st = writeFileAtomically((d / "s.json").string(), "x");
  ASSERT_FALSE(st);
  EXPECT_NE(st.message().find("folder"), std::string::npos) << st.message();
}

// A device-like target (a FIFO here: creating a device node needs root) is written through,
// not replaced by a regular file (before: replaced, and /dev/null replaced as root).
TEST(AtomicFile, WritesThroughAFifoInsteadOfReplacingIt) {
  const fs::path d = freshDir("fifo");
  const fs::path f = d / "out.json";
  ASSERT_EQ(::mkfifo(f.c_str(), 0600), 0);
  std::string got;
  std::thread reader([&] { got = slurp(f); });
  // Wait for the reader to open its end, so that the write-through does not find no reader.
  Status st;
  for (int i = 0; i < 200; ++i) {
    st = writeFileAtomically(f.string(), "through\n");
    if (st) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  reader.join();
  ASSERT_TRUE(st) << st.message();
  EXPECT_EQ(got, "through\n");
  EXPECT_TRUE(fs::is_fifo(f));
  EXPECT_TRUE(leftovers(d, {"out.json"}).empty());
}

TEST(AtomicFile, AFifoWithoutReaderIsAnErrorNotAHang) {
  const fs::path d = freshDir("fifo0");
  const fs::path f = d / "out.json";
  ASSERT_EQ(::mkfifo(f.c_str(), 0600), 0);
  const auto st = writeFileAtomically(f.string(), "x");
  ASSERT_FALSE(st);
  EXPECT_NE(st.message().find("FIFO"), std::string::npos) << st.message();
}

TEST(AtomicFile, WritesThroughDevNull) {
  EXPECT_TRUE(writeFileAtomically("/dev/null", "discarded\n"));
  EXPECT_TRUE(fs::is_character_file("/dev/null"));
}

// Before: "cannot replace 'race.json': Success" (the rename's errno overwritten).
TEST(AtomicFile, AFailedRenameKeepsItsErrnoAndRemovesTheTemporary) {
  const fs::path d = freshDir("errno");
  // A read-only folder: the first step that fails must say why (errno text, never
  // "Success") and leave no temporary or lock file.
  fs::create_directory(d / "ro");
  spit(d / "ro" / "s.json", "old");
  ::chmod((d / "ro").c_str(), 0500);
  // Skipped as root (CI and this machine run as root): root writes into a 0500 folder, so
  // the failure cannot be provoked this way; the rename-errno hook test covers the message.
  if (::geteuid() == 0) GTEST_SKIP() << "root ignores folder permissions";
  const auto st = writeFileAtomically((d / "ro" / "s.json").string(), "new");
  ::chmod((d / "ro").c_str(), 0700);
  ASSERT_FALSE(st);
  EXPECT_EQ(st.message().find("Success"), std::string::npos) << st.message();
  EXPECT_NE(st.message().find("Permission denied"), std::string::npos) << st.message();
  EXPECT_EQ(slurp(d / "ro" / "s.json"), "old");
  EXPECT_TRUE(leftovers(d / "ro", {"s.json"}).empty());
}

// Before: "cannot replace 'race.json': Success" (the rename's errno overwritten by the
// cleanup); the concurrent-writer test below also failed on it.
TEST(AtomicFile, AFailedRenameReportsItsOwnErrno) {
  const fs::path d = freshDir("rename");
  spit(d / "s.json", "old");
  const auto old = hew::session::detail::setRenameForTest([](const char*, const char*) {
    errno = EXDEV;
    return -1;
  });
  const auto st = writeFileAtomically((d / "s.json").string(), "new");
  hew::session::detail::setRenameForTest(old);
  ASSERT_FALSE(st);
  EXPECT_NE(st.message().find("cannot replace"), std::string::npos) << st.message();
  EXPECT_NE(st.message().find(std::strerror(EXDEV)), std::string::npos) << st.message();
  EXPECT_EQ(slurp(d / "s.json"), "old");
  EXPECT_TRUE(leftovers(d, {"s.json"}).empty());
}

TEST(AtomicFile, RemovesStaleTemporariesOfAKilledSave) {
  const fs::path d = freshDir("stale");
  spit(d / ".s.json.tmp", "old-style leftover");
  spit(d / ".s.json.0123456789ab.tmp", "leftover");
  spit(d / ".other.json.0123456789ab.tmp", "not ours");
  ASSERT_TRUE(writeFileAtomically((d / "s.json").string(), "new"));
  EXPECT_FALSE(fs::exists(d / ".s.json.tmp"));
  EXPECT_FALSE(fs::exists(d / ".s.json.0123456789ab.tmp"));
  EXPECT_TRUE(fs::exists(d / ".other.json.0123456789ab.tmp"));
}

// Two processes: while one holds the session's lock, the other's save is refused with a
// clear message and the file is left as it was.
TEST(AtomicFile, ASecondProcessGetsInUse) {
  const fs::path d = freshDir("inuse");
  const std::string target = (d / "s.json").string();
  ASSERT_TRUE(writeFileAtomically(target, "first"));
  int toParent[2], toChild[2];
  ASSERT_EQ(::pipe(toParent), 0);
  ASSERT_EQ(::pipe(toChild), 0);
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    auto lock = FileLock::acquire(target);
    const char c = lock ? 'y' : 'n';
    (void)!::write(toParent[1], &c, 1);
    char go = 0;
    (void)!::read(toChild[0], &go, 1);
    ::_exit(0);
  }
  char c = 0;
  ASSERT_EQ(::read(toParent[0], &c, 1), 1);
  ASSERT_EQ(c, 'y');
  const auto st = writeFileAtomically(target, "second");
  (void)!::write(toChild[1], "x", 1);
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_FALSE(st);
  EXPECT_NE(st.message().find("in use by another process (pid " + std::to_string(pid)),
            std::string::npos)
      << st.message();
  EXPECT_EQ(slurp(d / "s.json"), "first");
  // Released with the other process: the save goes through, and no lock file stays.
  ASSERT_TRUE(writeFileAtomically(target, "third"));
  EXPECT_EQ(slurp(d / "s.json"), "third");
  EXPECT_TRUE(leftovers(d, {"s.json"}).empty());
}

// Many writers at once (threads of one process and forked processes): every file is one
// writer's complete content, never a mix, and every failure says "in use".
TEST(AtomicFile, ConcurrentWritersNeverMixAndFailClearly) {
  const fs::path d = freshDir("race");
  const std::string target = (d / "race.json").string();
  const std::string a(200000, 'a'), b(200000, 'b');
  std::vector<pid_t> kids;
  for (int k = 0; k < 4; ++k) {
    const pid_t pid = ::fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      int bad = 0;
      for (int i = 0; i < 20; ++i) {
        const auto st = writeFileAtomically(target, k % 2 ? a : b);
        if (!st && st.message().find("in use by another process") == std::string::npos) ++bad;
      }
      ::_exit(bad);
    }
    kids.push_back(pid);
  }
  // Threads of one process share its lock and write at once: one thread's clean-up of stale
  // temporaries must never take another's live one (it did, about one run in 45 under load:
  // "cannot replace 'race.json': No such file or directory").
  std::vector<std::thread> threads;
  std::atomic<int> unclear{0};
  std::mutex firstMutex;
  std::string first;
  for (int k = 0; k < 3; ++k)
    threads.emplace_back([&, k] {
      for (int i = 0; i < 60; ++i) {
        const auto st = writeFileAtomically(target, k % 2 ? a : b);
        if (!st && st.message().find("in use by another process") == std::string::npos) {
          ++unclear;
          const std::lock_guard<std::mutex> g(firstMutex);
          if (first.empty()) first = st.message();
        }
      }
    });
  for (auto& t : threads) t.join();
  for (pid_t p : kids) {
    int status = 0;
    ::waitpid(p, &status, 0);
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "unclear failures in a child";
  }
  EXPECT_EQ(unclear.load(), 0) << first;
  const std::string got = slurp(target);
  EXPECT_TRUE(got == a || got == b);
  EXPECT_TRUE(leftovers(d, {"race.json"}).empty());
}

TEST(AtomicFile, OpeningASessionRemovesStaleTemporaries) {
  const fs::path d = freshDir("open");
  hew::session::Session s;
  ASSERT_TRUE(hew::session::saveSession((d / "session.json").string(), s));
  spit(d / ".session.json.a1b2c3d4e5f6.tmp", "killed save");
  ASSERT_TRUE(hew::session::openSession(d.string()));
  EXPECT_FALSE(fs::exists(d / ".session.json.a1b2c3d4e5f6.tmp"));
  EXPECT_TRUE(leftovers(d, {"session.json"}).empty());
}
