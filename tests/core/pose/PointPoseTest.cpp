#include "PoseTestData.h"
#include "pose/NonlinearPose.h"
#include "pose/ParaperspectivePose.h"
#include "pose/PoseSolver.h"
#include "pose/WeakPerspectivePose.h"

#include <gtest/gtest.h>

#include <random>

namespace hew::pose {
namespace {

using test::makeScene;

PoseOptions tightOptions() {
  PoseOptions o;
  o.epsilonTolerance = 1e-14;
  o.maxIterations = 500;
  return o;
}

void expectSamePose(const geometry::Rigid3& got, const geometry::Rigid3& truth, double tol,
                    const std::string& what) {
  EXPECT_LT((got.rotation() - truth.rotation()).norm(), tol) << what;
  EXPECT_LT((got.translation() - truth.translation()).norm(), tol * truth.translation().norm())
      << what;
}

// Noise-free non-coplanar models at 4–12 times their size, on and off axis: every linear
// method recovers the pose to 1e-9 (rotation entries; translation relative).
TEST(PointPose, NoiseFreeNonCoplanarRecovery) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> distance(0.4, 1.2), lateral(-0.25, 0.25);
  const PinholeIntrinsics k = test::testIntrinsics();
  int runs = 0;
  for (int trial = 0; trial < 300; ++trial) {
    std::vector<Eigen::Vector3d> model = trial % 3 == 0 ? test::cubeModel(0.1)
                                         : trial % 3 == 1
                                             ? test::tetrahedronModel(0.1)
                                             : test::randomModel(4 + trial % 8, 0.1, rng);
    const double z = distance(rng);
    const geometry::Rigid3 truth(test::randomEulerRotation(rng),
                                 Eigen::Vector3d(lateral(rng) * z, lateral(rng) * z, z));
    const test::Scene s = makeScene(model, truth, k);
    for (PoseMethod m :
         {PoseMethod::Paraperspective, PoseMethod::ParaperspectiveOrthogonal,
          PoseMethod::WeakPerspective, PoseMethod::ParaperspectiveRefined, PoseMethod::Nonlinear}) {
      const auto r = estimatePose(m, s.model, s.pixels, k, tightOptions());
      ASSERT_TRUE(r) << poseMethodName(m) << " trial " << trial << ": " << r.status().toString();
      expectSamePose(r->cameraFromObject, truth, 1e-9,
                     std::string(poseMethodName(m)) + " trial " + std::to_string(trial));
      EXPECT_TRUE(r->converged);
      EXPECT_FALSE(r->coplanar);
      EXPECT_LT(r->reprojectionRmsPx, 1e-6);
      EXPECT_EQ(r->method, poseMethodName(m));
      ++runs;
    }
  }
  EXPECT_EQ(runs, 1500);
}

// Section 4.9: P_0 is the model point whose image is nearest the image centroid.
TEST(PointPose, ReferencePointClosestToImageCentroid) {
  const PinholeIntrinsics k = test::testIntrinsics();
  std::vector<Eigen::Vector3d> model = test::cubeModel(0.1);
  model.emplace_back(0.05, 0.05, 0.05);  // the centre projects near the centroid
  const geometry::Rigid3 truth(Eigen::Matrix3d::Identity(), Eigen::Vector3d(-0.05, -0.05, 0.6));
  const test::Scene s = makeScene(model, truth, k);
  const auto r = estimateParaperspectivePose(s.model, s.pixels, k);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->referencePoint, 8);
  PoseOptions first;
  first.reference = ReferencePointRule::First;
  const auto f = estimateParaperspectivePose(s.model, s.pixels, k, first);
  ASSERT_TRUE(f);
  EXPECT_EQ(f->referencePoint, 0);
}

// Far off axis and close (fig. 4.15): the paraperspective iteration needs fewer iterations
// than the weak-perspective one on average; both reach the same pose.
TEST(PointPose, ParaperspectiveConvergesFasterOffAxis) {
  std::mt19937 rng(5);
  const PinholeIntrinsics k = test::testIntrinsics();
  double weak = 0, para = 0;
  int both = 0;
  const double angle = 30.0 * M_PI / 180.0;
  for (int trial = 0; trial < 200; ++trial) {
    const double z = 0.6;
    const geometry::Rigid3 truth(test::randomEulerRotation(rng),
                                 Eigen::Vector3d(z * std::tan(angle), 0, z));
    const test::Scene s = makeScene(test::tetrahedronModel(0.1), truth, k);
    PoseOptions o;
    o.reference = ReferencePointRule::First;
    const auto w = estimateWeakPerspectivePose(s.model, s.pixels, k, o);
    const auto p = estimateParaperspectivePose(s.model, s.pixels, k, o);
    ASSERT_TRUE(p) << p.status().toString();
    if (!w) continue;
    weak += w->iterations;
    para += p->iterations;
    ++both;
  }
  ASSERT_GT(both, 150);
  EXPECT_LT(para / both, weak / both);
}

// Distortion is removed by undistorting the points first: exact recovery still.
TEST(PointPose, DistortedPixelsAreUndistortedFirst) {
  std::mt19937 rng(3);
  PinholeIntrinsics k = test::testIntrinsics();
  k.distortion = {-0.2, 0.05, 0.001, -0.0005, 0.01};
  for (int trial = 0; trial < 50; ++trial) {
    const geometry::Rigid3 truth(test::randomEulerRotation(rng), Eigen::Vector3d(0.05, -0.03, 0.7));
    const test::Scene s = makeScene(test::cubeModel(0.1), truth, k);
    const auto r = estimateParaperspectivePose(s.model, s.pixels, k, tightOptions());
    ASSERT_TRUE(r) << r.status().toString();
    expectSamePose(r->cameraFromObject, truth, 1e-8, "distorted");
    EXPECT_LT(r->reprojectionRmsPx, 1e-5);
  }
}

// With image noise the pose stays close to the truth, and the nonlinear refinement does not
// increase the reprojection error of the linear pose.
TEST(PointPose, NoisyImagesGiveCloseEstimates) {
  std::mt19937 rng(17);
  const PinholeIntrinsics k = test::testIntrinsics();
  for (int trial = 0; trial < 100; ++trial) {
    const geometry::Rigid3 truth(test::randomEulerRotation(rng), Eigen::Vector3d(0.02, 0.01, 0.6));
    const test::Scene s = makeScene(test::cubeModel(0.1), truth, k, 0.5, &rng);
    const auto p = estimateParaperspectivePose(s.model, s.pixels, k);
    const auto n = estimateNonlinearPose(s.model, s.pixels, k);
    ASSERT_TRUE(p && n);
    EXPECT_LT(test::rotationErrorDeg(p->cameraFromObject.rotation(), truth.rotation()), 3.0);
    EXPECT_LT((p->cameraFromObject.translation() - truth.translation()).norm() / 0.6, 0.03);
    EXPECT_LE(n->reprojectionRmsPx, p->reprojectionRmsPx + 1e-9);
    EXPECT_LT(n->reprojectionRmsPx, 1.0);
  }
}

}  // namespace
}  // namespace hew::pose
