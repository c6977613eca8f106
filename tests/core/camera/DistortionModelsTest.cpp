// Every distortion model the workbench offers (plumb-bob, rational, fisheye) against synthetic
// truth made with that model: a 9×6 chessboard's corners projected with known intrinsics from
// 12 poses that reach the image's edges, 0.1 px of noise, calibrated with the same model. The
// recovered camera must reproject like the truth over the part of the image the views cover
// (the coefficients themselves are not identifiable one by one: rational's numerator and
// denominator trade off), its RMS must be the noise, and fx, fy, cx, cy must be within a few
// σ of the truth. The fisheye model is also run end to end: images rendered with fisheye
// distortion (core/sim), corners detected, then calibrated.
#include "camera/CameraIntrinsics.h"
#include "camera/IntrinsicCalibration.h"
#include "geometry/Rotation.h"
#include "sim/TargetRenderer.h"
#include "targets/TargetDetector.h"
#include "targets/TargetLayout.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <set>

using namespace hew;
using namespace hew::camera;

namespace {

constexpr double kNoisePx = 0.1;
// cv::fisheye::calibrate gives no standard deviations; calibrateCamera's for the other models at
// this noise and with these views are 0.3–1.1 px, and the fisheye fits land within 0.5 px.
constexpr double kFisheyeKBoundPx = 2.0;

CameraIntrinsics truthFor(DistortionModel m) {
  CameraIntrinsics c;
  c.width = 640;
  c.height = 480;
  c.model = m;
  if (m == DistortionModel::Fisheye) {
    // About 150° across the diagonal: f = 300 px (equidistant: r = f·θ), where a plumb-bob
    // (tan θ) cannot follow.
    c.fx = 300.0;
    c.fy = 299.0;
    c.cx = 322.0;
    c.cy = 238.5;
    c.distortion = {0.06, -0.02, 0.01, -0.004};
  } else if (m == DistortionModel::Rational) {
    c.fx = 520.0;
    c.fy = 518.0;
    c.cx = 318.5;
    c.cy = 243.0;
    c.distortion = {-0.25, 0.08, 0.0008, -0.0005, -0.01, 0.12, -0.03, 0.01};
  } else {
    c.fx = 610.5;
    c.fy = 608.25;
    c.cx = 321.5;
    c.cy = 242.75;
    c.distortion = {-0.28, 0.11, 0.0009, -0.0006, -0.02};
  }
  return c;
}

struct View {
  geometry::Rigid3 cameraFromTarget;
  std::vector<cv::Point2d> pixels;  // exact
};

// 12 poses, each tilted 30–50° about a different axis, placed so that the board's centre lands
// on a different part of the image each time (corners and edges first: that is where the
// models differ); a pose is kept only when every corner is at least 8 px inside the image.
std::vector<View> poses(const CameraIntrinsics& truth, const targets::TargetLayout& layout,
                        std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<View> views;
  for (int attempt = 0; views.size() < 12 && attempt < 20000; ++attempt) {
    const double k = static_cast<double>(views.size());
    const double phi = 2.0 * M_PI * (k / 12.0 + 0.05 * u(rng));
    const double reach = views.size() < 8 ? 0.4 + 0.3 * u(rng) : 0.25 * u(rng);
    const cv::Point2d aim(truth.cx + reach * 0.5 * truth.width * std::cos(phi),
                          truth.cy + reach * 0.5 * truth.height * std::sin(phi));
    const cv::Point2d ray = truth.normalise({aim})[0];
    const double z = (0.3 + 0.2 * u(rng)) * truth.fx / 500.0;
    const double tilt = (30.0 + 20.0 * u(rng)) * M_PI / 180.0;
    const Eigen::Vector3d axis(std::cos(phi + M_PI / 2 + u(rng)), std::sin(phi + M_PI / 2), 0.0);
    const Eigen::Matrix3d r =
        geometry::rotationFromAxisAngle(axis, tilt) *
        geometry::rotationFromAxisAngle(Eigen::Vector3d::UnitZ(), 0.6 * (u(rng) - 0.5));
    const Eigen::Vector3d centre = layout.points.front() * 0.5 + layout.points.back() * 0.5;
    const geometry::Rigid3 pose(r, Eigen::Vector3d(ray.x * z, ray.y * z, z) - r * centre);
    std::vector<Eigen::Vector3d> inCamera;
    for (const auto& p : layout.points) inCamera.push_back(pose * p);
    View v{pose, truth.project(inCamera)};
    bool inside = true;
    for (const auto& p : v.pixels)
      inside = inside && p.x > 8 && p.y > 8 && p.x < truth.width - 9 && p.y < truth.height - 9;
    if (inside) views.push_back(std::move(v));
  }
  return views;
}

std::vector<targets::TargetDetection> noisyDetections(const std::vector<View>& views,
                                                      const targets::TargetLayout& layout,
                                                      std::mt19937& rng) {
  std::normal_distribution<double> noise(0.0, kNoisePx);
  std::vector<targets::TargetDetection> dets;
  for (const View& v : views) {
    targets::TargetDetection d;
    d.found = true;
    d.imageWidth = 640;
    d.imageHeight = 480;
    for (size_t k = 0; k < v.pixels.size(); ++k) {
      d.objectPoints.push_back(layout.points[k]);
      d.imagePoints.emplace_back(v.pixels[k].x + noise(rng), v.pixels[k].y + noise(rng));
      d.pointIds.push_back(static_cast<int>(k));
    }
    dets.push_back(std::move(d));
  }
  return dets;
}

// RMS and largest distance (px) between the noise-free corners (the truth's image) and the
// estimate's: the calibrated intrinsics with the board poses the calibration found. Over the
// image the views cover; far outside the data a fit extrapolates, and no calibration answers
// there. (Comparing rays alone would count the near-gauge trade between the principal point
// and a common rotation of all views that the data cannot resolve.)
std::pair<double, double> reprojectionDifference(const IntrinsicCalibrationResult& r,
                                                 const std::vector<View>& views,
                                                 const targets::TargetLayout& layout) {
  double sum = 0.0, worst = 0.0;
  size_t n = 0;
  for (size_t k = 0; k < r.views.size(); ++k) {
    std::vector<Eigen::Vector3d> inCamera;
    for (const auto& p : layout.points) inCamera.push_back(r.cameraFromTarget[k] * p);
    const auto estimate = r.intrinsics.project(inCamera);
    const auto& exact = views[r.views[k]].pixels;
    for (size_t i = 0; i < exact.size(); ++i, ++n) {
      const double e = std::hypot(estimate[i].x - exact[i].x, estimate[i].y - exact[i].y);
      sum += e * e;
      worst = std::max(worst, e);
    }
  }
  return {n ? std::sqrt(sum / static_cast<double>(n)) : 0.0, worst};
}

struct Fit {
  IntrinsicCalibrationResult result;
  double differenceRmsPx = 0.0, differenceMaxPx = 0.0;
};

Fit calibrateWith(DistortionModel fitModel, const CameraIntrinsics& truth,
                  const std::vector<targets::TargetDetection>& dets, const std::vector<View>& views,
                  const targets::TargetLayout& layout) {
  IntrinsicCalibrationOptions o;
  o.model = fitModel;
  auto r = calibrateIntrinsics(dets, truth.width, truth.height, o);
  EXPECT_TRUE(r.hasValue()) << r.status().toString();
  if (!r) return {};
  Fit f;
  f.result = *r;
  std::tie(f.differenceRmsPx, f.differenceMaxPx) = reprojectionDifference(*r, views, layout);
  return f;
}

class DistortionModels : public ::testing::TestWithParam<DistortionModel> {};

}  // namespace

