#include "session/AtomicFile.h"

#include "session/PoseCsv.h"

#include <atomic>
#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <map>
#include <mutex>
#include <random>
#include <set>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

namespace hew::session {

namespace fs = std::filesystem;

struct FileLock::Held {
  int fd = -1;
  std::string lockPath;
  ~Held() {
    // Unlinked while still locked: a process that opened the old file finds, once it gets
    // the lock, that the path no longer names its file and retries (acquire).
    ::unlink(lockPath.c_str());
    ::close(fd);
  }
};

namespace {

std::atomic<detail::RenameFunction> renameFunction{&::rename};

// strerror_r (GNU: returns the text): strerror is not thread-safe.
std::string errnoText(int e) {
  char buffer[256];
  return ::strerror_r(e, buffer, sizeof buffer);
}

// The locks this process holds (re-entrant within the process) and the temporaries it is
// writing (never taken for stale ones). Both under one mutex.
std::mutex& registryMutex() {
  static std::mutex m;
  return m;
}
std::map<std::string, std::weak_ptr<FileLock::Held>>& heldLocks() {
  static std::map<std::string, std::weak_ptr<FileLock::Held>> m;
  return m;
}
std::set<std::string>& liveTemporaries() {
  static std::set<std::string> s;
  return s;
}

std::string absoluteNormal(const std::string& p) {
  std::error_code ec;
  const fs::path a = fs::absolute(fs::path(p), ec);
  return (ec ? fs::path(p) : a).lexically_normal().string();
}

fs::path folderOf(const fs::path& target) {
  return target.has_parent_path() ? target.parent_path() : fs::path(".");
}

std::string readPid(int fd) {
  char buf[32] = {};
  const ssize_t n = ::pread(fd, buf, sizeof buf - 1, 0);
  std::string s = n > 0 ? std::string(buf, static_cast<size_t>(n)) : std::string();
  while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
  return s;
}

bool writeAll(int fd, const std::string& content, int* err) {
  const char* p = content.data();
  size_t left = content.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, p, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      *err = errno;
      return false;
    }
    p += n;
    left -= static_cast<size_t>(n);
  }
  return true;
}

// One attempt at the lock file; `retry` is set when the path was replaced meanwhile.
Expected<std::shared_ptr<FileLock::Held>> lockOnce(const std::string& target,
                                                   const std::string& lockPath, bool* retry) {
  *retry = false;
  const int fd = ::open(lockPath.c_str(), O_RDWR | O_CREAT | O_NOFOLLOW | O_CLOEXEC, 0644);
  if (fd < 0)
    return Status::ioError("cannot create the lock file '" + lockPath + "' for '" + target +
                           "': " + errnoText(errno) + " (is the folder writable?)");
  struct stat st {};
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    ::close(fd);
    return Status::ioError("the lock file '" + lockPath + "' is not a regular file: remove it");
  }
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    const int e = errno;
    const std::string pid = readPid(fd);
    ::close(fd);
    if (e == EWOULDBLOCK)
      return Status::ioError("'" + target + "' is in use by another process" +
                             (pid.empty() ? std::string() : " (pid " + pid + ")") +
                             ": wait for it to finish, or close the other program, and retry");
    return Status::ioError("cannot lock '" + lockPath + "': " + errnoText(e));
  }
  struct stat now {};
  if (::stat(lockPath.c_str(), &now) != 0 || now.st_ino != st.st_ino || now.st_dev != st.st_dev) {
    ::close(fd);
    *retry = true;
    return Status::ioError("the lock file '" + lockPath + "' keeps being replaced");
  }
  const std::string pid = std::to_string(::getpid()) + "\n";
  int err = 0;
  if (::ftruncate(fd, 0) != 0 || !writeAll(fd, pid, &err)) {
    // The pid is only for the message of a second writer; the lock itself holds.
  }
  auto held = std::make_shared<FileLock::Held>();
  held->fd = fd;
  held->lockPath = lockPath;
  return held;
}

struct TempFile {
  int fd = -1;
  std::string path;
  std::string key;  // absoluteNormal(path): its entry in liveTemporaries()
};

