// Intrinsics I/O round trips, calibration on the real chessboard-13 set against OpenCV's
// reference, target poses with IPPE's two solutions, projection matrices (Faugeras–Toscani,
// normalised DLT, RQ decomposition).
#include "camera/CameraIntrinsics.h"
#include "camera/IntrinsicCalibration.h"
#include "camera/IntrinsicsIo.h"
#include "camera/ProjectionMatrix.h"
#include "camera/TargetPose.h"
#include "geometry/Rotation.h"
#include "targets/TargetDetector.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>

using namespace hew;
using namespace hew::camera;
namespace fs = std::filesystem;

namespace {

CameraIntrinsics sampleIntrinsics() {
  CameraIntrinsics c;
  c.width = 640;
  c.height = 480;
  c.fx = 610.5;
  c.fy = 608.25;
  c.cx = 321.5;
  c.cy = 242.75;
  c.model = DistortionModel::RadialTangential;
  c.distortion = {-0.12, 0.05, 0.001, -0.0005, 0.01};
  return c;
}

void expectSame(const CameraIntrinsics& a, const CameraIntrinsics& b) {
  EXPECT_EQ(a.width, b.width);
  EXPECT_EQ(a.height, b.height);
  EXPECT_NEAR(a.fx, b.fx, 1e-9);
  EXPECT_NEAR(a.fy, b.fy, 1e-9);
  EXPECT_NEAR(a.cx, b.cx, 1e-9);
  EXPECT_NEAR(a.cy, b.cy, 1e-9);
  EXPECT_EQ(a.model, b.model);
  ASSERT_EQ(a.distortion.size(), b.distortion.size());
  for (size_t k = 0; k < a.distortion.size(); ++k)
    EXPECT_NEAR(a.distortion[k], b.distortion[k], 1e-12);
}

fs::path tempDir() {
  fs::path p = fs::temp_directory_path() / "hew_camera_test";
  fs::create_directories(p);
  return p;
}

geometry::Rigid3 randomPose(std::mt19937& rng, double distance) {
  std::uniform_real_distribution<double> u(-1, 1);
  const Eigen::Vector3d axis(u(rng), u(rng), u(rng));
  const Eigen::Matrix3d r = geometry::rotationFromAxisAngle(axis, 0.5 * std::abs(u(rng)));
  return {r, Eigen::Vector3d(0.05 * u(rng), 0.05 * u(rng), distance)};
}

}  // namespace

TEST(IntrinsicsIo, RoundTripsEveryFormat) {
  const CameraIntrinsics c = sampleIntrinsics();
  const fs::path dir = tempDir();
  for (const char* name : {"cam.yaml", "cam.xml"}) {
    ASSERT_TRUE(saveIntrinsicsOpenCv((dir / name).string(), c).isOk());
    auto back = loadIntrinsics((dir / name).string());
    ASSERT_TRUE(back.hasValue()) << back.status().toString();
    expectSame(c, *back);
  }
  ASSERT_TRUE(saveRosCameraInfo((dir / "ros.yaml").string(), c).isOk());
  auto ros = loadIntrinsics((dir / "ros.yaml").string());
  ASSERT_TRUE(ros.hasValue()) << ros.status().toString();
  expectSame(c, *ros);
}

// Fuzz finding (tests/fuzz/regressions/fuzz_intrinsics_file): an OpenCV matrix whose size is
// garbage made FileStorage allocate 48 GB before anything was checked; a huge declared size
// (and a size that does not match its data) is refused before OpenCV reads the matrix.
TEST(IntrinsicsIo, AMatrixOfAbsurdSizeIsRefusedBeforeItIsRead) {
  const std::string head =
      "%YAML:1.0\n---\nimage_width: 640\nimage_height: 480\ncamera_matrix: !!opencv-matrix\n";
  const std::string data = "   dt: d\n   data: [ 600., 0., 320., 0., 600., 240., 0., 0., 1. ]\n";
  for (const std::string size :
       {"   rows: 3\n   cols: \xff\xff\xff\xff\xff\xff\xff\xff\x33\n",
        "   rows: 300000\n   cols: 300000\n", "   rows: 3\n   cols: 4\n"}) {
    const fs::path p = tempDir() / "absurd.yaml";
    std::ofstream(p) << head << size << data;
    auto c = camera::loadIntrinsics(p.string(), camera::IntrinsicsFormat::OpenCv);
    ASSERT_FALSE(c.hasValue()) << size;
    EXPECT_NE(c.status().message().find("is not a 3x3 matrix"), std::string::npos)
        << c.status().message();
  }
}

