#include "pose/OpenCvPose.h"

#include "geometry/Rotation.h"
#include "pose/Reprojection.h"
#include "pose/detail/PointPoseCommon.h"

#include <opencv2/calib3d.hpp>

#include <algorithm>

namespace hew::pose {

const char* openCvPnpName(OpenCvPnp method) {
  switch (method) {
    case OpenCvPnp::Iterative:
      return "opencv-iterative";
    case OpenCvPnp::Epnp:
      return "opencv-epnp";
    case OpenCvPnp::Sqpnp:
      return "opencv-sqpnp";
    case OpenCvPnp::Ippe:
      return "opencv-ippe";
  }
  return "opencv";
}

Expected<PoseResult> estimateOpenCvPose(OpenCvPnp method, const std::vector<Eigen::Vector3d>& model,
                                        const std::vector<Eigen::Vector2d>& pixels,
                                        const PinholeIntrinsics& k, const PoseOptions& options) {
  if (Status s = detail::checkPointInput(model, pixels, k, options); !s) return s;
  std::vector<cv::Point3d> object(model.size());
  std::vector<cv::Point2d> image(pixels.size());
  for (size_t i = 0; i < model.size(); ++i) {
    object[i] = {model[i].x(), model[i].y(), model[i].z()};
    image[i] = {pixels[i].x(), pixels[i].y()};
  }
  const cv::Matx33d camera(k.fx, 0, k.cx, 0, k.fy, k.cy, 0, 0, 1);
  int flag = cv::SOLVEPNP_ITERATIVE;
  switch (method) {
    case OpenCvPnp::Iterative:
      flag = cv::SOLVEPNP_ITERATIVE;
      break;
    case OpenCvPnp::Epnp:
      flag = cv::SOLVEPNP_EPNP;
      break;
    case OpenCvPnp::Sqpnp:
      flag = cv::SOLVEPNP_SQPNP;
      break;
    case OpenCvPnp::Ippe:
      flag = cv::SOLVEPNP_IPPE;
      break;
  }
  std::vector<cv::Mat> rvecs, tvecs;
  try {
    cv::solvePnPGeneric(object, image, camera, k.distortion, rvecs, tvecs, false,
                        static_cast<cv::SolvePnPMethod>(flag));
  } catch (const cv::Exception& e) {
    return Status::degenerate(std::string(openCvPnpName(method)) + ": " + e.err);
  }
  PoseResult result;
  result.method = openCvPnpName(method);
  result.converged = true;
  for (size_t s = 0; s < rvecs.size(); ++s) {
    const Eigen::Vector3d rv(rvecs[s].at<double>(0), rvecs[s].at<double>(1),
                             rvecs[s].at<double>(2));
    const Eigen::Vector3d tv(tvecs[s].at<double>(0), tvecs[s].at<double>(1),
                             tvecs[s].at<double>(2));
    PoseSolution sol;
    sol.cameraFromObject = geometry::Rigid3(geometry::rotationFromRotationVector(rv), tv);
    const ReprojectionError e = reprojectionError(sol.cameraFromObject, model, pixels, k);
    if (!sol.cameraFromObject.allFinite() || !e.allInFront) continue;
    sol.reprojectionRmsPx = e.rmsPx;
    sol.reprojectionMaxPx = e.maxPx;
    result.solutions.push_back(sol);
  }
  if (result.solutions.empty())
    return Status::degenerate(std::string(openCvPnpName(method)) +
                              " found no pose in front of the camera");
  std::sort(result.solutions.begin(), result.solutions.end(),
            [](const PoseSolution& a, const PoseSolution& b) {
              return a.reprojectionRmsPx < b.reprojectionRmsPx;
            });
  result.cameraFromObject = result.solutions[0].cameraFromObject;
  result.reprojectionRmsPx = result.solutions[0].reprojectionRmsPx;
  result.reprojectionMaxPx = result.solutions[0].reprojectionMaxPx;
  if (result.solutions.size() == 2) {
    result.coplanar = true;
    result.ambiguous = result.solutions[1].reprojectionMaxPx < options.ambiguityThresholdPx;
  } else {
    result.solutions.clear();
  }
  return detail::acceptFit(std::move(result), options);
}

}  // namespace hew::pose
