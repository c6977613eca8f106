// Real data: the ViSP Franka eye-in-hand set (README of the dataset), its chessboard corners
// used as anonymous tracks (ids only join observations; neither the board geometry nor the
// camera file is used), against the target-based answers on the same images: OpenCV's
// calibrateCamera on the same corners (intrinsics) and ViSP's reference X.
#include "geometry/Rotation.h"
#include "selfcalib/SelfCalibration.h"
#include "selfcalib/Tracks.h"
#include "targets/TargetDetector.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/calib3d.hpp>

#include <cstdio>
#include <fstream>

namespace hew::selfcalib {
namespace {

const std::string kDir = std::string(HEW_DATASETS_DIR) + "/visp-franka-eye-in-hand/";

geometry::Rigid3 readPose(int i) {
  // ViSP writes "data:" then one "  - [value]" line per entry (no %YAML header for
  // cv::FileStorage).
  std::ifstream f(kDir + "franka_pose_rPe_" + std::to_string(i) + ".yaml");
  std::vector<double> v;
  for (std::string line; std::getline(f, line);)
    if (const auto b = line.find("- ["); b != std::string::npos)
      v.push_back(std::stod(line.substr(b + 3)));
  EXPECT_EQ(v.size(), 6u);
  v.resize(6, 0.0);
  const Eigen::Vector3d t(v[0], v[1], v[2]), tu(v[3], v[4], v[5]);
  return {geometry::rotationFromRotationVector(tu), t};
}

geometry::Rigid3 fromTu(const nlohmann::json& j) {
  const auto t = j["t_m"].get<std::vector<double>>(),
             r = j["thetau_rad"].get<std::vector<double>>();
  return {geometry::rotationFromRotationVector({r[0], r[1], r[2]}), {t[0], t[1], t[2]}};
}

TEST(VispRealData, CornersAsAnonymousTracksAgainstTargetCalibration) {
  targets::TargetSpec spec;
  spec.squareSize = 0.0236;
  auto detector = targets::TargetDetector::create(spec);
  ASSERT_TRUE(detector.hasValue());
  std::vector<std::optional<targets::TargetDetection>> detections;
  std::vector<geometry::Rigid3> poses;
  std::vector<std::vector<cv::Point3f>> objectPoints;
  std::vector<std::vector<cv::Point2f>> imagePoints;
  for (int i = 1; i <= 8; ++i) {
    const targets::TargetDetection d =
        (*detector)->detectFile(kDir + "franka_image-" + std::to_string(i) + ".png");
    ASSERT_TRUE(d.found) << d.reason;
    detections.push_back(d);
    poses.push_back(readPose(i));
    objectPoints.emplace_back();
    imagePoints.emplace_back();
    for (size_t k = 0; k < d.size(); ++k) {
      objectPoints.back().emplace_back(d.objectPoints[k].x(), d.objectPoints[k].y(),
                                       d.objectPoints[k].z());
      imagePoints.back().emplace_back(d.imagePoints[k].x(), d.imagePoints[k].y());
    }
  }
  const TrackSet tracks = cornerTracks(detections);
  ASSERT_EQ(tracks.tracks.size(), 54u);
  SelfCalibOptions o;
  o.imageWidth = 640;
  o.imageHeight = 480;
  // Robot-pose noise in the bundle (the dataset's README: the target-based residuals are
  // 0.46 deg and 5.4 mm per sample, most of it the robot's).
  o.bundle.pixelSigma = 0.3;
  o.bundle.robotRotationSigmaDeg = 0.2;
  o.bundle.robotTranslationSigmaM = 0.002;
  NullProgress progress;
  auto r = runSelfCalibration(o, tracks, poses, progress, StopToken());
  ASSERT_TRUE(r.hasValue()) << r.status().message();
  // Target-based on the same corners: calibrateCamera (5 intrinsics with skew fixed at 0, no
  // distortion).
  cv::Mat k, dist;
  std::vector<cv::Mat> rv, tv;
  const double cvRms = cv::calibrateCamera(
      objectPoints, imagePoints, cv::Size(640, 480), k, dist, rv, tv,
      cv::CALIB_FIX_K1 | cv::CALIB_FIX_K2 | cv::CALIB_FIX_K3 | cv::CALIB_ZERO_TANGENT_DIST);
  std::ifstream f(kDir + "reference.json");
  const nlohmann::json ref = nlohmann::json::parse(f);
  const geometry::Rigid3 xRef = fromTu(ref["gripper_from_camera"]);
  const geometry::Rigid3 xSelf = r->cameraFromGripper.inverse();
  const double rotDeg = geometry::angleBetween(xSelf.rotation(), xRef.rotation()) * 180.0 / M_PI;
  const double transMm = 1000.0 * (xSelf.translation() - xRef.translation()).norm();
  const Intrinsics5& c = r->intrinsics;
  std::printf(
      "path %s, planarity %.3f px, start alpha %.1f, start X off ViSP by %.2f deg %.1f mm\n",
      r->path.c_str(), r->planarityRmsPx, r->startIntrinsics.alphaU,
      geometry::angleBetween(r->startCameraFromGripper.inverse().rotation(), xRef.rotation()) *
          180 / M_PI,
      1000 * (r->startCameraFromGripper.inverse().translation() - xRef.translation()).norm());
  std::printf(
      "self-calibrated: alpha_u %.2f alpha_v %.2f skew %.3f u_c %.2f v_c %.2f px, RMS %.3f px\n",
      c.alphaU, c.alphaV, c.skew, c.uc, c.vc, r->rmsPx);
  if (r->bundle && r->bundle->covarianceOk) {
    const auto& cv = r->bundle->covariance;
    std::printf(
        "sigma: alpha_u %.2f alpha_v %.2f skew %.3f u_c %.2f v_c %.2f px, X rot %.3f deg, X trans "
        "%.2f mm\n",
        std::sqrt(cv(0, 0)), std::sqrt(cv(1, 1)), std::sqrt(cv(2, 2)), std::sqrt(cv(3, 3)),
        std::sqrt(cv(4, 4)), std::sqrt(cv.block<3, 3>(5, 5).trace()) * 180 / M_PI,
        1000 * std::sqrt(cv.block<3, 3>(8, 8).trace()));
  }
  std::printf(
      "calibrateCamera: fx %.2f fy %.2f cx %.2f cy %.2f px, RMS %.3f px; factory fx %.2f fy %.2f "
      "cx %.2f cy %.2f\n",
      k.at<double>(0, 0), k.at<double>(1, 1), k.at<double>(0, 2), k.at<double>(1, 2), cvRms,
      ref["camera"]["fx"].get<double>(), ref["camera"]["fy"].get<double>(),
      ref["camera"]["cx"].get<double>(), ref["camera"]["cy"].get<double>());
  std::printf(
      "gripper_from_camera self t = (%.4f, %.4f, %.4f) m; vs ViSP reference: %.3f deg, %.2f mm\n",
      xSelf.translation().x(), xSelf.translation().y(), xSelf.translation().z(), rotDeg, transMm);
  for (size_t i = 0; i < r->perImageRmsPx.size(); ++i)
    std::printf("  image %zu RMS %.3f px\n", i + 1, r->perImageRmsPx[i]);
  EXPECT_EQ(r->path, "planar");
  EXPECT_LT(r->rmsPx, 1.0);
  // Measured (docs/selfcalib.md): intrinsics within 0.5 % and 5 px of calibrateCamera, X's
  // rotation within 0.4 deg of ViSP's, its translation 4.5 cm off (mostly along the optical
  // axis; the thesis found "of the order of 4 cm" too).
  EXPECT_NEAR(c.alphaU, k.at<double>(0, 0), 0.02 * k.at<double>(0, 0));
  EXPECT_NEAR(c.alphaV, k.at<double>(1, 1), 0.02 * k.at<double>(1, 1));
  EXPECT_NEAR(c.uc, k.at<double>(0, 2), 10.0);
  EXPECT_NEAR(c.vc, k.at<double>(1, 2), 10.0);
  EXPECT_LT(rotDeg, 1.0);
  EXPECT_LT(transMm, 60.0);
}

}  // namespace
}  // namespace hew::selfcalib