TEST(IntrinsicsIo, ReadsTheVispCameraFileAndRejectsJunk) {
  auto v =
      loadIntrinsics(std::string(HEW_DATASETS_DIR) + "/visp-franka-eye-in-hand/franka_camera.xml");
  ASSERT_TRUE(v.hasValue()) << v.status().toString();
  EXPECT_NEAR(v->fx, 607.5931396484375, 1e-9);
  EXPECT_NEAR(v->fy, 607.574951171875, 1e-9);
  EXPECT_NEAR(v->cx, 323.46282958984375, 1e-9);
  EXPECT_NEAR(v->cy, 243.25529479980469, 1e-9);
  EXPECT_EQ(v->model, DistortionModel::None);
  EXPECT_EQ(v->width, 640);
  const fs::path junk = tempDir() / "junk.yaml";
  std::ofstream(junk) << "hello: [1, 2\n";
  auto bad = loadIntrinsics(junk.string());
  EXPECT_FALSE(bad.hasValue());
  EXPECT_FALSE(loadIntrinsics((tempDir() / "missing.yaml").string()).hasValue());
  EXPECT_FALSE(intrinsicsFromList("600,600,320").hasValue());
  EXPECT_FALSE(intrinsicsFromList("600,600,320,x").hasValue());
  auto ok = intrinsicsFromList("600,601,320,240,-0.1,0.01,0,0,0.001");
  ASSERT_TRUE(ok.hasValue());
  EXPECT_EQ(ok->model, DistortionModel::RadialTangential);
  EXPECT_DOUBLE_EQ(ok->distortion[4], 0.001);
}

// Issue 4: fixed aspect ratio, k1 k2 p1 p2 k3 on chessboard-13: fx within 0.5 % of OpenCV's
// 535.92 and RMS <= 0.44 px. The reference was made by OpenCV's calibration sample, whose
// cornerSubPix half window is 11 px: with that window we reproduce it; our default window
// (a third of the corner spacing) gives a lower RMS and an fx 0.5 % lower.
namespace {
Expected<IntrinsicCalibrationResult> calibrateChessboard13(int halfWindow) {
  targets::TargetSpec spec;
  spec.rows = 6;
  spec.cols = 9;
  spec.squareSize = 0.025;
  targets::DetectOptions d;
  d.subPixHalfWindow = halfWindow;
  auto det = targets::TargetDetector::create(spec, d);
  EXPECT_TRUE(det.hasValue());
  std::vector<targets::TargetDetection> dets;
  for (int i = 1; i <= 13; ++i) {
    char name[64];
    std::snprintf(name, sizeof name, "/chessboard-13-intrinsics/chessboard-%02d.jpg", i);
    dets.push_back((*det)->detectFile(std::string(HEW_DATASETS_DIR) + name));
    EXPECT_TRUE(dets.back().found) << name << ": " << dets.back().reason;
  }
  IntrinsicCalibrationOptions o;
  o.fixAspectRatio = true;
  auto r = calibrateIntrinsics(dets, 640, 480, o);
  if (r)
    std::printf(
        "chessboard-13 (half window %d): fx=%.3f fy=%.3f cx=%.3f cy=%.3f k=(%.4f %.4f %.5f %.5f "
        "%.4f) rms=%.4f px\n",
        halfWindow, r->intrinsics.fx, r->intrinsics.fy, r->intrinsics.cx, r->intrinsics.cy,
        r->intrinsics.distortion[0], r->intrinsics.distortion[1], r->intrinsics.distortion[2],
        r->intrinsics.distortion[3], r->intrinsics.distortion[4], r->rmsPx);
  return r;
}
}  // namespace

TEST(IntrinsicCalibration, Chessboard13MatchesOpenCvReference) {
  auto r = calibrateChessboard13(11);
  ASSERT_TRUE(r.hasValue()) << r.status().toString();
  EXPECT_LT(std::abs(r->intrinsics.fx - 535.92) / 535.92, 0.005);
  EXPECT_LE(r->rmsPx, 0.44);
  EXPECT_NEAR(r->intrinsics.fx, r->intrinsics.fy, 1e-9);
  EXPECT_NEAR(r->intrinsics.cx, 342.28, 2.0);
  EXPECT_NEAR(r->intrinsics.cy, 235.57, 2.0);
  ASSERT_EQ(r->viewRmsPx.size(), 13u);
  // Default window: lower RMS, fx within 0.6 %.
  auto a = calibrateChessboard13(0);
  ASSERT_TRUE(a.hasValue());
  EXPECT_LT(std::abs(a->intrinsics.fx - 535.92) / 535.92, 0.006);
  EXPECT_LE(a->rmsPx, 0.25);
  for (size_t v = 0; v < 13; ++v) EXPECT_FALSE(a->viewOutlier[v]) << v;
}

