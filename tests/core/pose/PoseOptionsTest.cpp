// The options of PoseTypes.h that serve the section 4.10 study: the raw rows of fig. 4.12a,
// the on-axis reference point of fig. 4.19, and the divergence stop of a coplanar branch
// (fig. 4.8).
#include "PoseTestData.h"
#include "geometry/Rotation.h"
#include "pose/ParaperspectivePose.h"
#include "pose/PoseSolver.h"
#include "pose/WeakPerspectivePose.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace hew::pose {
namespace {

double orthogonalityDefect(const Eigen::Matrix3d& m) {
  return (m * m.transpose() - Eigen::Matrix3d::Identity()).norm();
}

// A camera `distance` from `target`, at elevation/azimuth (fig. 4.17), looking at it.
geometry::Rigid3 lookAt(const Eigen::Vector3d& target, double distance, double elevationDeg,
                        double azimuthDeg) {
  const double el = elevationDeg * M_PI / 180, az = azimuthDeg * M_PI / 180;
  const Eigen::Vector3d centre =
      target + distance * Eigen::Vector3d(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az),
                                          std::sin(el));
  const Eigen::Vector3d zc = (target - centre).normalized();
  const Eigen::Vector3d xc(-std::sin(az), std::cos(az), 0.0);
  Eigen::Matrix3d objectFromCameraRotation;
  objectFromCameraRotation << xc, zc.cross(xc), zc;
  return geometry::Rigid3(objectFromCameraRotation, centre).inverse();
}

// Fig. 4.12a's plain curve: with orthogonalizeAtConvergence off the rows (i, j, k) come back
// as estimated. On noisy images they are measurably not orthogonal, yet the section 4.10
// orientation error computed from R_trueᵀ R_raw (trace and antisymmetric part) is finite and,
// to first order, that of the nearest rotation; on exact images they are the true rotation.
TEST(PoseOptions, RawRowsAreNotOrthogonalWithAFiniteError) {
  std::mt19937 rng(41);
  const PinholeIntrinsics k = test::testIntrinsics();
  PoseOptions raw;
  raw.orthogonalizeAtConvergence = false;
  double defectSum = 0, gapSum = 0, errorSum = 0;
  const int trials = 100;
  for (int trial = 0; trial < trials; ++trial) {
    const geometry::Rigid3 truth(test::randomEulerRotation(rng), Eigen::Vector3d(0, 0, 0.4));
    const test::Scene s = test::makeScene(test::tetrahedronModel(0.1), truth, k, 1.0, &rng);
    const auto r = estimateParaperspectivePose(s.model, s.pixels, k, raw);
    const auto once = estimateParaperspectivePose(s.model, s.pixels, k);
    ASSERT_TRUE(r && once) << trial;
    EXPECT_EQ(r->method, "paraperspective-raw-rows");
    EXPECT_LT(orthogonalityDefect(once->cameraFromObject.rotation()), 1e-12);
    const Eigen::Matrix3d& m = r->cameraFromObject.rotation();
    const double e = geometry::rotationAngle(truth.rotation().transpose() * m);
    ASSERT_TRUE(std::isfinite(e));
    const double eOnce =
        geometry::angleBetween(once->cameraFromObject.rotation(), truth.rotation());
    defectSum += orthogonalityDefect(m);
    gapSum += std::abs(e - eOnce);
    errorSum += eOnce;
  }
  EXPECT_GT(defectSum / trials, 1e-3);                   // not a rotation (measured: ~0.05)
  EXPECT_LT(gapSum / trials, 0.05 * errorSum / trials);  // first order: the same error
  // Exact images: the raw rows are the rotation, for both linear iterations.
  const geometry::Rigid3 truth(test::randomEulerRotation(rng), Eigen::Vector3d(0.05, 0, 0.5));
  const test::Scene exact = test::makeScene(test::cubeModel(0.1), truth, k);
  raw.epsilonTolerance = 1e-14;
  raw.maxIterations = 500;
  const auto p = estimateParaperspectivePose(exact.model, exact.pixels, k, raw);
  const auto w = estimateWeakPerspectivePose(exact.model, exact.pixels, k, raw);
  ASSERT_TRUE(p && w);
  EXPECT_EQ(w->method, "weak-perspective-raw-rows");
  EXPECT_LT((p->cameraFromObject.rotation() - truth.rotation()).norm(), 1e-9);
  EXPECT_LT((w->cameraFromObject.rotation() - truth.rotation()).norm(), 1e-9);
}

// The refined and nonlinear methods start from a rotation whatever the option says.
TEST(PoseOptions, RefinedMethodsIgnoreRawRows) {
  std::mt19937 rng(43);
  const PinholeIntrinsics k = test::testIntrinsics();
  PoseOptions raw;
  raw.orthogonalizeAtConvergence = false;
  const geometry::Rigid3 truth(test::randomEulerRotation(rng), Eigen::Vector3d(0, 0, 0.4));
  const test::Scene s = test::makeScene(test::tetrahedronModel(0.1), truth, k, 1.0, &rng);
  for (PoseMethod m : {PoseMethod::ParaperspectiveRefined, PoseMethod::Nonlinear}) {
    const auto r = estimatePose(m, s.model, s.pixels, k, raw);
    ASSERT_TRUE(r) << poseMethodName(m);
    EXPECT_EQ(r->method, poseMethodName(m));
    EXPECT_LT(orthogonalityDefect(r->cameraFromObject.rotation()), 1e-9) << poseMethodName(m);
  }
}

