// `simulate` then `calibrate` from the command line, against the written ground truth, for
// both setups; with the intrinsics left out, calibrate computes them from the images.
#include "geometry/Rotation.h"
#include "session/SessionJson.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

int run(const std::string& args) {
  const int rc = std::system((std::string(HEW_CLI_EXE) + " " + args + " >/dev/null 2>&1").c_str());
  return WEXITSTATUS(rc);
}

json readJson(const fs::path& p) {
  std::ifstream f(p);
  return json::parse(f);
}

void checkAgainstTruth(const fs::path& dir, const std::string& key, double maxDeg, double maxM) {
  const json out = readJson(dir / "out.json"), truth = readJson(dir / "ground_truth.json");
  const auto t = *hew::session::rigidFromJson16(truth[key], key);
  for (const auto& r : out["results"]) {
    ASSERT_TRUE(r["ok"].get<bool>());
    const auto x = *hew::session::rigidFromJson16(r["transforms"][key], key);
    EXPECT_LT(hew::geometry::angleBetween(x.rotation(), t.rotation()) * 180 / M_PI, maxDeg)
        << r["method"];
    EXPECT_LT((x.translation() - t.translation()).norm(), maxM) << r["method"];
  }
}

}  // namespace

TEST(SimulateCommand, BothSetupsCalibrateToTheTruth) {
  for (const std::string setup : {"eye-in-hand", "eye-to-hand"}) {
    const fs::path dir = fs::temp_directory_path() / ("hew_app_sim_" + setup);
    fs::remove_all(dir);
    ASSERT_EQ(run("simulate -o " + dir.string() + " --setup " + setup +
                  " --samples 12 --blur 1.0 --noise 4 --robot-noise-mm 0.1 --robot-noise-deg 0.01 "
                  "--seed 3"),
              0);
    EXPECT_TRUE(fs::exists(dir / "images" / "001.png"));
    ASSERT_EQ(run("calibrate " + (dir / "session.json").string() + " --json " +
                  (dir / "out.json").string()),
              0);
    checkAgainstTruth(dir, setup == "eye-in-hand" ? "gripper_from_camera" : "base_from_camera", 0.1,
                      0.001);
  }
}

TEST(SimulateCommand, IntrinsicsFromTheSessionImages) {
  const fs::path dir = fs::temp_directory_path() / "hew_app_sim_nointr";
  fs::remove_all(dir);
  ASSERT_EQ(run("simulate -o " + dir.string() +
                " --samples 15 --blur 0.8 --noise 2 --no-intrinsics --seed 5"),
            0);
  ASSERT_EQ(run("calibrate " + (dir / "session.json").string() + " --json " +
                (dir / "out.json").string()),
            0);
  const json out = readJson(dir / "out.json"), truth = readJson(dir / "ground_truth.json");
  EXPECT_EQ(out["camera"]["source"], "calibrated");
  EXPECT_NEAR(out["camera"]["fx"].get<double>(), truth["camera"]["fx"].get<double>(), 3.0);
  checkAgainstTruth(dir, "gripper_from_camera", 0.2, 0.002);
  EXPECT_EQ(run("simulate -o " + dir.string() + " --samples 2"), 2);
}

// The committed sample sessions calibrate (on a copy) to their ground truth.
TEST(SimulateCommand, ProjectsSamplesCalibrate) {
  for (const std::string setup : {"eye-in-hand", "eye-to-hand"}) {
    const fs::path src = fs::path(HEW_SOURCE_DIR) / "projects" / ("synthetic-" + setup);
    ASSERT_TRUE(fs::exists(src / "session.json")) << src;
    const fs::path dir = fs::temp_directory_path() / ("hew_app_project_" + setup);
    fs::remove_all(dir);
    fs::copy(src, dir, fs::copy_options::recursive);
    ASSERT_EQ(run("calibrate " + (dir / "session.json").string() + " --json " +
                  (dir / "out.json").string()),
              0);
    checkAgainstTruth(dir, setup == "eye-in-hand" ? "gripper_from_camera" : "base_from_camera", 0.1,
                      0.001);
  }
}