TEST(IntrinsicCalibration, FlagsAnOutlierImageAndRecoversSyntheticTruth) {
  const CameraIntrinsics truth = sampleIntrinsics();
  auto layout = targets::makeLayout(targets::TargetSpec{});
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.0, 0.1);
  std::vector<targets::TargetDetection> dets;
  for (int v = 0; v < 12; ++v) {
    const geometry::Rigid3 pose = randomPose(rng, 0.5);
    targets::TargetDetection d;
    d.found = true;
    d.imageWidth = 640;
    d.imageHeight = 480;
    std::vector<Eigen::Vector3d> pc;
    const Eigen::Vector3d centre(0.1, 0.0625, 0);
    for (const auto& p : layout->points) pc.push_back(pose * (p - centre));
    auto px = truth.project(pc);
    for (size_t k = 0; k < px.size(); ++k) {
      d.objectPoints.push_back(layout->points[k] - centre);
      d.imagePoints.emplace_back(px[k].x + noise(rng) * (v == 5 ? 30 : 1),
                                 px[k].y + noise(rng) * (v == 5 ? 30 : 1));
      d.pointIds.push_back(static_cast<int>(k));
    }
    dets.push_back(d);
  }
  auto r = calibrateIntrinsics(dets, 640, 480, {});
  ASSERT_TRUE(r.hasValue()) << r.status().toString();
  EXPECT_TRUE(r->viewOutlier[5]);
  for (size_t v = 0; v < 12; ++v)
    if (v != 5) EXPECT_FALSE(r->viewOutlier[v]) << v;
  // Without the outlier the truth comes back.
  dets.erase(dets.begin() + 5);
  auto clean = calibrateIntrinsics(dets, 640, 480, {});
  ASSERT_TRUE(clean.hasValue());
  EXPECT_NEAR(clean->intrinsics.fx, truth.fx, 1.5);
  EXPECT_NEAR(clean->intrinsics.cy, truth.cy, 1.5);
  EXPECT_NEAR(clean->rmsPx, 0.1 * std::sqrt(2.0), 0.03);
  // Too few images: a message, not a crash.
  dets.resize(2);
  auto few = calibrateIntrinsics(dets, 640, 480, {});
  EXPECT_FALSE(few.hasValue());
  EXPECT_EQ(few.status().code(), StatusCode::Degenerate);
}

namespace {

// The chessboard of TargetSpec{} seen by sampleIntrinsics() at `cameraFromTarget`, 0.1 px noise.
targets::TargetDetection syntheticView(const geometry::Rigid3& cameraFromTarget,
                                       std::mt19937& rng) {
  const CameraIntrinsics truth = sampleIntrinsics();
  auto layout = targets::makeLayout(targets::TargetSpec{});
  std::normal_distribution<double> noise(0.0, 0.1);
  targets::TargetDetection d;
  d.found = true;
  d.imageWidth = 640;
  d.imageHeight = 480;
  const Eigen::Vector3d centre(0.1, 0.0625, 0);
  std::vector<Eigen::Vector3d> pc;
  for (const auto& p : layout->points) pc.push_back(cameraFromTarget * (p - centre));
  const auto px = truth.project(pc);
  for (size_t k = 0; k < px.size(); ++k) {
    d.objectPoints.push_back(layout->points[k] - centre);
    d.imagePoints.emplace_back(px[k].x + noise(rng), px[k].y + noise(rng));
    d.pointIds.push_back(static_cast<int>(k));
  }
  return d;
}

}  // namespace