Expected<TempFile> createTemporary(const fs::path& target) {
  static std::mt19937_64 rng{std::random_device{}()};
  static std::mutex rngMutex;
  const std::string stem = "." + target.filename().string() + ".";
  for (int attempt = 0; attempt < 100; ++attempt) {
    uint64_t r = 0;
    {
      const std::lock_guard<std::mutex> g(rngMutex);
      r = rng();
    }
    char suffix[17];
    std::snprintf(suffix, sizeof suffix, "%012llx",
                  static_cast<unsigned long long>(r & 0xffffffffffffULL));
    const std::string p = (folderOf(target) / (stem + suffix + ".tmp")).string();
    // Registered as live *before* it exists, under the mutex removeStaleTemporaries() holds
    // while it removes: another thread's clean-up can never take it for a killed save's
    // leftover (the race lost a save in one of a few hundred concurrent writes).
    const std::lock_guard<std::mutex> g(registryMutex());
    const std::string key = absoluteNormal(p);
    liveTemporaries().insert(key);
    const int fd = ::open(p.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
    if (fd >= 0) return TempFile{fd, p, key};
    const int e = errno;
    liveTemporaries().erase(key);
    if (e != EEXIST)
      return Status::ioError("cannot write a temporary file next to '" + target.string() +
                             "': " + errnoText(e) + " (is the folder writable?)");
  }
  return Status::ioError("cannot find a free temporary name next to '" + target.string() + "'");
}

bool isStreamPath(const std::string& p) {
  return p == "/dev/stdout" || p == "/dev/stderr" || p.rfind("/dev/fd/", 0) == 0 ||
         p.rfind("/proc/self/fd/", 0) == 0;
}

// Character devices, FIFOs and /dev/stdout-like paths: written in place, appending (a
// redirected stdout keeps what the program printed before).
Status writeThrough(const std::string& path, const std::string& content) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_APPEND | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) {
    if (errno == ENXIO)
      return Status::ioError("cannot write '" + path + "': it is a FIFO that no process reads");
    return Status::ioError("cannot write '" + path + "': " + errnoText(errno));
  }
  const int flags = ::fcntl(fd, F_GETFL);
  if (flags >= 0) ::fcntl(fd, F_SETFL, flags & ~O_NONBLOCK);
  int err = 0;
  const bool ok = writeAll(fd, content, &err);
  ::close(fd);
  if (!ok) return Status::ioError("writing '" + path + "' failed: " + errnoText(err));
  return Status::ok();
}

enum class TargetKind { Absent, Regular, WriteThrough };

Expected<TargetKind> classifyTarget(const std::string& path, mode_t* mode) {
  struct stat l {};
  if (::lstat(path.c_str(), &l) != 0) {
    if (errno == ENOENT) return TargetKind::Absent;
    return Status::ioError("cannot write '" + path + "': " + errnoText(errno));
  }
  *mode = l.st_mode;
  if (S_ISREG(l.st_mode)) return TargetKind::Regular;
  if (S_ISCHR(l.st_mode) || S_ISFIFO(l.st_mode)) return TargetKind::WriteThrough;
  if (S_ISDIR(l.st_mode))
    return Status::ioError("cannot write '" + path + "': it is a folder (give a file name)");
  if (S_ISLNK(l.st_mode)) {
    struct stat s {};
    const bool resolved = ::stat(path.c_str(), &s) == 0;
    if (isStreamPath(path) || (resolved && (S_ISCHR(s.st_mode) || S_ISFIFO(s.st_mode))))
      return TargetKind::WriteThrough;
    std::error_code ec;
    const fs::path to = fs::read_symlink(path, ec);
    return Status::ioError("refusing to write '" + path + "': it is a symbolic link" +
                           (ec ? std::string() : " to '" + to.string() + "'") +
                           "; save to the file itself, or remove the link");
  }
  return Status::ioError("cannot write '" + path +
                         "': it is not a regular file (a block device or a socket)");
}

Status fail(TempFile& t, Status st) {
  if (t.fd >= 0) ::close(t.fd);
  t.fd = -1;
  ::unlink(t.path.c_str());
  return st;
}

