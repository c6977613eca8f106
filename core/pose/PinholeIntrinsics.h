#pragma once
// Pinhole intrinsics in pixels, thesis eq. (4.3)–(4.4): u = α_u x + u_c, v = α_v y + v_c,
// with optional Brown–Conrady distortion in OpenCV's order (k1, k2, p1, p2, k3). Kept
// self-contained in core/pose so that pose estimation does not depend on core/camera.

#include "base/Status.h"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace hew::pose {

struct PinholeIntrinsics {
  double fx = 800.0;  // α_u
  double fy = 800.0;  // α_v
  double cx = 0.0;    // u_c
  double cy = 0.0;    // v_c
  // Empty, or 4, 5 (k1 k2 p1 p2 [k3]) coefficients as OpenCV orders them.
  std::vector<double> distortion;

  bool check(std::string* why) const;
  bool hasDistortion() const;

  // "fx,fy,cx,cy[,k1,k2,p1,p2[,k3]]" as the CLI takes it.
  static Expected<PinholeIntrinsics> parse(const std::string& text);
};

// Normalised camera coordinates (x, y) of pixel points, thesis eq. (4.3)–(4.4) inverted;
// distorted points are undistorted first with cv::undistortPoints.
std::vector<Eigen::Vector2d> normalisePixels(const PinholeIntrinsics& intrinsics,
                                             const std::vector<Eigen::Vector2d>& pixels);

// Pixel of a point given in the camera frame, with distortion. z must be > 0.
Eigen::Vector2d projectToPixel(const PinholeIntrinsics& intrinsics,
                               const Eigen::Vector3d& pointInCamera);

}  // namespace hew::pose
