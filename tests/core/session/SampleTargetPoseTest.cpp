// estimateSampleTargetPose: the thesis methods of core/pose against OpenCV's PnP on a
// synthetic planar board (coplanar points, section 4.5.3), and the fall-back to OpenCV.
#include "geometry/Rotation.h"
#include "session/SampleTargetPose.h"

#include <gtest/gtest.h>

namespace {

using hew::geometry::Rigid3;

hew::camera::CameraIntrinsics camera() {
  hew::camera::CameraIntrinsics k;
  k.width = 640;
  k.height = 480;
  k.fx = 610;
  k.fy = 605;
  k.cx = 322;
  k.cy = 241;
  return k;
}

hew::targets::TargetDetection board(const hew::camera::CameraIntrinsics& k,
                                    const Rigid3& cameraFromTarget) {
  hew::targets::TargetDetection d;
  d.found = true;
  d.detector = "synthetic";
  for (int r = 0; r < 6; ++r)
    for (int c = 0; c < 9; ++c) {
      const Eigen::Vector3d p(0.025 * c, 0.025 * r, 0.0);
      const Eigen::Vector3d q = cameraFromTarget.rotation() * p + cameraFromTarget.translation();
      d.pointIds.push_back(r * 9 + c);
      d.objectPoints.push_back(p);
      d.imagePoints.emplace_back(k.fx * q.x() / q.z() + k.cx, k.fy * q.y() / q.z() + k.cy);
    }
  return d;
}

}  // namespace

TEST(SampleTargetPose, ThesisMethodsRecoverTheSyntheticPose) {
  const auto k = camera();
  const Rigid3 truth(hew::geometry::rotationFromRotationVector({0.3, -0.4, 0.1}),
                     {-0.08, -0.05, 0.55});
  const auto d = board(k, truth);
  for (const std::string m :
       {"opencv", "paraperspective", "paraperspective-refined", "nonlinear"}) {
    auto r = hew::session::estimateSampleTargetPose(d, k, {}, m);
    ASSERT_TRUE(r.hasValue()) << m << ": " << r.status().message();
    EXPECT_EQ(r->method, m);
    EXPECT_TRUE(r->fallback.empty()) << r->fallback;
    EXPECT_LT(hew::geometry::angleBetween(r->pose.cameraFromTarget.rotation(), truth.rotation()),
              1e-6)
        << m;
    EXPECT_LT((r->pose.cameraFromTarget.translation() - truth.translation()).norm(), 1e-6) << m;
    EXPECT_LT(r->pose.rmsPx, 1e-5) << m;
    EXPECT_EQ(r->pose.residualsPx.size(), d.size());
    if (m != "opencv") {
      // Coplanar: both branches of fig. 4.8 are kept, best first.
      ASSERT_GE(r->pose.solutions.size(), 1u) << m;
      for (size_t i = 1; i < r->pose.solutions.size(); ++i)
        EXPECT_GE(r->pose.solutions[i].rmsPx, r->pose.solutions[0].rmsPx);
    }
  }
}

TEST(SampleTargetPose, FailingThesisMethodFallsBackToOpenCv) {
  const auto k = camera();
  const Rigid3 truth(hew::geometry::rotationFromRotationVector({0.2, 0.1, 0.0}),
                     {-0.1, -0.06, 0.6});
  auto d = board(k, truth);
  // ±0.3 px alternating noise, and a thesis limit of 0.01 px RMS the pose cannot meet.
  for (size_t i = 0; i < d.size(); ++i)
    d.imagePoints[i] += Eigen::Vector2d(i % 2 ? 0.3 : -0.3, i % 3 ? -0.3 : 0.3);
  hew::pose::PoseOptions strict;
  strict.maxReprojectionRmsPx = 0.01;
  auto r = hew::session::estimateSampleTargetPose(d, k, {}, "paraperspective", strict);
  ASSERT_TRUE(r.hasValue()) << r.status().message();
  EXPECT_EQ(r->method, "opencv");
  EXPECT_NE(r->fallback.find("paraperspective failed"), std::string::npos) << r->fallback;
  EXPECT_GT(r->pose.rmsPx, 0.1);
  EXPECT_LT(r->pose.rmsPx, 1.0);
  EXPECT_LT((r->pose.cameraFromTarget.translation() - truth.translation()).norm(), 5e-3);
  // Unknown method names are refused.
  EXPECT_FALSE(hew::session::isTargetPoseMethod("posit"));
  EXPECT_FALSE(hew::session::estimateSampleTargetPose(d, k, {}, "posit").hasValue());
}
