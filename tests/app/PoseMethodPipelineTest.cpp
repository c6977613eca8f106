// calibrate --pose-method: the thesis pose methods of core/pose (chapter 4) in the image
// pipeline, on the real ViSP Franka set, against the OpenCV solvePnP path.
#include "CliTestSupport.h"
#include "geometry/Rotation.h"
#include "session/SessionJson.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

const std::string kData = HEW_DATASETS_DIR;

using hew::testcli::readJson;
using hew::testcli::readText;
using hew::testcli::run;

hew::geometry::Rigid3 from16(const json& j) { return *hew::session::rigidFromJson16(j, "t"); }

// The ViSP set passes the default (statistical) thresholds: no tolerance is given.
const std::string kVispThresholds;

}  // namespace

TEST(PoseMethodPipeline, ParaperspectiveRefinedAgreesWithOpenCv) {
  const fs::path dir = fs::temp_directory_path() / "hew_app_pose_method";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string cv = (dir / "cv.json").string(), pp = (dir / "pp.json").string();
  ASSERT_EQ(run("import visp " + kData +
                "/visp-franka-eye-in-hand --setup eye-in-hand --target chessboard --cols 9 "
                "--rows 6 --square 0.0236 -o " +
                cv),
            0);
  ASSERT_EQ(run("calibrate " + cv + kVispThresholds + " --json " + (dir / "cv_out.json").string(),
                (dir / "cv_log.txt").string()),
            0)
      << readText(dir / "cv_log.txt");
  fs::copy_file(cv, pp);  // the same detections: only the pose method differs
  ASSERT_EQ(
      run("calibrate " + pp + kVispThresholds + " --pose-method paraperspective-refined --json " +
              (dir / "pp_out.json").string(),
          (dir / "pp_log.txt").string()),
      0)
      << readText(dir / "pp_log.txt");
  const json a = readJson(dir / "cv_out.json"), b = readJson(dir / "pp_out.json");
  std::map<std::string, hew::geometry::Rigid3> xa;
  for (const auto& r : a["results"])
    if (r["ok"].get<bool>())
      xa[r["method"].get<std::string>()] = from16(r["transforms"]["gripper_from_camera"]);
  int compared = 0;
  for (const auto& r : b["results"]) {
    if (!r["ok"].get<bool>() || !xa.count(r["method"].get<std::string>())) continue;
    const auto x = from16(r["transforms"]["gripper_from_camera"]);
    const auto& y = xa[r["method"].get<std::string>()];
    const double deg = hew::geometry::angleBetween(x.rotation(), y.rotation()) * 180 / M_PI;
    const double mm = (x.translation() - y.translation()).norm() * 1e3;
    std::printf("%-18s paraperspective-refined vs opencv: %.6f deg %.6f mm\n",
                r["method"].get<std::string>().c_str(), deg, mm);
    EXPECT_LT(deg, 0.1);
    EXPECT_LT(mm, 1.0);
    ++compared;
  }
  EXPECT_EQ(compared, 4);
  // Every sample's pose record names the method that gave it; the reprojection errors agree.
  auto sa = hew::session::loadSession(cv), sb = hew::session::loadSession(pp);
  ASSERT_TRUE(sa.hasValue());
  ASSERT_TRUE(sb.hasValue());
  ASSERT_EQ(sa->samples.size(), sb->samples.size());
  const json jb = readJson(pp);
  int withPose = 0;
  for (const auto& e : jb["samples"]) {
    if (!e.contains("pose")) continue;
    EXPECT_EQ(e["pose"]["method"], "paraperspective-refined") << e["id"];
    EXPECT_FALSE(e["pose"].contains("fallback")) << e["id"];
    ++withPose;
  }
  EXPECT_EQ(withPose, 8);
  for (size_t i = 0; i < sa->samples.size(); ++i) {
    const auto& p = sa->samples[i].pose;
    const auto& q = sb->samples[i].pose;
    ASSERT_EQ(p.has_value(), q.has_value());
    if (!p) continue;
    EXPECT_EQ(p->method, "opencv");
    std::printf("sample %s: opencv %.5f px, paraperspective-refined %.5f px\n",
                sa->samples[i].id.c_str(), p->reprojectionRmsPx, q->reprojectionRmsPx);
    EXPECT_NEAR(p->reprojectionRmsPx, q->reprojectionRmsPx, 1e-3);
  }
  for (const auto& e : b["samples"])
    if (e.contains("reprojection_px_rms")) EXPECT_EQ(e["pose_method"], "paraperspective-refined");
  // A method name the pipeline does not know is bad input.
  EXPECT_EQ(run("calibrate " + pp + kVispThresholds + " --dry-run --pose-method posit"), 2);
}
