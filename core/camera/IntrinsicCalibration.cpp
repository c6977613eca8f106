#include "camera/IntrinsicCalibration.h"

#include "base/NumberFormat.h"
#include "geometry/Rotation.h"

#include <opencv2/calib3d.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <string>

namespace hew::camera {

namespace {

// K of a plumb-bob calibrateCamera on the same views; empty when that fails.
cv::Mat pinholeGuess(const std::vector<std::vector<cv::Point3f>>& obj,
                     const std::vector<std::vector<cv::Point2f>>& img, cv::Size size) {
  cv::Mat k = cv::Mat::eye(3, 3, CV_64F), dist;
  std::vector<cv::Mat> rvecs, tvecs;
  try {
    cv::calibrateCamera(obj, img, size, k, dist, rvecs, tvecs);
  } catch (const cv::Exception&) {
    return {};
  }
  if (!(k.at<double>(0, 0) > 0 && k.at<double>(1, 1) > 0)) return {};
  return k;
}

// The largest angle between the target normals (target z in the camera frame) of two views.
double tiltSpreadDeg(const std::vector<geometry::Rigid3>& cameraFromTarget) {
  double spread = 0.0;
  for (size_t i = 0; i < cameraFromTarget.size(); ++i)
    for (size_t j = i + 1; j < cameraFromTarget.size(); ++j) {
      const double c =
          cameraFromTarget[i].rotation().col(2).dot(cameraFromTarget[j].rotation().col(2));
      spread = std::max(spread, std::acos(std::clamp(c, -1.0, 1.0)));
    }
  return spread * 180.0 / 3.14159265358979323846;
}

// Degenerate when the views do not determine the intrinsics (see the header), else ok.
Status checkDetermined(const IntrinsicCalibrationResult& r, const IntrinsicCalibrationOptions& o) {
  const std::string n = std::to_string(r.views.size());
  if (r.tiltSpreadDeg < o.minTiltSpreadDeg)
    return Status::degenerate(
        "the " + n + " views do not determine the intrinsics: the target normals are within " +
        formatFixed(r.tiltSpreadDeg, 2) +
        "° of each other (copies of one view, or a target that was "
        "never tilted; the fit says fx = " +
        formatFixed(r.intrinsics.fx, 1) + " px with an RMS of " + formatFixed(r.rmsPx, 3) +
        " px, which means nothing here): tilt the target by 20–45° about "
        "different axes between views");
  if (r.sigmaPx.size() < 4) return Status::ok();
  const CameraIntrinsics& c = r.intrinsics;
  const double w = static_cast<double>(std::max(c.width, c.height));
  const double relFocal = std::max(r.sigmaPx[0] / std::abs(c.fx), r.sigmaPx[1] / std::abs(c.fy));
  const double relCentre = std::max(r.sigmaPx[2], r.sigmaPx[3]) / w;
  if (relFocal > o.maxRelativeSigma || relCentre > o.maxRelativeSigma || !std::isfinite(relFocal) ||
      !std::isfinite(relCentre))
    return Status::degenerate(
        "the " + n + " views do not determine the intrinsics: fx = " + formatFixed(c.fx, 1) +
        " ± " + formatFixed(r.sigmaPx[0], 1) + " px, fy = " + formatFixed(c.fy, 1) + " ± " +
        formatFixed(r.sigmaPx[1], 1) + " px, cx = " + formatFixed(c.cx, 1) + " ± " +
        formatFixed(r.sigmaPx[2], 1) + " px, cy = " + formatFixed(c.cy, 1) + " ± " +
        formatFixed(r.sigmaPx[3], 1) + " px (1σ, beyond " +
        formatFixed(100.0 * o.maxRelativeSigma, 0) + " %; target normals spread by " +
        formatFixed(r.tiltSpreadDeg, 1) +
        "°): add views with the target tilted by 20–45° about "
        "different axes and near the image corners");
  return Status::ok();
}

}  // namespace

bool IntrinsicCalibrationOptions::check(std::string* why) const {
  auto fail = [&](const char* m) {
    if (why) *why = m;
    return false;
  };
  if (!(outlierFactor > 1.0)) return fail("outlier factor must be > 1");
  if (!(outlierMinPx >= 0.0)) return fail("outlier threshold must be >= 0 px");
  if (minPointsPerImage < 4) return fail("at least 4 points per image");
  if (!(minTiltSpreadDeg >= 0.0 && minTiltSpreadDeg < 90.0))
    return fail("the minimum tilt spread must be in [0, 90) degrees");
  if (!(maxRelativeSigma > 0.0)) return fail("the largest relative deviation must be positive");
  if (model == DistortionModel::Fisheye && (fixAspectRatio || zeroTangential))
    return fail("the fisheye model has no aspect-ratio or tangential options");
  return true;
}

ImageSizeVote mostCommonImageSize(const std::vector<targets::TargetDetection>& detections) {
  std::map<std::pair<int, int>, int> sizes;
  for (const auto& d : detections)
    if (d.found) ++sizes[{d.imageWidth, d.imageHeight}];
  ImageSizeVote vote;
  vote.distinctSizes = sizes.size();
  int best = 0;
  for (const auto& [size, n] : sizes)
    if (n > best) {
      best = n;
      vote.width = size.first;
      vote.height = size.second;
    }
  return vote;
}

Expected<IntrinsicCalibrationResult> calibrateIntrinsics(
    const std::vector<targets::TargetDetection>& detections, int width, int height,
    const IntrinsicCalibrationOptions& o) {
  std::string why;
  if (!o.check(&why)) return Status::invalidInput(why);
  if (width <= 0 || height <= 0)
    return Status::invalidInput("image size unknown: cannot calibrate intrinsics");
  IntrinsicCalibrationResult res;
  std::vector<std::vector<cv::Point3f>> obj;
  std::vector<std::vector<cv::Point2f>> img;
  for (size_t i = 0; i < detections.size(); ++i) {
    const auto& d = detections[i];
    if (!d.found || static_cast<int>(d.size()) < o.minPointsPerImage) continue;
    if (d.imageWidth != width || d.imageHeight != height) continue;
    std::vector<cv::Point3f> op;
    std::vector<cv::Point2f> ip;
    for (size_t k = 0; k < d.size(); ++k) {
      op.emplace_back(static_cast<float>(d.objectPoints[k].x()),
                      static_cast<float>(d.objectPoints[k].y()),
                      static_cast<float>(d.objectPoints[k].z()));
      ip.emplace_back(static_cast<float>(d.imagePoints[k].x()),
                      static_cast<float>(d.imagePoints[k].y()));
    }
    obj.push_back(op);
    img.push_back(ip);
    res.views.push_back(i);
  }
  if (res.views.size() < 3)
    return Status::degenerate(
        "intrinsic calibration needs the target detected in at least 3 images of the same size (" +
        std::to_string(res.views.size()) +
        " usable); add views or load the intrinsics from a file");
  cv::Mat k = cv::Mat::eye(3, 3, CV_64F), dist;
  std::vector<cv::Mat> rvecs, tvecs;
  cv::Mat sigmaIntrinsics, sigmaExtrinsics, perViewErrors;
  const cv::TermCriteria term(cv::TermCriteria::COUNT + cv::TermCriteria::EPS, 100, 1e-12);
  try {
    if (o.model == DistortionModel::Fisheye) {
      int flags = cv::fisheye::CALIB_RECOMPUTE_EXTRINSIC | cv::fisheye::CALIB_FIX_SKEW;
      if (o.fixPrincipalPoint) flags |= cv::fisheye::CALIB_FIX_PRINCIPAL_POINT;
      std::vector<std::vector<cv::Point3d>> obj64;
      std::vector<std::vector<cv::Point2d>> img64;
      for (size_t v = 0; v < obj.size(); ++v) {
        obj64.emplace_back(obj[v].begin(), obj[v].end());
        img64.emplace_back(img[v].begin(), img[v].end());
      }
      // cv::fisheye::calibrate starts from f = max(w, h) / π and, from there, often stops in a
      // wrong minimum (the rendered fisheye views of DistortionModelsTest: f 204 for a true
      // 380, RMS 44 px). Zhang's closed form inside calibrateCamera finds K robustly: the
      // fisheye fit starts from its K with no distortion.
      if (cv::Mat guess = pinholeGuess(obj, img, cv::Size(width, height)); !guess.empty()) {
        k = guess;
        flags |= cv::fisheye::CALIB_USE_INTRINSIC_GUESS;
        dist = cv::Mat::zeros(1, 4, CV_64F);
      } else {
        k.at<double>(0, 2) = width / 2.0;
        k.at<double>(1, 2) = height / 2.0;
      }
      cv::fisheye::calibrate(obj64, img64, cv::Size(width, height), k, dist, rvecs, tvecs, flags,
                             term);
    } else {
      int flags = 0;
      if (o.fixAspectRatio) flags |= cv::CALIB_FIX_ASPECT_RATIO;
      if (o.zeroTangential) flags |= cv::CALIB_ZERO_TANGENT_DIST;
      if (o.fixPrincipalPoint) flags |= cv::CALIB_FIX_PRINCIPAL_POINT;
      if (o.model == DistortionModel::None)
        flags |=
            cv::CALIB_FIX_K1 | cv::CALIB_FIX_K2 | cv::CALIB_FIX_K3 | cv::CALIB_ZERO_TANGENT_DIST;
      if (o.model == DistortionModel::RadialTangential && o.fixK3) flags |= cv::CALIB_FIX_K3;
      if (o.model == DistortionModel::Rational) flags |= cv::CALIB_RATIONAL_MODEL;
      cv::calibrateCamera(obj, img, cv::Size(width, height), k, dist, rvecs, tvecs, sigmaIntrinsics,
                          sigmaExtrinsics, perViewErrors, flags, term);
    }
  } catch (const cv::Exception& e) {
    return Status::degenerate(
        std::string("OpenCV calibration failed: ") + e.what() +
        " (views too similar or too few points: tilt the target in different directions)");
  }
  CameraIntrinsics& c = res.intrinsics;
  c.width = width;
  c.height = height;
  c.fx = k.at<double>(0, 0);
  c.fy = k.at<double>(1, 1);
  c.cx = k.at<double>(0, 2);
  c.cy = k.at<double>(1, 2);
  c.skew = 0.0;
  c.model = o.model;
  dist.convertTo(dist, CV_64F);
  dist = dist.reshape(1, 1);
  for (size_t j = 0; j < distortionCount(o.model); ++j)
    c.distortion.push_back(
        j < static_cast<size_t>(dist.cols) ? dist.at<double>(0, static_cast<int>(j)) : 0.0);
  if (!c.check(&why)) return Status::degenerate("calibration gave unusable intrinsics: " + why);
  // Per-view RMS with the final intrinsics.
  double sum = 0;
  size_t n = 0;
  for (size_t v = 0; v < obj.size(); ++v) {
    cv::Mat rm;
    cv::Rodrigues(rvecs[v], rm);
    Eigen::Matrix3d r;
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) r(a, b) = rm.at<double>(a, b);
    const Eigen::Vector3d t(tvecs[v].at<double>(0), tvecs[v].at<double>(1), tvecs[v].at<double>(2));
    geometry::Rigid3 cft(r, t);
    std::vector<Eigen::Vector3d> pc;
    for (const auto& p : obj[v]) pc.push_back(cft * Eigen::Vector3d(p.x, p.y, p.z));
    auto proj = c.project(pc);
    double s = 0;
    for (size_t k2 = 0; k2 < proj.size(); ++k2) {
      const double dx = proj[k2].x - img[v][k2].x, dy = proj[k2].y - img[v][k2].y;
      s += dx * dx + dy * dy;
    }
    sum += s;
    n += proj.size();
    res.viewRmsPx.push_back(std::sqrt(s / proj.size()));
    res.cameraFromTarget.push_back(cft);
  }
  res.rmsPx = std::sqrt(sum / std::max<size_t>(1, n));
  std::vector<double> sorted = res.viewRmsPx;
  std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
  const double median = sorted[sorted.size() / 2];
  for (double e : res.viewRmsPx)
    res.viewOutlier.push_back(e > std::max(o.outlierFactor * median, o.outlierMinPx));
  if (!std::isfinite(res.rmsPx))
    return Status::degenerate("calibration diverged (non-finite reprojection error)");
  res.tiltSpreadDeg = tiltSpreadDeg(res.cameraFromTarget);
  sigmaIntrinsics.convertTo(sigmaIntrinsics, CV_64F);
  for (int j = 0; j < 4 && j < static_cast<int>(sigmaIntrinsics.total()); ++j)
    res.sigmaPx.push_back(sigmaIntrinsics.at<double>(j));
  if (Status st = checkDetermined(res, o); !st.isOk()) return st;
  return res;
}

}  // namespace hew::camera
