// End-to-end from the command line: import → calibrate on the real ViSP Franka set against
// ViSP's reference, intrinsics on chessboard-13, target-pose on one image, exports, and the
// error paths (corrupt files, missing images) that must leave the session intact.
#include "CliTestSupport.h"
#include "geometry/Rotation.h"
#include "session/SessionExport.h"
#include "session/SessionJson.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

const std::string kData = HEW_DATASETS_DIR;

fs::path tempDir(const std::string& name) { return hew::testcli::tempDir("image", name); }

using hew::testcli::readJson;
using hew::testcli::readText;
using hew::testcli::run;

hew::geometry::Rigid3 fromTu(const json& j) {
  const auto t = j["t_m"].get<std::vector<double>>();
  const auto r = j["thetau_rad"].get<std::vector<double>>();
  return {hew::geometry::rotationFromRotationVector({r[0], r[1], r[2]}), {t[0], t[1], t[2]}};
}

hew::geometry::Rigid3 from16(const json& j) { return *hew::session::rigidFromJson16(j, "t"); }

// The ViSP set passes the default (statistical) thresholds: no tolerance is given.
const std::string kVispThresholds;

}  // namespace

TEST(ImagePipeline, VispFrankaMatchesTheReference) {
  const fs::path dir = tempDir("visp");
  const std::string session = (dir / "visp.json").string();
  ASSERT_EQ(run("import visp " + kData +
                "/visp-franka-eye-in-hand --setup eye-in-hand --target chessboard --cols 9 "
                "--rows 6 --square 0.0236 -o " +
                session),
            0);
  ASSERT_EQ(run("calibrate " + session + kVispThresholds + " --json " + (dir / "out.json").string(),
                (dir / "log.txt").string()),
            0)
      << readText(dir / "log.txt");
  const json out = readJson(dir / "out.json");
  const json ref = readJson(kData + "/visp-franka-eye-in-hand/reference.json");
  const auto refX = fromTu(ref["gripper_from_camera"]), refW = fromTu(ref["base_from_target"]);
  ASSERT_TRUE(out["selected_method"].is_string());
  int checked = 0;
  for (const auto& r : out["results"]) {
    if (!r["ok"].get<bool>()) continue;
    const auto x = from16(r["transforms"]["gripper_from_camera"]);
    const auto w = from16(r["transforms"]["base_from_target"]);
    const double rotDeg = hew::geometry::angleBetween(x.rotation(), refX.rotation()) * 180 / M_PI;
    const double transM = (x.translation() - refX.translation()).norm();
    std::printf(
        "%-18s X vs ViSP: %.4f deg %.2f mm; base_from_target vs ViSP: %.4f deg %.2f mm; residual "
        "%.4f deg %.3f mm\n",
        r["method"].get<std::string>().c_str(), rotDeg, transM * 1e3,
        hew::geometry::angleBetween(w.rotation(), refW.rotation()) * 180 / M_PI,
        (w.translation() - refW.translation()).norm() * 1e3,
        r["residuals"]["rotation_deg_mean"].get<double>(),
        r["residuals"]["translation_m_mean"].get<double>() * 1e3);
    EXPECT_LT(rotDeg, 1.0);
    EXPECT_LT(transM, 0.01);
    EXPECT_LT(hew::geometry::angleBetween(w.rotation(), refW.rotation()) * 180 / M_PI, 1.0);
    EXPECT_LT((w.translation() - refW.translation()).norm(), 0.01);
    if (r["method"] == out["selected_method"]) {
      EXPECT_LE(r["residuals"]["rotation_deg_mean"].get<double>(),
                ref["residual_mean"]["rotation_deg"].get<double>());
      EXPECT_LE(r["residuals"]["translation_m_mean"].get<double>(),
                ref["residual_mean"]["translation_m"].get<double>());
    }
    ++checked;
  }
  EXPECT_EQ(checked, 4);
  // The refinement lowers the image residuals of the pose-based solution.
  ASSERT_TRUE(out["refinement"]["ok"].get<bool>());
  std::printf("refinement: %.3f -> %.3f px\n",
              out["refinement"]["reprojection_px_rms_before"].get<double>(),
              out["refinement"]["reprojection_px_rms_after"].get<double>());
  EXPECT_LT(out["refinement"]["reprojection_px_rms_after"].get<double>(),
            out["refinement"]["reprojection_px_rms_before"].get<double>());
  // The result is in the session; exports round-trip.
  auto s = hew::session::loadSession(session);
  ASSERT_TRUE(s.hasValue());
  ASSERT_TRUE(s->result && s->result->report && s->result->report->selected >= 0);
  EXPECT_EQ(
      hew::handeye::methodName(
          s->result->report->results[static_cast<size_t>(s->result->report->selected)].method),
      out["selected_method"].get<std::string>());
  EXPECT_EQ(s->count(hew::session::SampleState::Detected), 8u);
  json selected;
  for (const auto& r : out["results"])
    if (r["method"] == out["selected_method"]) selected = r;
  const auto x = from16(selected["transforms"]["gripper_from_camera"]);
  ASSERT_EQ(run("export " + session + " --format ros-launch -o " + (dir / "x.launch").string()), 0);
  auto launch = hew::session::parseRosStaticTransformLaunch(readText(dir / "x.launch"));
  ASSERT_TRUE(launch.hasValue());
  EXPECT_LT((launch->matrix() - x.matrix()).norm(), 1e-9);
  ASSERT_EQ(run("export " + session + " --format urdf -o " + (dir / "x.urdf").string()), 0);
  auto urdf = hew::session::parseUrdfJoint(readText(dir / "x.urdf"));
  ASSERT_TRUE(urdf.hasValue());
  EXPECT_LT((urdf->matrix() - x.matrix()).norm(), 1e-9);
  ASSERT_EQ(run("export " + session + " --format opencv-yaml -o " + (dir / "x.yaml").string()), 0);
  auto yaml =
      hew::session::readOpenCvYamlTransform((dir / "x.yaml").string(), "gripper_from_camera");
  ASSERT_TRUE(yaml.hasValue());
  EXPECT_LT((yaml->matrix() - x.matrix()).norm(), 1e-12);
  // pose-csv → import csv → calibrate gives the same X; projection-csv feeds `solve`.
  ASSERT_EQ(run("export " + session + " --format pose-csv -o " + (dir / "cam.csv").string()), 0);
  ASSERT_EQ(
      run("import csv --robot-poses " + (dir / "cam_robot.csv").string() + " --camera-poses " +
          (dir / "cam.csv").string() + " -o " + (dir / "csv_session.json").string()),
      0);
  ASSERT_EQ(run("calibrate " + (dir / "csv_session.json").string() + kVispThresholds + " --json " +
                (dir / "csv_out.json").string()),
            0);
  for (const auto& r : readJson(dir / "csv_out.json")["results"])
    if (r["method"] == out["selected_method"])
      EXPECT_LT((from16(r["transforms"]["gripper_from_camera"]).matrix() - x.matrix()).norm(),
                1e-6);
  ASSERT_EQ(run("export " + session + " --format projection-csv -o " + (dir / "m.csv").string()),
            0);
  EXPECT_EQ(run("solve --robot-poses " + (dir / "m_robot.csv").string() +
                " --projection-matrices " + (dir / "m.csv").string()),
            0);
  ASSERT_EQ(run("export " + session + " --format moveit -o " + (dir / "m.json").string()), 0);
  ASSERT_EQ(run("import moveit " + (dir / "m.json").string() + " -o " +
                (dir / "m_session.json").string()),
            0);
  ASSERT_EQ(run("calibrate " + (dir / "m_session.json").string() + kVispThresholds + " --json " +
                (dir / "m_out.json").string()),
            0);
  const json m = readJson(dir / "m_out.json");
  for (const auto& r : m["results"])
    if (r["method"] == out["selected_method"])
      EXPECT_LT((from16(r["transforms"]["gripper_from_camera"]).matrix() - x.matrix()).norm(),
                1e-9);
}

