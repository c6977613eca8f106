// Real data: the 13 chessboard images of ../shared/datasets/chessboard-13-intrinsics with
// OpenCV's published intrinsics (distortion removed by undistorting the corners first). No
// ground-truth pose exists: the thesis' methods are compared with OpenCV's on the same corners.
#include "geometry/Rotation.h"
#include "pose/NonlinearPose.h"
#include "pose/OpenCvPose.h"
#include "pose/PoseSolver.h"

#include <gtest/gtest.h>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <cstdio>

namespace hew::pose {
namespace {

TEST(RealChessboardPose, AgreesWithOpenCv) {
  PinholeIntrinsics k;  // reference.json "opencv"
  k.fx = k.fy = 535.92;
  k.cx = 342.28;
  k.cy = 235.57;
  k.distortion = {-0.2664, -0.0386, 0.00178, -0.00028, 0.2384};
  std::vector<Eigen::Vector3d> model;
  for (int r = 0; r < 6; ++r)
    for (int c = 0; c < 9; ++c) model.emplace_back(0.025 * c, 0.025 * r, 0.0);
  int images = 0;
  for (int i = 1; i <= 13; ++i) {
    char name[64];
    std::snprintf(name, sizeof name, "/chessboard-13-intrinsics/chessboard-%02d.jpg", i);
    const cv::Mat grey = cv::imread(std::string(HEW_DATASETS_DIR) + name, cv::IMREAD_GRAYSCALE);
    ASSERT_FALSE(grey.empty()) << name;
    std::vector<cv::Point2f> corners;
    if (!cv::findChessboardCorners(grey, cv::Size(9, 6), corners)) continue;
    cv::cornerSubPix(grey, corners, cv::Size(11, 11), cv::Size(-1, -1),
                     cv::TermCriteria(cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 30, 0.01));
    std::vector<Eigen::Vector2d> pixels;
    for (const auto& p : corners) pixels.emplace_back(p.x, p.y);
    ++images;
    const auto cvIter = estimateOpenCvPose(OpenCvPnp::Iterative, model, pixels, k);
    ASSERT_TRUE(cvIter) << cvIter.status().toString();
    EXPECT_LT(cvIter->reprojectionRmsPx, 2.0) << name;
    for (PoseMethod m : {PoseMethod::Paraperspective, PoseMethod::WeakPerspective,
                         PoseMethod::ParaperspectiveRefined, PoseMethod::Nonlinear}) {
      const auto r = estimatePose(m, model, pixels, k);
      ASSERT_TRUE(r) << poseMethodName(m) << " " << name << ": " << r.status().toString();
      EXPECT_TRUE(r->coplanar);
      const double angle = geometry::angleBetween(r->cameraFromObject.rotation(),
                                                  cvIter->cameraFromObject.rotation()) *
                           180 / M_PI;
      const double dt =
          (r->cameraFromObject.translation() - cvIter->cameraFromObject.translation()).norm();
      if (m == PoseMethod::Nonlinear || m == PoseMethod::ParaperspectiveRefined) {
        // Nearly OpenCV's Levenberg–Marquardt pose: ours minimises the error of the undistorted
        // points (× focal), OpenCV's the distorted pixel error, hence a small difference.
        EXPECT_LT(angle, 0.05) << poseMethodName(m) << " " << name;
        EXPECT_LT(dt, 2e-4) << poseMethodName(m) << " " << name;
        EXPECT_NEAR(r->reprojectionRmsPx, cvIter->reprojectionRmsPx, 0.02) << name;
      } else {
        EXPECT_LT(angle, 2.0) << poseMethodName(m) << " " << name;
        EXPECT_LT(dt, 0.01 * cvIter->cameraFromObject.translation().norm()) << name;
        EXPECT_LT(r->reprojectionRmsPx, 2.0) << poseMethodName(m) << " " << name;
      }
    }
  }
  EXPECT_GE(images, 10);
}

}  // namespace
}  // namespace hew::pose