TEST_P(DistortionModels, RecoverSyntheticTruthRenderedWithTheSameModel) {
  const DistortionModel model = GetParam();
  const CameraIntrinsics truth = truthFor(model);
  auto layout = targets::makeLayout(targets::TargetSpec{});
  ASSERT_TRUE(layout.hasValue());
  std::mt19937 rng(20261222 + static_cast<int>(model));
  const std::vector<View> views = poses(truth, *layout, rng);
  ASSERT_EQ(views.size(), 12u) << "could not place 12 board poses inside the image";
  const auto dets = noisyDetections(views, *layout, rng);

  const Fit fit = calibrateWith(model, truth, dets, views, *layout);
  const IntrinsicCalibrationResult& r = fit.result;
  ASSERT_EQ(r.views.size(), 12u);
  EXPECT_EQ(r.intrinsics.model, model);
  // The RMS of a 2-D residual with σ = 0.1 px per coordinate is 0.1·√2 px, less the
  // parameters' share of the 12·54·2 residuals (about 1 %).
  EXPECT_NEAR(r.rmsPx, kNoisePx * std::sqrt(2.0), 0.02) << distortionModelName(model);
  for (size_t v = 0; v < r.views.size(); ++v) EXPECT_FALSE(r.viewOutlier[v]) << v;
  // The estimate reproduces the noise-free image: what 0.1 px of noise on 648 corners leaves
  // in the fitted model (measured 0.03–0.04 px RMS, 0.14 px at worst).
  EXPECT_LT(fit.differenceRmsPx, 0.05) << distortionModelName(model);
  EXPECT_LT(fit.differenceMaxPx, 0.2) << distortionModelName(model);
  // fx, fy, cx, cy within 5σ of the truth, σ being calibrateCamera's own standard deviations
  // for this noise and these views (0.8–1.8 px; the principal point is the least determined).
  const double truthK[] = {truth.fx, truth.fy, truth.cx, truth.cy};
  const double fitK[] = {r.intrinsics.fx, r.intrinsics.fy, r.intrinsics.cx, r.intrinsics.cy};
  const char* const kNames[] = {"fx", "fy", "cx", "cy"};
  for (size_t k = 0; k < 4; ++k) {
    const double bound = r.sigmaPx.empty() ? kFisheyeKBoundPx : 5.0 * r.sigmaPx[k];
    EXPECT_LT(std::abs(fitK[k] - truthK[k]), bound) << kNames[k];
    if (!r.sigmaPx.empty()) EXPECT_LT(r.sigmaPx[k], 2.0);  // the views do determine K
  }
}