TEST(ImagePipeline, SectorBasedDetectorGivesTheSameFrame) {
  const fs::path dir = tempDir("sb");
  const std::string session = (dir / "visp.json").string();
  ASSERT_EQ(run("import visp " + kData +
                "/visp-franka-eye-in-hand --target chessboard --cols 9 --rows 6 --square 0.0236 "
                "--detector sb -o " +
                session),
            0);
  ASSERT_EQ(run("calibrate " + session + kVispThresholds + " --no-refine --json " +
                (dir / "out.json").string()),
            0);
  const json out = readJson(dir / "out.json");
  const json ref = readJson(kData + "/visp-franka-eye-in-hand/reference.json");
  for (const auto& r : out["results"]) {
    const auto w = from16(r["transforms"]["base_from_target"]);
    EXPECT_LT(
        hew::geometry::angleBetween(w.rotation(), fromTu(ref["base_from_target"]).rotation()) *
            180 / M_PI,
        1.0);
    EXPECT_LT((w.translation() - fromTu(ref["base_from_target"]).translation()).norm(), 0.01);
  }
}

TEST(ImagePipeline, IntrinsicsAndTargetPoseCommands) {
  const fs::path dir = tempDir("intr");
  ASSERT_EQ(run("intrinsics " + kData +
                "/chessboard-13-intrinsics --target chessboard --cols 9 --rows 6 --square 0.025 "
                "--fix-aspect --subpix-window 11 --json " +
                (dir / "i.json").string() + " --save-ros " + (dir / "ros.yaml").string()),
            0);
  const json i = readJson(dir / "i.json");
  for (const char* k : {"fx", "fy", "cx", "cy", "k1", "k2", "p1", "p2", "k3", "rms_px"})
    EXPECT_TRUE(i.contains(k)) << k;
  EXPECT_LT(std::abs(i["fx"].get<double>() - 535.92) / 535.92, 0.005);
  EXPECT_LE(i["rms_px"].get<double>(), 0.44);
  const std::string image = kData + "/visp-franka-eye-in-hand/franka_image-1.png";
  ASSERT_EQ(run("target-pose " + image +
                " --target chessboard --cols 9 --rows 6 --square 0.0236 --intrinsics "
                "607.5931,607.5750,323.4628,243.2553 --json " +
                (dir / "p.json").string()),
            0);
  const json p = readJson(dir / "p.json");
  EXPECT_EQ(p["camera_from_target"].size(), 16u);
  EXPECT_EQ(p["corners"].get<int>(), 54);
  EXPECT_LT(p["reprojection_px_rms"].get<double>(), 0.5);
  EXPECT_FALSE(p["ambiguous"].get<bool>());
  EXPECT_EQ(p["solutions"].size(), 2u);
  // The intrinsics file written above works as --intrinsics too.
  EXPECT_EQ(run("target-pose " + kData +
                "/chessboard-13-intrinsics/chessboard-01.jpg --target chessboard --cols 9 --rows 6 "
                "--square 0.025 --intrinsics " +
                (dir / "ros.yaml").string()),
            0);
  // Bad input: exit 2 with a message.
  EXPECT_EQ(run("target-pose " + image +
                " --target chessboard --cols 9 --rows 6 --square 0.0236 --intrinsics 1,2"),
            2);
  EXPECT_EQ(run("target-pose /nonexistent.png --target chessboard --cols 9 --rows 6 --square 0.02 "
                "--intrinsics 600,600,320,240"),
            2);
  EXPECT_EQ(run("target-pose " + image +
                " --target hexagon --cols 9 --rows 6 --intrinsics 600,600,320,240"),
            2);
  // Wrong board size: not found, exit 1.
  EXPECT_EQ(
      run("target-pose " + image +
          " --target chessboard --cols 8 --rows 5 --square 0.02 --intrinsics 600,600,320,240"),
      1);
}

