// selfcalib/SelfCalibInput, the inputs that `selfcalibrate` and the GUI's self-calibration page
// share: the synthetic Tab. 3.1 input with its truth and start, the options for an input, the
// comparison with the truth in degrees and millimetres, and the refusals of a bad session.
#include "geometry/Rotation.h"
#include "selfcalib/SelfCalibInput.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace hew;
using namespace hew::selfcalib;

namespace {

TEST(SelfCalibInput, SyntheticInputCarriesTruthAndTab31Start) {
  SceneOptions so;
  so.positions = 5;
  const SelfCalibInput in = syntheticInput(so);
  ASSERT_EQ(in.baseFromGripper.size(), 5u);
  EXPECT_EQ(in.tracks.imageCount, 5);
  EXPECT_EQ(in.ids.front(), "p1");
  EXPECT_EQ(in.width, 512);
  ASSERT_TRUE(in.trueIntrinsics && in.trueCameraFromGripper);
  EXPECT_EQ(in.trueIntrinsics->alphaU, tab31Intrinsics().alphaU);
  const SelfCalibOptions o = selfCalibOptionsFor(in, SelfCalibSettings{});
  EXPECT_EQ(o.imageWidth, 512);
  ASSERT_TRUE(o.initialIntrinsics && o.initialCameraFromGripper);
  EXPECT_EQ(o.initialIntrinsics->alphaU, tab31Initialisation().alphaU);
  // X̃ off the truth by 5° (as the study starts).
  EXPECT_NEAR(geometry::angleBetween(o.initialCameraFromGripper->rotation(),
                                     in.trueCameraFromGripper->rotation()) *
                  180.0 / M_PI,
              5.0, 1e-9);
  EXPECT_EQ(o.bundle.huberPx, 0.0);  // synthetic tracks have no outliers
  std::string why;
  EXPECT_TRUE(o.check(&why)) << why;
}

TEST(SelfCalibInput, ComparesInDegreesAndMillimetres) {
  const SelfCalibInput in = syntheticInput({});
  SelfCalibResult r;
  r.intrinsics = *in.trueIntrinsics;
  r.intrinsics.alphaV *= 1.01;
  const geometry::Rigid3& truth = *in.trueCameraFromGripper;
  r.cameraFromGripper = geometry::Rigid3(
      geometry::rotationFromAxisAngle(Eigen::Vector3d::UnitY(), M_PI / 180.0) * truth.rotation(),
      truth.translation() + Eigen::Vector3d(0.003, 0, 0));
  const auto c = compareToTruth(in, r);
  ASSERT_TRUE(c.has_value());
  EXPECT_TRUE(c->againstTruth && c->hasCameraFromGripper);
  EXPECT_NEAR(c->rotationErrorDeg, 1.0, 1e-9);
  EXPECT_NEAR(c->translationErrorMm, 3.0, 1e-9);
  EXPECT_NEAR(c->intrinsicsErrorPercent.alphaV, 1.0, 1e-9);
  EXPECT_NEAR(c->intrinsicsErrorPercent.alphaU, 0.0, 1e-12);

  SelfCalibInput none;
  EXPECT_FALSE(compareToTruth(none, r).has_value());
}

TEST(SelfCalibInput, ImageResidualsMakeThePerImageRms) {
  SceneOptions so;
  so.noisePx = 0.3;
  const SelfCalibInput in = syntheticInput(so);
  SelfCalibSettings s;  // with robot-pose corrections in the bundle
  NullProgress quiet;
  auto r = runSelfCalibration(selfCalibOptionsFor(in, s), in.tracks, in.baseFromGripper, quiet,
                              StopToken());
  ASSERT_TRUE(r.hasValue()) << r.status().message();
  const auto res = imageResiduals(in, *r);
  ASSERT_EQ(res.size(), r->perImageRmsPx.size());
  for (size_t i = 0; i < res.size(); ++i) {
    ASSERT_EQ(res[i].observedPx.size(), res[i].predictedPx.size());
    double sum = 0;
    for (size_t k = 0; k < res[i].observedPx.size(); ++k)
      sum += (res[i].observedPx[k] - res[i].predictedPx[k]).squaredNorm();
    EXPECT_NEAR(std::sqrt(sum / static_cast<double>(res[i].observedPx.size())), r->perImageRmsPx[i],
                1e-9);
  }
}

TEST(SelfCalibInput, RefusesABadSessionOrFeatureName) {
  NullProgress quiet;
  auto missing =
      loadSessionInput("/nonexistent/session.json", "target-corners", quiet, StopToken());
  ASSERT_FALSE(missing.hasValue());
  EXPECT_EQ(missing.status().code(), StatusCode::InvalidInput);
  auto badName = loadSessionInput("/nonexistent/session.json", "surf", quiet, StopToken());
  ASSERT_FALSE(badName.hasValue());
  EXPECT_EQ(badName.status().code(), StatusCode::InvalidInput);
  EXPECT_TRUE(isSelfCalibFeatures("akaze"));
  EXPECT_FALSE(isSelfCalibFeatures("surf"));
}

}  // namespace