INSTANTIATE_TEST_SUITE_P(EveryOfferedModel, DistortionModels,
                         ::testing::Values(DistortionModel::RadialTangential,
                                           DistortionModel::Rational, DistortionModel::Fisheye),
                         [](const auto& info) {
                           std::string n = distortionModelName(info.param);
                           n.erase(std::remove(n.begin(), n.end(), '-'), n.end());
                           return n;
                         });

// The test can tell the models apart: fisheye corners fitted with plumb-bob leave a residual
// well above the noise, so a GUI or CLI that calibrated with the wrong model would fail above.
TEST(DistortionModels, FisheyeDataIsNotPlumbBobData) {
  const CameraIntrinsics truth = truthFor(DistortionModel::Fisheye);
  auto layout = targets::makeLayout(targets::TargetSpec{});
  std::mt19937 rng(5);
  const std::vector<View> views = poses(truth, *layout, rng);
  const auto dets = noisyDetections(views, *layout, rng);
  const Fit wrong = calibrateWith(DistortionModel::RadialTangential, truth, dets, views, *layout);
  const Fit right = calibrateWith(DistortionModel::Fisheye, truth, dets, views, *layout);
  // The bound of the test above is 0.05 px.
  EXPECT_LT(right.differenceRmsPx, 0.05);
  EXPECT_GT(wrong.differenceRmsPx, 0.1);
  EXPECT_GT(wrong.result.rmsPx, 1.2 * right.result.rmsPx);
}

// End to end: images rendered through the fisheye model (every pixel traced back through it),
// the chessboard detected in them, calibrated with the fisheye model.
TEST(DistortionModels, FisheyeFromRenderedImages) {
  const CameraIntrinsics truth = truthFor(DistortionModel::Fisheye);
  const targets::TargetSpec spec;
  auto layout = targets::makeLayout(spec);
  ASSERT_TRUE(layout.hasValue());
  sim::RenderOptions render;
  render.noiseSigma = 1.0;
  auto renderer = sim::TargetRenderer::create(*layout, truth, render);
  ASSERT_TRUE(renderer.hasValue()) << renderer.status().toString();
  auto detector = targets::TargetDetector::create(spec);
  ASSERT_TRUE(detector.hasValue());
  std::mt19937 rng(11);
  std::vector<targets::TargetDetection> dets;
  const std::vector<View> views = poses(truth, *layout, rng);
  for (const View& v : views) {
    const cv::Mat image = (*renderer)->render(v.cameraFromTarget, rng);
    dets.push_back((*detector)->detect(image));
  }
  size_t found = 0;
  for (const auto& d : dets) found += d.found;
  ASSERT_GE(found, 10u) << "the chessboard is found in most rendered fisheye images";
  IntrinsicCalibrationOptions o;
  o.model = DistortionModel::Fisheye;
  auto r = calibrateIntrinsics(dets, truth.width, truth.height, o);
  ASSERT_TRUE(r.hasValue()) << r.status().toString();
  // Detected corners of the rendered images are within about 0.05 px of the truth (measured
  // RMS 0.04 px): the bounds of the corner test hold with room.
  EXPECT_LT(r->rmsPx, 0.25);
  EXPECT_NEAR(r->intrinsics.fx, truth.fx, 3.0);
  EXPECT_NEAR(r->intrinsics.fy, truth.fy, 3.0);
  EXPECT_NEAR(r->intrinsics.cx, truth.cx, 2.0);
  EXPECT_NEAR(r->intrinsics.cy, truth.cy, 2.0);
  const auto [differenceRms, differenceMax] = reprojectionDifference(*r, views, *layout);
  EXPECT_LT(differenceRms, 0.05);
  EXPECT_LT(differenceMax, 0.2);
}