TEST(ImagePipeline, BadFilesGiveMessagesAndLeaveTheSessionIntact) {
  const fs::path dir = tempDir("bad");
  const std::string session = (dir / "s.json").string();
  ASSERT_EQ(
      run("import visp " + kData +
          "/visp-franka-eye-in-hand --target chessboard --cols 9 --rows 6 --square 0.0236 -o " +
          session),
      0);
  const std::string before = readText(session);
  // Unreadable pose files.
  std::ofstream(dir / "r.csv") << "id,tx,ty,tz,qx,qy,qz,qw\n1,0,0,zero,0,0,0,1\n";
  EXPECT_EQ(run("import csv --robot-poses " + (dir / "r.csv").string() + " --camera-poses " +
                    (dir / "r.csv").string() + " -o " + session,
                (dir / "log.txt").string()),
            2);
  EXPECT_NE(readText(dir / "log.txt").find("error"), std::string::npos);
  EXPECT_EQ(readText(session), before);
  const fs::path vdir = dir / "visp";
  fs::create_directories(vdir);
  std::ofstream(vdir / "franka_pose_rPe_1.yaml") << "rows: 6\ncols: 1\ndata: [1, 2]\n";
  EXPECT_EQ(run("import visp " + vdir.string() +
                " --target chessboard --cols 9 --rows 6 --square 0.02 -o " + session),
            2);
  EXPECT_EQ(readText(session), before);
  // A corrupt session: exit 2, the file untouched.
  std::ofstream(dir / "corrupt.json") << "{\"schema_version\": 1, \"samples\": [";
  const std::string corrupt = readText(dir / "corrupt.json");
  EXPECT_EQ(run("calibrate " + (dir / "corrupt.json").string()), 2);
  EXPECT_EQ(run("detect " + (dir / "corrupt.json").string()), 2);
  EXPECT_EQ(readText(dir / "corrupt.json"), corrupt);
  // Missing images: detect rejects those samples, keeps the others and their pairing.
  json j = json::parse(before);
  j["samples"][1]["image"] = "missing.png";
  std::ofstream(dir / "partial.json") << j.dump();
  std::string abs = (fs::path(kData) / "visp-franka-eye-in-hand").string();
  for (auto& x : j["samples"])
    if (x["image"] != "missing.png")
      x["image"] = abs + "/" + fs::path(x["image"].get<std::string>()).filename().string();
  std::ofstream(dir / "partial.json") << j.dump();
  EXPECT_EQ(run("detect " + (dir / "partial.json").string()), 0);
  auto s = hew::session::loadSession((dir / "partial.json").string());
  ASSERT_TRUE(s.hasValue());
  EXPECT_EQ(s->samples[1].state, hew::session::SampleState::Rejected);
  EXPECT_NE(s->samples[1].reason.find("not found"), std::string::npos);
  EXPECT_EQ(s->count(hew::session::SampleState::Detected), 7u);
  EXPECT_EQ(s->samples[2].id, "3");
}
