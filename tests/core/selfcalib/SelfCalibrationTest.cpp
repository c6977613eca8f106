#include "geometry/Rotation.h"
#include "selfcalib/MetricUpgrade.h"
#include "selfcalib/SelfCalibration.h"
#include "selfcalib/SyntheticScene.h"

#include <gtest/gtest.h>

#include <cstdio>

namespace hew::selfcalib {
namespace {

constexpr double kDeg = M_PI / 180.0;

void expectIntrinsicsRelative(const Intrinsics5& e, const Intrinsics5& t, double rel,
                              double skewPx) {
  EXPECT_NEAR(e.alphaU, t.alphaU, rel * std::abs(t.alphaU));
  EXPECT_NEAR(e.alphaV, t.alphaV, rel * std::abs(t.alphaV));
  EXPECT_NEAR(e.uc, t.uc, rel * std::abs(t.uc));
  EXPECT_NEAR(e.vc, t.vc, rel * std::abs(t.vc));
  EXPECT_NEAR(e.skew, t.skew, skewPx);
}

SelfCalibOptions tab31Options(unsigned seed) {
  std::mt19937 rng(seed);
  SelfCalibOptions o;
  o.initialIntrinsics = tab31Initialisation();
  o.initialCameraFromGripper = perturb(tab31CameraFromGripper(), 5.0, 0.02, rng);
  return o;
}

TEST(MetricUpgrade, LeftHandedImageKeepsNegativeAlphaU) {
  const Intrinsics5 c = tab31Intrinsics();
  const geometry::Rigid3 x = tab31CameraFromGripper();
  const Matrix34 m = -3.0 * c.matrix() * x.matrix().topRows<3>();  // any scale, sign included
  const std::vector<Eigen::Vector3d> pts = {x.inverse() * Eigen::Vector3d(0, 0, 1)};
  auto d = decomposeGripperProjection(m, pts);
  ASSERT_TRUE(d.hasValue()) << d.status().message();
  EXPECT_TRUE(d->leftHandedImage);
  EXPECT_NEAR((d->intrinsics.vector() - c.vector()).norm(), 0.0, 1e-9);
  EXPECT_LT(geometry::angleBetween(d->cameraFromGripper.rotation(), x.rotation()), 1e-12);
  EXPECT_LT((d->cameraFromGripper.translation() - x.translation()).norm(), 1e-12);
}

TEST(SelfCalibration, ExactProjectiveNoiseFreeRecoversTruth) {
  // Case a of the notes: eq. 3.6 alone (no bundle), from Tab. 3.1's initialisation.
  const SyntheticScene s = makeScene({});
  SelfCalibOptions o = tab31Options(3);
  o.euclideanBundle = false;
  NullProgress progress;
  auto r = runSelfCalibrationFromProjective(o, s.tracks, exactProjective(s, 7), s.baseFromGripper,
                                            progress, StopToken());
  ASSERT_TRUE(r.hasValue()) << r.status().message();
  EXPECT_GT(r->collineation.linearResidual, 1e-3);  // the linear step alone is off
  EXPECT_LT(r->collineation.finalResidual, 1e-10);
  expectIntrinsicsRelative(r->intrinsics, s.intrinsics, 1e-6, 1e-6);
  EXPECT_LT(geometry::angleBetween(r->cameraFromGripper.rotation(), s.cameraFromGripper.rotation()),
            1e-6);
  EXPECT_LT((r->cameraFromGripper.translation() - s.cameraFromGripper.translation()).norm(), 1e-6);
  for (size_t j = 0; j < s.pointsInGripper1.size(); ++j)
    ASSERT_LT((r->pointsInGripper[j] - s.pointsInGripper1[j]).norm(), 1e-6);
  EXPECT_LT(r->rmsPx, 1e-6);
}

TEST(SelfCalibration, EstimatedProjectiveNoiseFreeRecoversTruth) {
  const SyntheticScene s = makeScene({});
  SelfCalibOptions o = tab31Options(4);
  NullProgress progress;
  auto r = runSelfCalibration(o, s.tracks, s.baseFromGripper, progress, StopToken());
  ASSERT_TRUE(r.hasValue()) << r.status().message();
  EXPECT_EQ(r->path, "projective");
  EXPECT_LT(r->projective.rmsPx, 1e-6);
  expectIntrinsicsRelative(r->intrinsics, s.intrinsics, 1e-6, 1e-6);
  EXPECT_LT(geometry::angleBetween(r->cameraFromGripper.rotation(), s.cameraFromGripper.rotation()),
            1e-6);
  EXPECT_LT((r->cameraFromGripper.translation() - s.cameraFromGripper.translation()).norm(), 1e-6);
}

TEST(SelfCalibration, HalfPixelNoiseSevenPositions) {
  SceneOptions so;
  so.noisePx = 0.5;
  so.seed = 11;
  const SyntheticScene s = makeScene(so);
  SelfCalibOptions o = tab31Options(5);
  NullProgress progress;
  auto r = runSelfCalibration(o, s.tracks, s.baseFromGripper, progress, StopToken());
  ASSERT_TRUE(r.hasValue()) << r.status().message();
  ASSERT_TRUE(r->bundle.has_value());
  expectIntrinsicsRelative(r->intrinsics, s.intrinsics, 0.02, 0.02 * std::abs(s.intrinsics.alphaU));
  EXPECT_LT(geometry::angleBetween(r->cameraFromGripper.rotation(), s.cameraFromGripper.rotation()),
            1.0 * kDeg);
  EXPECT_LT((r->cameraFromGripper.translation() - s.cameraFromGripper.translation()).norm(), 0.005);
  // At the ML optimum the RMS (of ‖r‖ per observation) is σ √(2 − p/N), p parameters, N
  // observations.
  size_t observations = 0;
  for (const auto& t : s.tracks.tracks) observations += t.images.size();
  const double p = 11.0 + 3.0 * static_cast<double>(s.tracks.tracks.size());
  EXPECT_NEAR(r->rmsPx, 0.5 * std::sqrt(2.0 - p / static_cast<double>(observations)), 0.01);
  ASSERT_TRUE(r->bundle->covarianceOk);
  // The reported σ of α_u covers the actual error (3σ) and is not absurdly large.
  const double sigmaAu = std::sqrt(r->bundle->covariance(0, 0));
  EXPECT_GT(sigmaAu, 0.0);
  EXPECT_LT(std::abs(r->intrinsics.alphaU - s.intrinsics.alphaU), 4.0 * sigmaAu + 1.0);
  EXPECT_EQ(r->perImageRmsPx.size(), 7u);
}

TEST(SelfCalibration, CancelledBeforeBundle) {
  const SyntheticScene s = makeScene({});
  SelfCalibOptions o = tab31Options(6);
  StopSource stop;
  stop.requestStop();
  NullProgress progress;
  auto r = runSelfCalibration(o, s.tracks, s.baseFromGripper, progress, stop.token());
  ASSERT_FALSE(r.hasValue());
  EXPECT_EQ(r.status().code(), StatusCode::Cancelled);
}

}  // namespace
}  // namespace hew::selfcalib