// Fig. 4.19: with the camera looking at a corner of the square, ClosestToOpticalAxis takes
// that corner as P_0 (here not the first point), x0 ≈ y0 ≈ 0, and the weak-perspective and
// paraperspective iterations coincide step by step: same iteration counts, same poses of both
// branches. With P_0 at another corner (off axis) they take different paths (their fixed
// points still agree for 4 points).
TEST(PoseOptions, OnAxisReferenceMakesWeakAndParaCoincide) {
  std::mt19937 rng(47);
  const PinholeIntrinsics k = test::testIntrinsics();
  const std::vector<Eigen::Vector3d> square = {{0, 0, 0}, {0.1, 0, 0}, {0.1, 0.1, 0}, {0, 0.1, 0}};
  PoseOptions onAxis;
  onAxis.reference = ReferencePointRule::ClosestToOpticalAxis;
  PoseOptions first;
  first.reference = ReferencePointRule::First;
  double gap = 0;
  int worstOnAxis = 0, differOffAxis = 0;
  const int trials = 40;
  for (int trial = 0; trial < trials; ++trial) {
    const geometry::Rigid3 truth = lookAt(square[2], 0.8, 35 + trial, 9.0 * trial);
    const test::Scene s = test::makeScene(square, truth, k, 0.5, &rng);
    const auto w = estimateWeakPerspectivePose(s.model, s.pixels, k, onAxis);
    const auto p = estimateParaperspectivePose(s.model, s.pixels, k, onAxis);
    const auto w0 = estimateWeakPerspectivePose(s.model, s.pixels, k, first);
    const auto p0 = estimateParaperspectivePose(s.model, s.pixels, k, first);
    ASSERT_TRUE(w && p && w0 && p0) << trial;
    EXPECT_EQ(w->referencePoint, 2);
    EXPECT_EQ(p->referencePoint, 2);
    EXPECT_EQ(w0->referencePoint, 0);
    ASSERT_EQ(w->solutions.size(), p->solutions.size()) << trial;
    for (size_t i = 0; i < w->solutions.size(); ++i)
      gap = std::max(gap, geometry::angleBetween(w->solutions[i].cameraFromObject.rotation(),
                                                 p->solutions[i].cameraFromObject.rotation()));
    worstOnAxis = std::max(worstOnAxis, std::abs(w->iterations - p->iterations));
    if (std::abs(w0->iterations - p0->iterations) > 2) ++differOffAxis;
  }
  EXPECT_LT(gap, 1e-6);  // radians
  // x0, y0 are the noise of P_0's image only: at most one iteration apart per branch.
  EXPECT_LE(worstOnAxis, 2);
  EXPECT_GE(differOffAxis, trials / 4);  // the on-axis choice is what makes them coincide
}

// Fig. 4.8: near-frontal views of 4 coplanar points at 6× often make the bad branch alternate
// between the two roots of (4.36) for ever; without the stall rule it runs to the cap
// (N_a + N_b − 1 ≥ 100). With it, such a branch stops after a few tens of iterations. The
// answers are the same, and `iterations` counts the converged branches only. (A branch that
// creeps, its ε change shrinking by more than 1 % per iteration, still runs to the cap.)
TEST(PoseOptions, DivergingCoplanarBranchStopsEarly) {
  std::mt19937 rng(53);
  const PinholeIntrinsics k = test::testIntrinsics();
  const std::vector<Eigen::Vector3d> square = {{0, 0, 0}, {0.1, 0, 0}, {0.1, 0.1, 0}, {0, 0.1, 0}};
  PoseOptions stallOff;
  stallOff.epsilonTolerance = 1e-6;
  stallOff.coplanarStallIterations = 0;
  PoseOptions stallOn = stallOff;
  stallOn.coplanarStallIterations = 10;
  int capped = 0, stopped = 0;
  for (int trial = 0; trial < 96; ++trial) {
    const geometry::Rigid3 truth = lookAt(Eigen::Vector3d(0.05, 0.05, 0), 0.6, 80, 3.75 * trial);
    const test::Scene s = test::makeScene(square, truth, k, 0.5, &rng);
    const auto off = estimateParaperspectivePose(s.model, s.pixels, k, stallOff);
    const auto on = estimateParaperspectivePose(s.model, s.pixels, k, stallOn);
    ASSERT_EQ(bool(off), bool(on)) << trial;
    if (!off) continue;
    EXPECT_EQ((on->cameraFromObject.rotation() - off->cameraFromObject.rotation()).norm(), 0.0);
    EXPECT_EQ(on->solutions.size(), off->solutions.size()) << trial;
    EXPECT_EQ(on->iterations, off->iterations) << trial;
    EXPECT_LE(on->iterationsRun, off->iterationsRun) << trial;
    if (off->iterationsRun < stallOff.maxIterations) {
      EXPECT_EQ(on->iterationsRun, off->iterationsRun) << trial;
      continue;
    }
    ++capped;
    EXPECT_LT(on->iterations, 50) << trial;  // the capped branch is not counted
    if (on->iterationsRun < 50) ++stopped;
  }
  EXPECT_GE(capped, 10);  // measured 8 in the first 48 of these views
  EXPECT_GE(stopped, 6);  // measured 5 of those 8
}

TEST(PoseOptions, CheckRejectsNegativeStallIterations) {
  PoseOptions o;
  o.coplanarStallIterations = -1;
  std::string why;
  EXPECT_FALSE(o.check(&why));
  EXPECT_NE(why.find("coplanarStallIterations"), std::string::npos);
}

}  // namespace
}  // namespace hew::pose