// Review D9: five copies of one view gave fx 615 for a true 465 with an RMS of 0.08 px and
// exit 0; views of a target never tilted do not determine the intrinsics either.
TEST(IntrinsicCalibration, RefusesViewsThatDoNotDetermineTheIntrinsics) {
  std::mt19937 rng(5);
  const geometry::Rigid3 tiltedView(
      geometry::rotationFromAxisAngle(Eigen::Vector3d(1, 0.4, 0), 0.35),
      Eigen::Vector3d(0.01, 0, 0.5));
  const targets::TargetDetection one = syntheticView(tiltedView, rng);
  const std::vector<targets::TargetDetection> copies(5, one);
  auto r = calibrateIntrinsics(copies, 640, 480, {});
  ASSERT_FALSE(r.hasValue()) << "fx " << r->intrinsics.fx;
  EXPECT_EQ(r.status().code(), StatusCode::Degenerate);
  EXPECT_NE(r.status().message().find("do not determine the intrinsics"), std::string::npos)
      << r.status().message();
  EXPECT_NE(r.status().message().find("tilt the target"), std::string::npos);
  // The target only translated, never tilted: parallel planes.
  std::vector<targets::TargetDetection> translated;
  for (int v = 0; v < 8; ++v)
    translated.push_back(syntheticView(
        geometry::Rigid3(tiltedView.rotation(),
                         Eigen::Vector3d(0.03 * (v % 3) - 0.03, 0.02 * (v % 2), 0.45 + 0.02 * v)),
        rng));
  r = calibrateIntrinsics(translated, 640, 480, {});
  ASSERT_FALSE(r.hasValue()) << "fx " << r->intrinsics.fx;
  EXPECT_NE(r.status().message().find("do not determine the intrinsics"), std::string::npos)
      << r.status().message();
  // Tilted about different axes: accepted, near the truth, with small deviations.
  std::vector<targets::TargetDetection> good;
  for (int v = 0; v < 8; ++v) good.push_back(syntheticView(randomPose(rng, 0.5), rng));
  r = calibrateIntrinsics(good, 640, 480, {});
  ASSERT_TRUE(r.hasValue()) << r.status().message();
  EXPECT_NEAR(r->intrinsics.fx, sampleIntrinsics().fx, 3.0);
  EXPECT_GT(r->tiltSpreadDeg, 10.0);
  ASSERT_EQ(r->sigmaPx.size(), 4u);
  EXPECT_LT(r->sigmaPx[0], 0.01 * r->intrinsics.fx);
}

TEST(TargetPose, RecoversPosesAndFlagsAmbiguousViews) {
  const CameraIntrinsics c = sampleIntrinsics();
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0.0, 0.2);
  auto layout = targets::makeLayout(targets::TargetSpec{});
  for (int trial = 0; trial < 20; ++trial) {
    const geometry::Rigid3 truth = randomPose(rng, 0.45);
    targets::TargetDetection d;
    d.found = true;
    std::vector<Eigen::Vector3d> pc;
    for (const auto& p : layout->points) pc.push_back(truth * p);
    auto px = c.project(pc);
    for (size_t k = 0; k < px.size(); ++k) {
      d.objectPoints.push_back(layout->points[k]);
      d.imagePoints.emplace_back(px[k].x + noise(rng), px[k].y + noise(rng));
    }
    auto r = estimateTargetPose(d, c);
    ASSERT_TRUE(r.hasValue()) << r.status().toString();
    EXPECT_LT(geometry::angleBetween(r->cameraFromTarget.rotation(), truth.rotation()) * 180 / M_PI,
              0.5);
    EXPECT_LT((r->cameraFromTarget.translation() - truth.translation()).norm(), 0.003);
    EXPECT_NEAR(r->rmsPx, 0.2 * std::sqrt(2.0), 0.08);
    EXPECT_EQ(r->solutions.size(), 2u);
    EXPECT_EQ(r->residualsPx.size(), d.size());
    EXPECT_FALSE(r->ambiguous);
  }
  // A small tag far away, seen face-on: the two IPPE solutions are indistinguishable.
  targets::TargetDetection tag;
  tag.found = true;
  const geometry::Rigid3 far(geometry::rotationFromAxisAngle(Eigen::Vector3d::UnitX(), 0.05),
                             Eigen::Vector3d(0, 0, 3.0));
  const double h = 0.02;
  std::vector<Eigen::Vector3d> corners = {{-h, -h, 0}, {h, -h, 0}, {h, h, 0}, {-h, h, 0}};
  std::vector<Eigen::Vector3d> pc;
  for (const auto& p : corners) pc.push_back(far * p);
  auto px = c.project(pc);
  for (size_t k = 0; k < 4; ++k) {
    tag.objectPoints.push_back(corners[k]);
    tag.imagePoints.emplace_back(px[k].x + noise(rng), px[k].y + noise(rng));
  }
  auto amb = estimateTargetPose(tag, c);
  ASSERT_TRUE(amb.hasValue());
  EXPECT_TRUE(amb->ambiguous);
  // Bad inputs give messages.
  targets::TargetDetection none;
  EXPECT_FALSE(estimateTargetPose(none, c).hasValue());
}

