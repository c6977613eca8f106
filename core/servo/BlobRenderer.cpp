#include "servo/BlobRenderer.h"

#include <algorithm>
#include <cmath>

namespace hew::servo {

bool BlobRenderOptions::check(std::string* why) const {
  auto fail = [&](const char* m) {
    if (why) *why = m;
    return false;
  };
  if (width < 8 || height < 8) return fail("blob render: the image must be at least 8 × 8");
  if (!(radiusM > 0)) return fail("blob render: the disk radius must be > 0 m");
  if (!(normalInGripper.norm() > 0)) return fail("blob render: the plate normal is zero");
  if (supersampling < 1 || supersampling > 8) return fail("blob render: supersampling in 1..8");
  if (!(noiseSigma >= 0)) return fail("blob render: the noise σ must be >= 0");
  return true;
}

namespace {

// Accumulates one disk's coverage (0..1 per pixel) into `coverage`.
void drawDisk(const BlobRenderOptions& o, const pose::PinholeIntrinsics& k,
              const Eigen::Vector3d& centre, const Eigen::Vector3d& normal, cv::Mat& coverage) {
  Eigen::Vector3d e1 = normal.unitOrthogonal(), e2 = normal.cross(e1);
  double umin = 1e300, umax = -1e300, vmin = 1e300, vmax = -1e300;
  for (int i = 0; i < 32; ++i) {
    const double phi = 2 * M_PI * i / 32;
    const Eigen::Vector3d q = centre + o.radiusM * (std::cos(phi) * e1 + std::sin(phi) * e2);
    if (!(q.z() > 1e-6)) return;  // part of the disk behind the camera: not drawn
    const Eigen::Vector2d px = pose::projectToPixel(k, q);
    umin = std::min(umin, px.x()), umax = std::max(umax, px.x());
    vmin = std::min(vmin, px.y()), vmax = std::max(vmax, px.y());
  }
  const int i0 = std::max(0, static_cast<int>(std::floor(umin)) - 2);
  const int i1 = std::min(o.width - 1, static_cast<int>(std::ceil(umax)) + 2);
  const int j0 = std::max(0, static_cast<int>(std::floor(vmin)) - 2);
  const int j1 = std::min(o.height - 1, static_cast<int>(std::ceil(vmax)) + 2);
  const int s = o.supersampling;
  const double nc = normal.dot(centre), r2 = o.radiusM * o.radiusM, w = 1.0 / (s * s);
  for (int j = j0; j <= j1; ++j)
    for (int i = i0; i <= i1; ++i) {
      double cover = 0;
      for (int b = 0; b < s; ++b)
        for (int a = 0; a < s; ++a) {
          const double u = i - 0.5 + (a + 0.5) / s, v = j - 0.5 + (b + 0.5) / s;
          const Eigen::Vector3d ray((u - k.cx) / k.fx, (v - k.cy) / k.fy, 1.0);
          const double nd = normal.dot(ray);
          if (std::abs(nd) < 1e-12) continue;
          const double lambda = nc / nd;
          if (lambda > 0 && (lambda * ray - centre).squaredNorm() <= r2) cover += w;
        }
      coverage.at<float>(j, i) =
          std::min(1.0f, coverage.at<float>(j, i) + static_cast<float>(cover));
    }
}

}  // namespace

cv::Mat renderBlobs(const BlobRenderOptions& o, const pose::PinholeIntrinsics& k,
                    const geometry::Rigid3& cameraFromGripper,
                    const std::vector<Eigen::Vector3d>& centresInGripper, std::mt19937* rng) {
  cv::Mat coverage(o.height, o.width, CV_32F, cv::Scalar(0));
  const Eigen::Vector3d normal = (cameraFromGripper.rotation() * o.normalInGripper).normalized();
  for (const auto& c : centresInGripper) drawDisk(o, k, cameraFromGripper * c, normal, coverage);
  cv::Mat image(o.height, o.width, CV_8UC1);
  std::normal_distribution<double> noise(0.0, 1.0);
  for (int j = 0; j < o.height; ++j)
    for (int i = 0; i < o.width; ++i) {
      double g = o.background + (o.foreground - o.background) * coverage.at<float>(j, i);
      if (rng && o.noiseSigma > 0) g += o.noiseSigma * noise(*rng);
      image.at<uint8_t>(j, i) = static_cast<uint8_t>(std::clamp(std::lround(g), 0L, 255L));
    }
  return image;
}

}  // namespace hew::servo
