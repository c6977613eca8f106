#include "pose/Reprojection.h"

#include <algorithm>
#include <cmath>

namespace hew::pose {

ReprojectionError reprojectionError(const geometry::Rigid3& cameraFromObject,
                                    const std::vector<Eigen::Vector3d>& pointsInObject,
                                    const std::vector<Eigen::Vector2d>& pixels,
                                    const PinholeIntrinsics& intrinsics) {
  ReprojectionError e;
  double sum = 0.0;
  const size_t n = std::min(pointsInObject.size(), pixels.size());
  for (size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d q = cameraFromObject * pointsInObject[i];
    if (!(q.z() > 0.0)) {
      e.allInFront = false;
      continue;
    }
    const double d = (projectToPixel(intrinsics, q) - pixels[i]).norm();
    sum += d * d;
    e.maxPx = std::max(e.maxPx, d);
  }
  e.rmsPx = n > 0 ? std::sqrt(sum / static_cast<double>(n)) : 0.0;
  return e;
}

}  // namespace hew::pose
