#include "PoseTestData.h"
#include "pose/LinePose.h"
#include "pose/NonlinearPose.h"

#include <gtest/gtest.h>

#include <random>

namespace hew::pose {
namespace {

// Image line through the projections of two points, in pixels.
Eigen::Vector3d imageLine(const geometry::Rigid3& pose, const PinholeIntrinsics& k,
                          const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector2d pa = projectToPixel(k, pose * a), pb = projectToPixel(k, pose * b);
  return Eigen::Vector3d(pa.x(), pa.y(), 1.0).cross(Eigen::Vector3d(pb.x(), pb.y(), 1.0));
}

LinePoseInput makeInput(const std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>>& segments,
                        const Eigen::Vector3d& reference, const geometry::Rigid3& pose,
                        const PinholeIntrinsics& k) {
  LinePoseInput in;
  for (const auto& [a, b] : segments) in.lines.push_back({a, b - a, imageLine(pose, k, a, b)});
  in.referenceInObject = reference;
  in.referencePixel = projectToPixel(k, pose * reference);
  return in;
}

PoseOptions tight() {
  PoseOptions o;
  o.epsilonTolerance = 1e-14;
  o.maxIterations = 1000;
  return o;
}

// Sections 4.4.3 / 4.5.4: cube edges (non-coplanar), noise-free, both projections.
TEST(LinePose, NoiseFreeCubeEdges) {
  std::mt19937 rng(31);
  const PinholeIntrinsics k = test::testIntrinsics();
  const std::vector<Eigen::Vector3d> c = test::cubeModel(0.1);
  const std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> edges = {
      {c[0], c[1]}, {c[0], c[2]}, {c[0], c[4]}, {c[1], c[3]},
      {c[2], c[6]}, {c[4], c[5]}, {c[3], c[7]}, {c[5], c[7]}};
  for (int trial = 0; trial < 100; ++trial) {
    const geometry::Rigid3 truth(test::randomEulerRotation(rng),
                                 Eigen::Vector3d(0.03, -0.02, 0.7 + 0.004 * trial));
    const LinePoseInput in = makeInput(edges, c[0], truth, k);
    for (LineProjection p : {LineProjection::Paraperspective, LineProjection::WeakPerspective}) {
      const auto r = estimateLinePose(p, in, k, tight());
      ASSERT_TRUE(r) << trial << ": " << r.status().toString();
      EXPECT_LT((r->cameraFromObject.rotation() - truth.rotation()).norm(), 1e-9) << trial;
      EXPECT_LT((r->cameraFromObject.translation() - truth.translation()).norm(),
                1e-9 * truth.translation().norm());
      EXPECT_LT(r->reprojectionRmsPx, 1e-6);
      EXPECT_FALSE(r->coplanar);
    }
    const auto n = estimateNonlinearLinePose(in, k, tight());
    ASSERT_TRUE(n) << n.status().toString();
    EXPECT_LT((n->cameraFromObject.rotation() - truth.rotation()).norm(), 1e-9) << trial;
  }
}

// Coplanar lines (a square, its diagonals) through P_0: solved as coplanar points, the best
// of the two solutions is the true pose.
TEST(LinePose, NoiseFreeCoplanarLines) {
  std::mt19937 rng(37);
  const PinholeIntrinsics k = test::testIntrinsics();
  const Eigen::Vector3d a(0, 0, 0), b(0.1, 0, 0), c(0.1, 0.1, 0), d(0, 0.1, 0), m(0.05, 0.02, 0);
  const std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> segments = {
      {a, b}, {b, c}, {c, d}, {d, a}, {a, c}, {b, m}};
  int two = 0;
  for (int trial = 0; trial < 300; ++trial) {
    Eigen::Matrix3d r = test::randomEulerRotation(rng);
    const double facing = std::abs((r * Eigen::Vector3d::UnitZ()).z());
    if (facing < 0.42 || facing > 0.9) continue;  // plane 25°–65° from frontal
    const geometry::Rigid3 truth(r, Eigen::Vector3d(-0.05, 0.02, 0.6));
    const LinePoseInput in = makeInput(segments, a, truth, k);
    const auto res = estimateLinePose(LineProjection::Paraperspective, in, k, tight());
    ASSERT_TRUE(res) << trial << ": " << res.status().toString();
    EXPECT_TRUE(res->coplanar);
    ASSERT_GE(res->solutions.size(), 1u);
    EXPECT_LT((res->solutions[0].cameraFromObject.rotation() - truth.rotation()).norm(), 1e-9)
        << trial;
    EXPECT_LT((res->solutions[0].cameraFromObject.translation() - truth.translation()).norm(),
              1e-9);
    if (res->solutions.size() == 2) ++two;
  }
  EXPECT_GT(two, 10);
}

TEST(LinePose, TooFewOrDegenerateLines) {
  const PinholeIntrinsics k = test::testIntrinsics();
  LinePoseInput in;
  in.lines.push_back({{0, 0, 0}, {1, 0, 0}, {0, 1, -240}});
  in.lines.push_back({{0, 0, 0}, {1, 0, 0}, {0, 1, -240}});
  EXPECT_EQ(estimateLinePose(LineProjection::Paraperspective, in, k).status().code(),
            StatusCode::InvalidInput);
  in.lines.push_back({{0, 0, 0}, {2, 0, 0}, {0, 1, -240}});
  EXPECT_EQ(estimateLinePose(LineProjection::Paraperspective, in, k).status().code(),
            StatusCode::Degenerate);
  PinholeIntrinsics distorted = k;
  distorted.distortion = {0.1, 0, 0, 0};
  EXPECT_EQ(estimateLinePose(LineProjection::Paraperspective, in, distorted).status().code(),
            StatusCode::InvalidInput);
}

}  // namespace
}  // namespace hew::pose
