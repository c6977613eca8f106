#include "PoseTestData.h"
#include "pose/PoseSolver.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace hew::pose {
namespace {

const PoseMethod kThesisMethods[] = {PoseMethod::WeakPerspective, PoseMethod::Paraperspective,
                                     PoseMethod::ParaperspectiveOrthogonal,
                                     PoseMethod::ParaperspectiveRefined, PoseMethod::Nonlinear};

TEST(DegenerateInput, FewerThanFourPoints) {
  const PinholeIntrinsics k = test::testIntrinsics();
  const std::vector<Eigen::Vector3d> model = {{0, 0, 0}, {0.1, 0, 0}, {0, 0.1, 0}};
  const std::vector<Eigen::Vector2d> px = {{320, 240}, {400, 240}, {320, 320}};
  for (PoseMethod m : kThesisMethods) {
    const auto r = estimatePose(m, model, px, k);
    ASSERT_FALSE(r);
    EXPECT_EQ(r.status().code(), StatusCode::InvalidInput);
    EXPECT_NE(r.status().message().find("at least 4"), std::string::npos);
  }
}

TEST(DegenerateInput, CollinearModel) {
  const PinholeIntrinsics k = test::testIntrinsics();
  std::vector<Eigen::Vector3d> model;
  for (int i = 0; i < 6; ++i) model.emplace_back(0.02 * i, 0.01 * i, 0.0);
  const test::Scene s =
      test::makeScene(model, geometry::Rigid3(Eigen::Matrix3d::Identity(), {0, 0, 0.5}), k);
  // Every method, OpenCV's included: opencv-iterative used to return a pose (review D15).
  for (PoseMethod m : kThesisMethods) {
    const auto r = estimatePose(m, s.model, s.pixels, k);
    ASSERT_FALSE(r);
    EXPECT_EQ(r.status().code(), StatusCode::Degenerate) << poseMethodName(m);
    EXPECT_NE(r.status().message().find("collinear"), std::string::npos);
  }
  for (PoseMethod m : {PoseMethod::OpenCvIterative, PoseMethod::OpenCvEpnp, PoseMethod::OpenCvSqpnp,
                       PoseMethod::OpenCvIppe}) {
    const auto r = estimatePose(m, s.model, s.pixels, k);
    ASSERT_FALSE(r) << poseMethodName(m);
    EXPECT_EQ(r.status().code(), StatusCode::Degenerate) << poseMethodName(m);
    EXPECT_NE(r.status().message().find("collinear"), std::string::npos) << r.status().message();
  }
  // All points at one place: refused as well, by every method.
  const std::vector<Eigen::Vector3d> same(6, Eigen::Vector3d(0.1, 0.2, 0.0));
  const std::vector<Eigen::Vector2d> px(6, Eigen::Vector2d(330, 250));
  for (PoseMethod m : {PoseMethod::Paraperspective, PoseMethod::OpenCvIterative}) {
    const auto r = estimatePose(m, same, px, k);
    ASSERT_FALSE(r) << poseMethodName(m);
    EXPECT_EQ(r.status().code(), StatusCode::Degenerate) << poseMethodName(m);
  }
}

TEST(DegenerateInput, MismatchedSizesAndNonFinite) {
  const PinholeIntrinsics k = test::testIntrinsics();
  const std::vector<Eigen::Vector3d> model = test::cubeModel(0.1);
  std::vector<Eigen::Vector2d> px(7, Eigen::Vector2d(300, 200));
  for (PoseMethod m : kThesisMethods)
    EXPECT_EQ(estimatePose(m, model, px, k).status().code(), StatusCode::InvalidInput);
  px.resize(8, Eigen::Vector2d(NAN, 1));
  for (PoseMethod m : kThesisMethods)
    EXPECT_EQ(estimatePose(m, model, px, k).status().code(), StatusCode::InvalidInput);
  PinholeIntrinsics bad = k;
  bad.fx = -1;
  EXPECT_EQ(
      estimatePose(PoseMethod::Paraperspective, model, std::vector<Eigen::Vector2d>(8, {1, 1}), bad)
          .status()
          .code(),
      StatusCode::InvalidInput);
}

// Image points that no pose with every point in front of the camera explains (the cube seen
// with half its points behind the camera) give an error, never a pose.
TEST(DegenerateInput, PointsBehindTheCamera) {
  const PinholeIntrinsics k = test::testIntrinsics();
  const std::vector<Eigen::Vector3d> model = test::cubeModel(0.1);
  std::vector<Eigen::Vector2d> px;
  const geometry::Rigid3 pose(Eigen::Matrix3d::Identity(), Eigen::Vector3d(-0.05, -0.05, -0.05));
  for (const Eigen::Vector3d& p : model) {
    const Eigen::Vector3d q = pose * p;
    px.emplace_back(k.fx * q.x() / q.z() + k.cx, k.fy * q.y() / q.z() + k.cy);
  }
  for (PoseMethod m : kThesisMethods) {
    const auto r = estimatePose(m, model, px, k);
    EXPECT_FALSE(r) << poseMethodName(m) << " returned a pose";
    if (!r) EXPECT_FALSE(r.status().message().empty());
  }
}

// Fig. 4.16: very close and far off axis the weak-perspective iteration diverges for some
// orientations; divergence is reported (NotConverged), never returned as a pose, and every
// returned pose fits the image.
TEST(DegenerateInput, DivergenceIsReported) {
  std::mt19937 rng(47);
  const PinholeIntrinsics k = test::testIntrinsics();
  int diverged = 0;
  const double angle = 45.0 * M_PI / 180;
  for (int trial = 0; trial < 300; ++trial) {
    const double z = 0.2;
    const geometry::Rigid3 truth(test::randomEulerRotation(rng),
                                 Eigen::Vector3d(z * std::tan(angle), 0, z));
    const test::Scene s = test::makeScene(test::tetrahedronModel(0.1), truth, k);
    bool front = true;
    for (const auto& p : s.model) front = front && (truth * p).z() > 0.01;
    if (!front) continue;
    PoseOptions o;
    o.reference = ReferencePointRule::First;
    const auto r = estimatePose(PoseMethod::WeakPerspective, s.model, s.pixels, k, o);
    if (!r) {
      ++diverged;
      EXPECT_EQ(r.status().code(), StatusCode::NotConverged) << r.status().toString();
    } else {
      EXPECT_LT(r->reprojectionRmsPx, 1e-3);
    }
  }
  EXPECT_GT(diverged, 0);
}

}  // namespace
}  // namespace hew::pose
