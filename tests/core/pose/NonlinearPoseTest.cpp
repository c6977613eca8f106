#include "PoseTestData.h"
#include "pose/NonlinearPose.h"
#include "pose/OpenCvPose.h"

#include <gtest/gtest.h>

#include <random>

namespace hew::pose {
namespace {

// Section 4.6: from the first paraperspective iteration, both residual choices reach the
// true pose on noise-free data (4 points included, the thesis' hardest case, table 4.1).
TEST(NonlinearPose, NoiseFreeBothCosts) {
  std::mt19937 rng(41);
  const PinholeIntrinsics k = test::testIntrinsics();
  for (bool algebraic : {false, true}) {
    PoseOptions o;
    o.nonlinearAlgebraicCost = algebraic;
    for (int trial = 0; trial < 60; ++trial) {
      const geometry::Rigid3 truth(test::randomEulerRotation(rng),
                                   Eigen::Vector3d(0.04, 0.03, 0.5));
      const test::Scene s =
          test::makeScene(trial % 2 ? test::tetrahedronModel(0.1) : test::cubeModel(0.1), truth, k);
      const auto r = estimateNonlinearPose(s.model, s.pixels, k, o);
      ASSERT_TRUE(r) << r.status().toString();
      EXPECT_LT((r->cameraFromObject.rotation() - truth.rotation()).norm(), 1e-9) << trial;
      EXPECT_LT((r->cameraFromObject.translation() - truth.translation()).norm(), 1e-9);
      EXPECT_GE(r->iterations, 1);
    }
  }
}

// Equal accuracy with OpenCV's refinement on noisy data: both minimise reprojection error.
TEST(NonlinearPose, SameMinimumAsOpenCvIterative) {
  std::mt19937 rng(43);
  const PinholeIntrinsics k = test::testIntrinsics();
  for (int trial = 0; trial < 40; ++trial) {
    const geometry::Rigid3 truth(test::randomEulerRotation(rng), Eigen::Vector3d(0.0, 0.03, 0.6));
    const test::Scene s = test::makeScene(test::randomModel(10, 0.1, rng), truth, k, 1.0, &rng);
    const auto ours = estimateNonlinearPose(s.model, s.pixels, k);
    const auto cv = estimateOpenCvPose(OpenCvPnp::Iterative, s.model, s.pixels, k);
    ASSERT_TRUE(ours && cv);
    EXPECT_NEAR(ours->reprojectionRmsPx, cv->reprojectionRmsPx, 1e-4);
  }
}

}  // namespace
}  // namespace hew::pose
