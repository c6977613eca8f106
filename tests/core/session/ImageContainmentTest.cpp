// Image paths from a session stay inside the session folder (review 2.1): `..` escapes,
// absolute paths and symlinks out are refused with the sample and the fix named, unless the
// caller allows them; a FIFO or device named like an image is refused without blocking.
#include "session/SessionImport.h"
#include "session/SessionPipeline.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <sys/stat.h>
#include <unistd.h>

namespace fs = std::filesystem;
using namespace hew;
using namespace hew::session;

namespace {

const fs::path kImage = fs::path(HEW_SOURCE_DIR) / "projects/synthetic-eye-in-hand/images/001.png";

struct Fixture {
  fs::path root, dir;
  std::string sessionPath;
  Session s;
};

Fixture makeSession(const std::string& name) {
  Fixture f;
  f.root =
      fs::temp_directory_path() / ("hew_containment_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(f.root);
  f.dir = f.root / "s";
  fs::create_directories(f.dir / "images");
  fs::copy_file(kImage, f.dir / "images/001.png");
  fs::copy_file(kImage, f.root / "outside.png");
  fs::create_symlink(f.root / "outside.png", f.dir / "images/link-out.png");
  fs::create_symlink("001.png", f.dir / "images/link-in.png");
  ::mkfifo((f.dir / "images/fifo.png").c_str(), 0600);
  f.sessionPath = (f.dir / "session.json").string();
  f.s.target = targets::TargetSpec{};
  f.s.target->cols = 9;
  f.s.target->rows = 6;
  auto add = [&](const std::string& id, const std::string& image) {
    Sample x;
    x.id = id;
    x.image = image;
    f.s.samples.push_back(x);
  };
  add("inside", "images/001.png");
  add("dotdot", "../outside.png");
  add("absolute", (f.root / "outside.png").string());
  add("link-out", "images/link-out.png");
  add("link-in", "images/link-in.png");
  add("fifo", "images/fifo.png");
  add("passwd", "../../../../../../../etc/passwd");
  return f;
}

const Sample& byId(const Session& s, const std::string& id) { return *s.find(id); }

}  // namespace

// Before: every one of these was opened (and the FIFO blocked detect forever).
TEST(ImageContainment, RefusesImagesOutsideTheSessionFolder) {
  Fixture f = makeSession("refuse");
  PipelineOptions o;
  o.threads = 1;
  PipelineReport r;
  NullProgress progress;
  ASSERT_TRUE(detectSession(f.s, f.sessionPath, o, r, progress, StopToken()));
  EXPECT_EQ(byId(f.s, "inside").state, SampleState::Detected);
  EXPECT_EQ(byId(f.s, "link-in").state, SampleState::Detected);
  for (const std::string id : {"dotdot", "absolute", "link-out", "passwd"}) {
    const Sample& x = byId(f.s, id);
    EXPECT_EQ(x.state, SampleState::Rejected) << id;
    EXPECT_NE(x.reason.find("sample " + id), std::string::npos) << x.reason;
    EXPECT_NE(x.reason.find("outside the session folder"), std::string::npos) << x.reason;
    EXPECT_NE(x.reason.find("--allow-outside-images"), std::string::npos) << x.reason;
  }
  const Sample& fifo = byId(f.s, "fifo");
  EXPECT_EQ(fifo.state, SampleState::Rejected);
  EXPECT_NE(fifo.reason.find("FIFO"), std::string::npos) << fifo.reason;
}

TEST(ImageContainment, AllowedWhenTheCallerSaysSo) {
  Fixture f = makeSession("allow");
  PipelineOptions o;
  o.threads = 1;
  o.allowOutsideImages = true;
  PipelineReport r;
  NullProgress progress;
  ASSERT_TRUE(detectSession(f.s, f.sessionPath, o, r, progress, StopToken()));
  for (const std::string id : {"inside", "dotdot", "absolute", "link-out", "link-in"})
    EXPECT_EQ(byId(f.s, id).state, SampleState::Detected) << id << ": " << byId(f.s, id).reason;
  // Non-regular files stay refused even then.
  EXPECT_EQ(byId(f.s, "fifo").state, SampleState::Rejected);
  EXPECT_EQ(byId(f.s, "passwd").state, SampleState::Rejected);
}

TEST(ImageContainment, ASessionFolderReachedThroughASymlinkStillContainsItsImages) {
  Fixture f = makeSession("via-link");
  fs::create_symlink(f.dir, f.root / "alias");
  EXPECT_TRUE(
      containedImage("inside", "images/001.png", (f.root / "alias/session.json").string(), false));
  EXPECT_FALSE(
      containedImage("x", "../outside.png", (f.root / "alias/session.json").string(), false));
}

// `import visp DIR -o elsewhere/s.json`: the user chose those images; the import records it
// and detection opens them. The same samples in a session without the note are refused.
TEST(ImageContainment, AnImportOfImagesElsewhereRecordsTheChoice) {
  const fs::path root =
      fs::temp_directory_path() / ("hew_containment_import_" + std::to_string(::getpid()));
  fs::remove_all(root);
  fs::create_directories(root);
  const std::string sessionPath = (root / "s.json").string();
  targets::TargetSpec board;
  board.cols = 9;
  board.rows = 6;
  board.squareSize = 0.0236;
  auto s = importVispFolder(std::string(HEW_DATASETS_DIR) + "/visp-franka-eye-in-hand", sessionPath,
                            handeye::Setup::EyeInHand, board);
  ASSERT_TRUE(s);
  EXPECT_TRUE(imagesOutsideAllowed(*s));
  PipelineOptions o;
  o.threads = 1;
  PipelineReport r;
  NullProgress progress;
  Session copy = *s;
  ASSERT_TRUE(detectSession(*s, sessionPath, o, r, progress, StopToken()));
  EXPECT_EQ(r.detected, s->samples.size());
  copy.notes = nlohmann::json::object();
  PipelineReport r2;
  ASSERT_TRUE(detectSession(copy, sessionPath, o, r2, progress, StopToken()));
  EXPECT_EQ(r2.detected, 0u);
  EXPECT_EQ(r2.rejected, copy.samples.size());
}