TEST(ProjectionMatrix, FaugerasToscaniAndDltOnTwoPlanesThenRq) {
  Eigen::Matrix3d K;
  K << 800, 0.0, 330, 0, 780, 250, 0, 0, 1;
  const geometry::Rigid3 pose(geometry::rotationFromAxisAngle(Eigen::Vector3d(0.3, -0.5, 0.2), 0.6),
                              Eigen::Vector3d(0.05, -0.02, 0.8));
  const ProjectionMatrix truth = projectionFromPose(K, pose);
  std::mt19937 rng(11);
  std::normal_distribution<double> noise(0.0, 0.1);
  std::vector<Eigen::Vector3d> pts, planar;
  std::vector<Eigen::Vector2d> px, planarPx;
  // A 9 x 6 grid at five depths 12.5 mm apart (the thesis moved its grid along the normal).
  for (int depth = 0; depth < 5; ++depth)  // noise-free copy below checks exactness
    for (int r = 0; r < 6; ++r)
      for (int c = 0; c < 9; ++c) {
        const Eigen::Vector3d p(c * 0.025, r * 0.025, depth * 0.04);
        const Eigen::Vector3d h = truth * Eigen::Vector4d(p.x(), p.y(), p.z(), 1);
        const Eigen::Vector2d q = h.head<2>() / h.z() + Eigen::Vector2d(noise(rng), noise(rng));
        pts.push_back(p);
        px.push_back(q);
        if (depth == 0) {
          planar.push_back(p);
          planarPx.push_back(q);
        }
      }
  std::vector<Eigen::Vector2d> exactPx;
  for (const auto& p : pts) {
    const Eigen::Vector3d h = truth * Eigen::Vector4d(p.x(), p.y(), p.z(), 1);
    exactPx.push_back(h.head<2>() / h.z());
  }
  for (int method = 0; method < 2; ++method) {
    auto e = method == 0 ? projectionFaugerasToscani(pts, exactPx)
                         : projectionNormalisedDlt(pts, exactPx);
    ASSERT_TRUE(e.hasValue());
    EXPECT_LT((*e / (*e)(2, 3) - truth / truth(2, 3)).norm(), 1e-6);
  }
  for (int method = 0; method < 2; ++method) {
    auto m = method == 0 ? projectionFaugerasToscani(pts, px) : projectionNormalisedDlt(pts, px);
    ASSERT_TRUE(m.hasValue()) << m.status().toString();
    EXPECT_NEAR((*m).row(2).head<3>().norm(), 1.0, 1e-9);
    EXPECT_LT(projectionRmsPx(*m, pts, px), 0.2);
    auto d = decomposeProjection(*m);
    ASSERT_TRUE(d.hasValue());
    EXPECT_NEAR(d->K(0, 0), 800, 16);
    EXPECT_NEAR(d->K(1, 1), 780, 16);
    EXPECT_NEAR(d->K(0, 2), 330, 8);
    EXPECT_NEAR(d->K(1, 2), 250, 8);
    EXPECT_LT(geometry::angleBetween(d->cameraFromWorld.rotation(), pose.rotation()) * 180 / M_PI,
              0.5);
    EXPECT_LT((d->cameraFromWorld.translation() - pose.translation()).norm(), 0.02);
  }
  // Exact decomposition of K[R|t].
  auto exact = decomposeProjection(truth * 3.7);
  ASSERT_TRUE(exact.hasValue());
  EXPECT_LT((exact->K - K).norm(), 1e-8);
  EXPECT_LT((exact->cameraFromWorld.matrix() - pose.matrix()).norm(), 1e-10);
  EXPECT_NEAR(exact->scale, 3.7, 1e-9);
  // One plane: refused with the reason.
  auto refused = projectionFaugerasToscani(planar, planarPx);
  ASSERT_FALSE(refused.hasValue());
  EXPECT_NE(refused.status().message().find("coplanar"), std::string::npos);
  EXPECT_FALSE(projectionNormalisedDlt(planar, planarPx).hasValue());
}
