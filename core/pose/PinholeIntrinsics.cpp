#include "pose/PinholeIntrinsics.h"

#include "base/NumberParse.h"

#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>

#include <cmath>
#include <sstream>

namespace hew::pose {

bool PinholeIntrinsics::check(std::string* why) const {
  auto fail = [why](const std::string& m) {
    if (why) *why = m;
    return false;
  };
  if (!std::isfinite(fx) || !std::isfinite(fy) || !std::isfinite(cx) || !std::isfinite(cy))
    return fail("intrinsics must be finite numbers");
  if (fx <= 0.0 || fy <= 0.0) return fail("focal lengths fx, fy must be positive (pixels)");
  if (fx > kMaxPixel || fy > kMaxPixel || std::abs(cx) > kMaxPixel || std::abs(cy) > kMaxPixel)
    return fail("fx, fy, cx, cy are beyond 10^6 px: give them in pixels");
  if (!distortion.empty() && distortion.size() != 4 && distortion.size() != 5)
    return fail("distortion takes 4 or 5 coefficients (k1,k2,p1,p2[,k3]), got " +
                std::to_string(distortion.size()));
  for (double d : distortion)
    if (!std::isfinite(d)) return fail("distortion coefficients must be finite");
  return true;
}

bool PinholeIntrinsics::hasDistortion() const {
  for (double d : distortion)
    if (d != 0.0) return true;
  return false;
}

Expected<PinholeIntrinsics> PinholeIntrinsics::parse(const std::string& text) {
  std::vector<double> values;
  std::stringstream stream(text);
  std::string item;
  while (std::getline(stream, item, ',')) {
    double v = 0.0;
    if (!parseFiniteNumber(item, &v))
      return Status::invalidInput("--intrinsics: '" + item + "' is not a finite number (expected " +
                                  "fx,fy,cx,cy[,k1,k2,p1,p2[,k3]] in pixels)");
    values.push_back(v);
  }
  if (values.size() != 4 && values.size() != 8 && values.size() != 9)
    return Status::invalidInput(
        "--intrinsics takes 4, 8 or 9 numbers (fx,fy,cx,cy[,k1,k2,p1,p2[,k3]]), got " +
        std::to_string(values.size()));
  PinholeIntrinsics k;
  k.fx = values[0];
  k.fy = values[1];
  k.cx = values[2];
  k.cy = values[3];
  k.distortion.assign(values.begin() + 4, values.end());
  std::string why;
  if (!k.check(&why)) return Status::invalidInput("--intrinsics: " + why);
  return k;
}

std::vector<Eigen::Vector2d> normalisePixels(const PinholeIntrinsics& k,
                                             const std::vector<Eigen::Vector2d>& pixels) {
  std::vector<Eigen::Vector2d> out(pixels.size());
  if (!k.hasDistortion()) {
    for (size_t i = 0; i < pixels.size(); ++i)
      out[i] = {(pixels[i].x() - k.cx) / k.fx, (pixels[i].y() - k.cy) / k.fy};
    return out;
  }
  std::vector<cv::Point2d> src(pixels.size()), dst;
  for (size_t i = 0; i < pixels.size(); ++i) src[i] = {pixels[i].x(), pixels[i].y()};
  const cv::Matx33d camera(k.fx, 0, k.cx, 0, k.fy, k.cy, 0, 0, 1);
  cv::undistortPoints(src, dst, camera, k.distortion, cv::noArray(), cv::noArray(),
                      cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 50, 1e-12));
  for (size_t i = 0; i < pixels.size(); ++i) out[i] = {dst[i].x, dst[i].y};
  return out;
}

Eigen::Vector2d projectToPixel(const PinholeIntrinsics& k, const Eigen::Vector3d& p) {
  double x = p.x() / p.z();
  double y = p.y() / p.z();
  if (k.hasDistortion()) {
    const double k1 = k.distortion[0], k2 = k.distortion[1], p1 = k.distortion[2],
                 p2 = k.distortion[3], k3 = k.distortion.size() > 4 ? k.distortion[4] : 0.0;
    const double r2 = x * x + y * y;
    const double radial = 1.0 + r2 * (k1 + r2 * (k2 + r2 * k3));
    const double xd = x * radial + 2.0 * p1 * x * y + p2 * (r2 + 2.0 * x * x);
    const double yd = y * radial + p1 * (r2 + 2.0 * y * y) + 2.0 * p2 * x * y;
    x = xd;
    y = yd;
  }
  return {k.fx * x + k.cx, k.fy * y + k.cy};
}

}  // namespace hew::pose
