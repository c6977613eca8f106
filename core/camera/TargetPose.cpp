#include "camera/TargetPose.h"

#include "geometry/Rotation.h"

#include <opencv2/calib3d.hpp>

#include <cmath>

namespace hew::camera {

bool TargetPoseOptions::check(std::string* why) const {
  if (!(ambiguityRatio >= 1.0) || !(ambiguityMarginPx >= 0.0)) {
    if (why) *why = "ambiguity ratio must be >= 1 and margin >= 0 px";
    return false;
  }
  return true;
}

namespace {

geometry::Rigid3 fromCv(const cv::Mat& rvec, const cv::Mat& tvec) {
  cv::Mat r64, t64;
  rvec.convertTo(r64, CV_64F);
  tvec.convertTo(t64, CV_64F);
  const Eigen::Vector3d rv(r64.at<double>(0), r64.at<double>(1), r64.at<double>(2));
  return {geometry::rotationFromRotationVector(rv),
          Eigen::Vector3d(t64.at<double>(0), t64.at<double>(1), t64.at<double>(2))};
}

void toCv(const geometry::Rigid3& t, cv::Mat& rvec, cv::Mat& tvec) {
  const Eigen::Vector3d rv = geometry::rotationVectorFromRotation(t.rotation());
  rvec = (cv::Mat_<double>(3, 1) << rv.x(), rv.y(), rv.z());
  tvec = (cv::Mat_<double>(3, 1) << t.translation().x(), t.translation().y(), t.translation().z());
}

}  // namespace

std::vector<Eigen::Vector2d> reprojectionResiduals(const targets::TargetDetection& d,
                                                   const CameraIntrinsics& c,
                                                   const geometry::Rigid3& cameraFromTarget) {
  std::vector<Eigen::Vector3d> pc;
  for (const auto& p : d.objectPoints) pc.push_back(cameraFromTarget * p);
  auto proj = c.project(pc);
  std::vector<Eigen::Vector2d> r;
  for (size_t k = 0; k < proj.size(); ++k)
    r.emplace_back(proj[k].x - d.imagePoints[k].x(), proj[k].y - d.imagePoints[k].y());
  return r;
}

double rmsOf(const std::vector<Eigen::Vector2d>& r) {
  double s = 0;
  for (const auto& e : r) s += e.squaredNorm();
  return r.empty() ? 0.0 : std::sqrt(s / r.size());
}

Expected<TargetPoseResult> estimateTargetPose(const targets::TargetDetection& d,
                                              const CameraIntrinsics& c,
                                              const TargetPoseOptions& o) {
  std::string why;
  if (!o.check(&why)) return Status::invalidInput(why);
  if (!c.check(&why)) return Status::invalidInput("intrinsics: " + why);
  if (!d.found)
    return Status::invalidInput("no target detected" + (d.reason.empty() ? "" : ": " + d.reason));
  if (d.size() < 4)
    return Status::degenerate("a target pose needs at least 4 points (got " +
                              std::to_string(d.size()) + ")");
  bool planar = true;
  for (const auto& p : d.objectPoints) planar = planar && std::abs(p.z()) < 1e-12;
  // PnP on undistorted normalised coordinates so that every distortion model works.
  std::vector<cv::Point2d> px;
  for (const auto& p : d.imagePoints) px.emplace_back(p.x(), p.y());
  std::vector<cv::Point2d> norm = c.normalise(px);
  std::vector<cv::Point3d> obj;
  for (const auto& p : d.objectPoints) obj.emplace_back(p.x(), p.y(), p.z());
  const cv::Mat eye = cv::Mat::eye(3, 3, CV_64F);
  TargetPoseResult res;
  try {
    std::vector<cv::Mat> rvecs, tvecs;
    if (planar) {
      cv::solvePnPGeneric(obj, norm, eye, cv::noArray(), rvecs, tvecs, false, cv::SOLVEPNP_IPPE);
    } else {
      cv::solvePnPGeneric(obj, norm, eye, cv::noArray(), rvecs, tvecs, false,
                          d.size() >= 6 ? cv::SOLVEPNP_EPNP : cv::SOLVEPNP_SQPNP);
    }
    if (rvecs.empty()) return Status::degenerate("PnP found no pose (points collinear?)");
    for (size_t k = 0; k < rvecs.size(); ++k) {
      PoseSolution s;
      s.cameraFromTarget = fromCv(rvecs[k], tvecs[k]);
      if (!s.cameraFromTarget.allFinite()) continue;
      s.rmsPx = rmsOf(reprojectionResiduals(d, c, s.cameraFromTarget));
      res.solutions.push_back(s);
    }
    if (res.solutions.empty()) return Status::degenerate("PnP gave no finite pose");
    std::sort(res.solutions.begin(), res.solutions.end(),
              [](const PoseSolution& a, const PoseSolution& b) { return a.rmsPx < b.rmsPx; });
    res.cameraFromTarget = res.solutions.front().cameraFromTarget;
    if (o.refine) {
      cv::Mat rvec, tvec;
      toCv(res.cameraFromTarget, rvec, tvec);
      cv::solvePnPRefineLM(
          obj, norm, eye, cv::noArray(), rvec, tvec,
          cv::TermCriteria(cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 50, 1e-12));
      const geometry::Rigid3 refined = fromCv(rvec, tvec);
      const double e = rmsOf(reprojectionResiduals(d, c, refined));
      if (refined.allFinite() && e <= res.solutions.front().rmsPx + 1e-9)
        res.cameraFromTarget = refined;
    }
  } catch (const cv::Exception& e) {
    return Status::degenerate(std::string("PnP failed: ") + e.what());
  }
  res.residualsPx = reprojectionResiduals(d, c, res.cameraFromTarget);
  res.rmsPx = rmsOf(res.residualsPx);
  if (res.solutions.size() >= 2)
    res.ambiguous =
        res.solutions[1].rmsPx < o.ambiguityRatio * res.solutions[0].rmsPx + o.ambiguityMarginPx;
  if (res.cameraFromTarget.translation().z() <= 0)
    return Status::degenerate(
        "the target pose puts the target behind the camera: wrong intrinsics or target "
        "description");
  return res;
}

}  // namespace hew::camera
