// A ViSP pose file of nested YAML aliases (review D5: 0.5 KB that expand to 10⁹ numbers ran
// for > 240 s at 4.6 GB) is refused at once; a MoveIt file likewise.
#include "session/SessionImport.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

namespace fs = std::filesystem;
using namespace hew;

namespace {

std::string aliasBomb(const std::string& key) {
  std::string y = "a0: &a0 [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]\n";
  for (int k = 1; k <= 9; ++k) {
    const std::string p = "*a" + std::to_string(k - 1);
    y += "a" + std::to_string(k) + ": &a" + std::to_string(k) + " [" + p + "," + p + "," + p + "," +
         p + "," + p + "," + p + "," + p + "," + p + "," + p + "," + p + "]\n";
  }
  return y + key + ": *a9\n";
}

}  // namespace

TEST(YamlAliasBomb, VispPoseFileIsRefused) {
  const fs::path d = fs::temp_directory_path() / ("hew_yaml_bomb_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  std::ofstream(d / "pose_rPe_1.yaml") << aliasBomb("data");
  auto s = session::importVispFolder(d.string(), (d / "s.json").string(), handeye::Setup::EyeInHand,
                                     targets::TargetSpec{});
  ASSERT_FALSE(s);
  EXPECT_NE(s.status().message().find("aliases"), std::string::npos) << s.status().message();
  EXPECT_NE(s.status().message().find("pose_rPe_1.yaml"), std::string::npos);
}

TEST(YamlAliasBomb, MoveItSamplesAreRefused) {
  const fs::path d = fs::temp_directory_path() / ("hew_yaml_bomb_m_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  std::string y = aliasBomb("bomb");
  y += "samples:\n  - effector_wrt_world: *a9\n    object_wrt_sensor: *a9\n";
  std::ofstream(d / "m.yaml") << y;
  auto s = session::importMoveItSamples((d / "m.yaml").string(), handeye::Setup::EyeInHand);
  ASSERT_FALSE(s);
  EXPECT_NE(s.status().message().find("aliases"), std::string::npos) << s.status().message();
}
