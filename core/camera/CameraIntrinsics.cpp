#include "camera/CameraIntrinsics.h"

#include "base/NumberParse.h"

#include <opencv2/calib3d.hpp>

#include <cmath>
#include <sstream>

namespace hew::camera {

const char* distortionModelName(DistortionModel m) {
  switch (m) {
    case DistortionModel::None:
      return "none";
    case DistortionModel::RadialTangential:
      return "plumb-bob";
    case DistortionModel::Rational:
      return "rational";
    case DistortionModel::Fisheye:
      return "fisheye";
  }
  return "none";
}

std::optional<DistortionModel> distortionModelFromName(const std::string& n) {
  if (n == "none") return DistortionModel::None;
  if (n == "plumb-bob" || n == "plumb_bob" || n == "radtan" || n == "k1k2p1p2k3" || n == "brown")
    return DistortionModel::RadialTangential;
  if (n == "rational" || n == "rational_polynomial") return DistortionModel::Rational;
  if (n == "fisheye" || n == "equidistant") return DistortionModel::Fisheye;
  return std::nullopt;
}

size_t distortionCount(DistortionModel m) {
  switch (m) {
    case DistortionModel::None:
      return 0;
    case DistortionModel::RadialTangential:
      return 5;
    case DistortionModel::Rational:
      return 8;
    case DistortionModel::Fisheye:
      return 4;
  }
  return 0;
}

std::vector<std::string> distortionCoefficientNames(DistortionModel m) {
  if (m == DistortionModel::Fisheye) return {"k1", "k2", "k3", "k4"};
  std::vector<std::string> names = {"k1", "k2", "p1", "p2", "k3", "k4", "k5", "k6"};
  names.resize(distortionCount(m));
  return names;
}

bool CameraIntrinsics::check(std::string* why) const {
  auto fail = [&](const std::string& m) {
    if (why) *why = m;
    return false;
  };
  if (!(std::isfinite(fx) && std::isfinite(fy) && fx > 0 && fy > 0))
    return fail("focal lengths fx, fy must be positive pixels");
  if (!(std::isfinite(cx) && std::isfinite(cy) && std::isfinite(skew)))
    return fail("principal point must be finite");
  if (fx > kMaxPixel || fy > kMaxPixel || std::abs(cx) > kMaxPixel || std::abs(cy) > kMaxPixel)
    return fail("fx, fy, cx, cy are beyond 10^6 px: they are pixels, not micrometres or metres");
  if (width < 0 || height < 0 || width > kMaxPixel || height > kMaxPixel)
    return fail("image size must be 0 to 10^6 pixels");
  if (distortion.size() != distortionCount(model))
    return fail(std::string("distortion model ") + distortionModelName(model) + " needs " +
                std::to_string(distortionCount(model)) + " coefficients, got " +
                std::to_string(distortion.size()));
  for (double d : distortion)
    if (!std::isfinite(d)) return fail("distortion coefficients must be finite");
  return true;
}

Eigen::Matrix3d CameraIntrinsics::K() const {
  Eigen::Matrix3d k;
  k << fx, skew, cx, 0, fy, cy, 0, 0, 1;
  return k;
}

cv::Mat CameraIntrinsics::cameraMatrix() const {
  return (cv::Mat_<double>(3, 3) << fx, skew, cx, 0, fy, cy, 0, 0, 1);
}

cv::Mat CameraIntrinsics::distCoeffs() const {
  cv::Mat d(1, static_cast<int>(distortion.size()), CV_64F);
  for (size_t k = 0; k < distortion.size(); ++k)
    d.at<double>(0, static_cast<int>(k)) = distortion[k];
  return d;
}

std::vector<cv::Point2d> CameraIntrinsics::project(const std::vector<Eigen::Vector3d>& pts) const {
  std::vector<cv::Point3d> p;
  for (const auto& q : pts) p.emplace_back(q.x(), q.y(), q.z());
  std::vector<cv::Point2d> out;
  if (p.empty()) return out;
  const cv::Mat zero = cv::Mat::zeros(3, 1, CV_64F);
  if (model == DistortionModel::Fisheye) {
    cv::fisheye::projectPoints(p, out, zero, zero, cameraMatrix(), distCoeffs(), skew / fx);
  } else {
    cv::projectPoints(p, zero, zero, cameraMatrix(), distortion.empty() ? cv::Mat() : distCoeffs(),
                      out);
  }
  return out;
}

std::vector<cv::Point2d> CameraIntrinsics::normalise(const std::vector<cv::Point2d>& px) const {
  std::vector<cv::Point2d> out;
  if (px.empty()) return out;
  if (model == DistortionModel::Fisheye)
    cv::fisheye::undistortPoints(px, out, cameraMatrix(), distCoeffs());
  else
    cv::undistortPoints(px, out, cameraMatrix(), distortion.empty() ? cv::Mat() : distCoeffs());
  return out;
}

std::string CameraIntrinsics::describe() const {
  std::ostringstream s;
  s.precision(6);
  s << "fx=" << fx << " fy=" << fy << " cx=" << cx << " cy=" << cy << ' '
    << distortionModelName(model);
  if (!distortion.empty()) {
    s << '[';
    for (size_t k = 0; k < distortion.size(); ++k) s << (k ? "," : "") << distortion[k];
    s << ']';
  }
  return s.str();
}

CameraIntrinsics nominalIntrinsics() {
  CameraIntrinsics k;
  k.width = 640;
  k.height = 480;
  k.fx = k.fy = 600;
  k.cx = 320;
  k.cy = 240;
  return k;
}

Expected<CameraIntrinsics> intrinsicsFromList(const std::string& list) {
  std::vector<double> v;
  std::stringstream ss(list);
  std::string item;
  while (std::getline(ss, item, ',')) {
    double x = 0.0;
    if (!parseFiniteNumber(item, &x))
      return Status::invalidInput("cannot read '" + item + "' in --intrinsics " + list +
                                  " (finite numbers fx,fy,cx,cy[,k1,k2,p1,p2,k3])");
    v.push_back(x);
  }
  CameraIntrinsics c;
  if (v.size() < 4)
    return Status::invalidInput("--intrinsics needs at least fx,fy,cx,cy (got " +
                                std::to_string(v.size()) + " numbers)");
  c.fx = v[0];
  c.fy = v[1];
  c.cx = v[2];
  c.cy = v[3];
  std::vector<double> d(v.begin() + 4, v.end());
  if (d.empty()) {
    c.model = DistortionModel::None;
  } else if (d.size() <= 5) {
    c.model = DistortionModel::RadialTangential;
    d.resize(5, 0.0);
  } else if (d.size() == 8) {
    c.model = DistortionModel::Rational;
  } else {
    return Status::invalidInput(
        "--intrinsics takes 4, 8, 9 or 12 numbers (fx,fy,cx,cy then k1,k2,p1,p2[,k3[,k4,k5,k6]])");
  }
  c.distortion = d;
  std::string why;
  if (!c.check(&why)) return Status::invalidInput("--intrinsics: " + why);
  return c;
}

}  // namespace hew::camera