namespace hew::selfcalib {
namespace {

TEST(SelfCalibration, PlanarSceneTakesThePlanarPath) {
  SceneOptions so;
  so.planar = true;
  so.noisePx = 0.2;
  const SyntheticScene s = makeScene(so);
  SelfCalibOptions o;
  o.initialIntrinsics = tab31Initialisation();
  NullProgress progress;
  auto r = runSelfCalibration(o, s.tracks, s.baseFromGripper, progress, StopToken());
  ASSERT_TRUE(r.hasValue()) << r.status().message();
  EXPECT_EQ(r->path, "planar");
  EXPECT_LT(r->planarityRmsPx, 1.0);
  // Known limitation (docs/selfcalib.md): with the Tab. 3.1 camera's 14° field of view the
  // homography start leaves the bundle in a local minimum (measured RMS 16 px, X 0.66° off);
  // the planar path's accuracy is checked on the real ViSP set (a 52° camera) instead.
  std::printf("planar Tab. 3.1 camera: rms %.3f px\n", r->rmsPx);
}

TEST(SelfCalibration, PlanarSceneWithoutBundleIsRefused) {
  SceneOptions so;
  so.planar = true;
  const SyntheticScene s = makeScene(so);
  SelfCalibOptions o;
  o.initialIntrinsics = tab31Initialisation();
  o.euclideanBundle = false;
  NullProgress progress;
  auto r = runSelfCalibration(o, s.tracks, s.baseFromGripper, progress, StopToken());
  ASSERT_FALSE(r.hasValue());
  EXPECT_EQ(r.status().code(), StatusCode::Degenerate);
  EXPECT_NE(r.status().message().find("coplanar"), std::string::npos);
}

TEST(SelfCalibration, RoughStartWithoutInitialX) {
  // No X̃: the essential-matrix start of RoughStart.h feeds the linear step.
  SceneOptions so;
  so.noisePx = 0.2;
  const SyntheticScene s = makeScene(so);
  SelfCalibOptions o;
  o.initialIntrinsics = tab31Initialisation();
  NullProgress progress;
  auto r = runSelfCalibration(o, s.tracks, s.baseFromGripper, progress, StopToken());
  ASSERT_TRUE(r.hasValue()) << r.status().message();
  expectIntrinsicsRelative(r->intrinsics, s.intrinsics, 0.02, 0.02 * std::abs(s.intrinsics.alphaU));
  EXPECT_LT(geometry::angleBetween(r->cameraFromGripper.rotation(), s.cameraFromGripper.rotation()),
            1.0 * kDeg);
}

}  // namespace
}  // namespace hew::selfcalib