Status replaceWith(const std::string& path, const std::string& content, bool keepMode,
                   mode_t mode) {
  const fs::path target(path);
  auto tmp = createTemporary(target);
  if (!tmp) return tmp.status();
  TempFile t = *tmp;  // registered as live by createTemporary()
  struct Forget {
    std::string p;
    ~Forget() {
      const std::lock_guard<std::mutex> g(registryMutex());
      liveTemporaries().erase(p);
    }
  } forget{t.key};
  int err = 0;
  if (keepMode && ::fchmod(t.fd, mode & 07777) != 0) err = errno;
  if (err != 0)
    return fail(
        t, Status::ioError("cannot set the permissions of '" + t.path + "': " + errnoText(err)));
  if (!writeAll(t.fd, content, &err))
    return fail(t, Status::ioError("writing '" + t.path + "' failed: " + errnoText(err) +
                                   (err == ENOSPC ? " (disk full)" : "")));
  if (::fsync(t.fd) != 0)
    return fail(t, Status::ioError("cannot flush '" + t.path + "' to disk: " + errnoText(errno)));
  const int closed = ::close(t.fd);
  t.fd = -1;
  if (closed != 0)
    return fail(t, Status::ioError("writing '" + t.path + "' failed: " + errnoText(errno)));
  if (renameFunction.load()(t.path.c_str(), path.c_str()) != 0) {
    err = errno;  // kept before the cleanup can overwrite it
    return fail(t, Status::ioError("cannot replace '" + path + "': " + errnoText(err)));
  }
  // The rename is durable once the folder is flushed. A failure here (a file system that
  // cannot fsync folders) does not undo the save, so it is not reported.
  const int dir = ::open(folderOf(target).c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dir >= 0) {
    ::fsync(dir);
    ::close(dir);
  }
  return Status::ok();
}

}  // namespace

detail::RenameFunction detail::setRenameForTest(RenameFunction f) {
  return renameFunction.exchange(f ? f : &::rename);
}

std::string lockPathFor(const std::string& target) {
  const fs::path t(target);
  return (folderOf(t) / ("." + t.filename().string() + ".lock")).string();
}

Expected<FileLock> FileLock::acquire(const std::string& target) {
  const std::string lockPath = absoluteNormal(lockPathFor(target));
  std::shared_ptr<Held> held;
  {
    const std::lock_guard<std::mutex> g(registryMutex());
    held = heldLocks()[lockPath].lock();
    for (int attempt = 0; !held && attempt < 5; ++attempt) {
      bool retry = false;
      auto h = lockOnce(target, lockPath, &retry);
      if (h) {
        held = std::move(*h);
        heldLocks()[lockPath] = held;
      } else if (!retry) {
        return h.status();
      }
    }
  }
  if (!held)
    return Status::ioError("cannot lock '" + target + "': its lock file keeps being replaced");
  // Built outside the registry mutex: a FileLock's destructor takes it.
  FileLock lock;
  lock.held_ = std::move(held);
  return lock;
}

FileLock::~FileLock() {
  // Released under the registry mutex, so that no thread of this process sees the entry
  // expired while the lock file is still locked.
  if (!held_) return;
  const std::lock_guard<std::mutex> g(registryMutex());
  held_.reset();
}

FileLock& FileLock::operator=(FileLock&& other) noexcept {
  if (this != &other) {
    std::shared_ptr<Held> old;
    {
      const std::lock_guard<std::mutex> g(registryMutex());
      old = std::move(held_);
      held_ = std::move(other.held_);
      old.reset();
    }
  }
  return *this;
}

int removeStaleTemporaries(const std::string& target) {
  auto lock = FileLock::acquire(target);
  if (!lock) return 0;
  const fs::path t(target);
  const std::string name = t.filename().string();
  const std::string prefix = "." + name + ".", legacy = "." + name + ".tmp";
  int removed = 0;
  std::error_code ec;
  for (fs::directory_iterator it(folderOf(t), ec), end; !ec && it != end; it.increment(ec)) {
    const std::string f = it->path().filename().string();
    const bool ours = f == legacy || (f.size() > prefix.size() + 4 && f.rfind(prefix, 0) == 0 &&
                                      f.compare(f.size() - 4, 4, ".tmp") == 0);
    if (!ours) continue;
    std::error_code ec2;
    if (!fs::is_regular_file(fs::symlink_status(it->path(), ec2))) continue;
    // Checked and removed under the registry mutex (see createTemporary()).
    const std::lock_guard<std::mutex> g(registryMutex());
    if (liveTemporaries().count(absoluteNormal(it->path().string()))) continue;
    if (fs::remove(it->path(), ec2)) ++removed;
  }
  return removed;
}

Status writeFileAtomically(const std::string& path, const std::string& content) {
  mode_t mode = 0;
  auto kind = classifyTarget(path, &mode);
  if (!kind) return kind.status();
  if (*kind == TargetKind::WriteThrough) return writeThrough(path, content);
  auto lock = FileLock::acquire(path);
  if (!lock) return lock.status();
  removeStaleTemporaries(path);
  // Classified again under the lock: another process may have changed the target meanwhile.
  kind = classifyTarget(path, &mode);
  if (!kind) return kind.status();
  if (*kind == TargetKind::WriteThrough) return writeThrough(path, content);
  return replaceWith(path, content, *kind == TargetKind::Regular, mode);
}

}  // namespace hew::session
