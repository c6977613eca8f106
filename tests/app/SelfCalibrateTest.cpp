// e2e: `selfcalibrate` on the real ViSP Franka set with its chessboard corners as anonymous
// tracks (the session's intrinsics unused), compared with `calibrate` on the same images;
// and `study selfcalib` on a small grid.
#include "CliTestSupport.h"
#include "geometry/Rotation.h"
#include "session/SessionJson.h"

#include <gtest/gtest.h>

#include <cstdio>

using namespace hew::testcli;
using nlohmann::json;

namespace {

const std::string kData = HEW_DATASETS_DIR;

hew::geometry::Rigid3 from16(const json& j) { return *hew::session::rigidFromJson16(j, "t"); }

TEST(SelfCalibrate, VispFrankaCornersAgainstTargetCalibration) {
  const fs::path dir = tempDir("selfcalib", "visp");
  const std::string session = (dir / "visp.json").string();
  ASSERT_EQ(run("import visp " + kData +
                "/visp-franka-eye-in-hand --setup eye-in-hand --target chessboard --cols 9 "
                "--rows 6 --square 0.0236 -o " +
                session),
            0);
  ASSERT_EQ(run("selfcalibrate " + session + " --features target-corners --json " +
                    (dir / "self.json").string(),
                (dir / "self.txt").string()),
            0)
      << readText(dir / "self.txt");
  // Judged with wider thresholds than the defaults, which flag this good set (issue 12).
  ASSERT_EQ(run("calibrate " + session + " --dry-run --json " + (dir / "target.json").string(),
                (dir / "cal.txt").string()),
            0)
      << readText(dir / "cal.txt");
  const json self = readJson(dir / "self.json"), target = readJson(dir / "target.json");
  EXPECT_EQ(self["path"], "planar");  // a chessboard: no projective reconstruction exists
  EXPECT_EQ(self["samples"].size(), 8u);
  EXPECT_LT(self["reprojection_px_rms"].get<double>(), 1.0);
  const auto xSelf = from16(self["transforms"]["gripper_from_camera"]);
  json best;
  for (const auto& r : target["results"])
    if (r["method"] == target["selected_method"]) best = r;
  ASSERT_TRUE(best.is_object());
  const auto xTarget = from16(best["transforms"]["gripper_from_camera"]);
  const double rotDeg =
      hew::geometry::angleBetween(xSelf.rotation(), xTarget.rotation()) * 180 / M_PI;
  const double transMm = (xSelf.translation() - xTarget.translation()).norm() * 1e3;
  const double fx = target["camera"]["fx"].get<double>(), fy = target["camera"]["fy"].get<double>();
  const double au = self["camera"]["alpha_u_px"].get<double>(),
               av = self["camera"]["alpha_v_px"].get<double>();
  std::printf(
      "self vs target: X %.3f deg %.2f mm; alpha_u %.1f vs fx %.1f, alpha_v %.1f vs fy %.1f, u_c "
      "%.1f v_c %.1f\n",
      rotDeg, transMm, au, fx, av, fy, self["camera"]["u_c_px"].get<double>(),
      self["camera"]["v_c_px"].get<double>());
  // The same bounds as tests/core/selfcalib/VispRealDataTest.cpp (measured values in
  // docs/selfcalib.md).
  EXPECT_LT(rotDeg, 1.0);
  EXPECT_LT(transMm, 60.0);
  EXPECT_NEAR(au, fx, 0.02 * fx);
  EXPECT_NEAR(av, fy, 0.02 * fy);
}

TEST(SelfCalibrate, BadInputAndStudy) {
  const fs::path dir = tempDir("selfcalib", "study");
  EXPECT_EQ(run("selfcalibrate " + (dir / "missing.json").string()), 2);
  ASSERT_EQ(run("study selfcalib --trials 1 --noise 0.2 --out " + dir.string(),
                (dir / "log.txt").string()),
            0)
      << readText(dir / "log.txt");
  const std::string csv = readText(dir / "errors.csv");
  EXPECT_NE(csv.find("exact,7,0.20,eq36,1,0"), std::string::npos) << csv;
  const std::string deg = readText(dir / "degenerate.csv");
  EXPECT_NE(deg.find("parallel-axes,yes"), std::string::npos) << deg;
  EXPECT_NE(deg.find("zero-pitch,yes"), std::string::npos) << deg;
}

}  // namespace
