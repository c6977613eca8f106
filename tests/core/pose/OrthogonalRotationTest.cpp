#include "PoseTestData.h"
#include "geometry/Rotation.h"
#include "pose/OrthogonalRotation.h"

#include <gtest/gtest.h>

#include <random>

namespace hew::pose {
namespace {

// Section 4.7's quaternion method is the nearest rotation in the Frobenius sense: compare
// with the SVD projection on exact rotations, rotations near 0 and π, and noisy rows.
TEST(OrthogonalRotation, MatchesSvdProjection) {
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.0, 1.0);
  for (int trial = 0; trial < 3000; ++trial) {
    Eigen::Matrix3d r;
    if (trial == 0)
      r.setIdentity();
    else if (trial == 1)
      r = geometry::rotationFromAxisAngle(Eigen::Vector3d(1, 2, 3), M_PI);
    else if (trial == 2)
      r = geometry::rotationFromAxisAngle(Eigen::Vector3d(0, 0, 1), M_PI - 1e-9);
    else if (trial == 3)
      r = geometry::rotationFromAxisAngle(Eigen::Vector3d(1, 0, 0), 1e-9);
    else
      r = test::randomEulerRotation(rng);
    const double sigma = trial < 1000 ? 0.0 : (trial < 2000 ? 1e-3 : 0.2);
    Eigen::Matrix3d m = r;
    for (int i = 0; i < 9; ++i) m(i) += sigma * noise(rng);
    const Eigen::Matrix3d expected = geometry::projectToRotation(m);
    const Eigen::Matrix3d got = orthogonalRotationFromRows(m);
    ASSERT_TRUE(geometry::isRotation(got, 1e-12)) << trial;
    ASSERT_LT((got - expected).norm(), 1e-9) << "trial " << trial << " sigma " << sigma;
  }
}

}  // namespace
}  // namespace hew::pose
