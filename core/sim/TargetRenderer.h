#pragma once
// Renders realistic grey images of a target seen by a camera with distortion: every pixel
// is traced back through the distortion model to the board plane (2 × 2 samples per pixel),
// the ideal print is sampled there, then exposure, blur and noise are applied.

#include "base/Status.h"
#include "camera/CameraIntrinsics.h"
#include "geometry/Rigid3.h"
#include "targets/TargetLayout.h"

#include <opencv2/core.hpp>

#include <memory>
#include <random>

namespace hew::sim {

struct RenderOptions {
  double blurSigmaPx = 0.8;            // Gaussian blur (optics, motion) in pixels
  double noiseSigma = 2.0;             // additive Gaussian noise, grey levels (0..255)
  double exposure = 1.0;               // gain on the light: 1 maps white paper to `white`
  double black = 25.0, white = 225.0;  // grey levels of ink and paper at exposure 1
  double background = 110.0;           // grey level where the ray misses the print
  int supersampling = 2;               // samples per pixel side
  bool check(std::string* why) const;
};

class TargetRenderer {
 public:
  // Precomputes the undistorted rays of every (sub)pixel of the camera.
  static Expected<std::unique_ptr<TargetRenderer>> create(const targets::TargetLayout& layout,
                                                          const camera::CameraIntrinsics& camera,
                                                          const RenderOptions& options);
  // One image of the target at camera_from_target; `rng` drives the noise.
  cv::Mat render(const geometry::Rigid3& cameraFromTarget, std::mt19937& rng) const;

 private:
  TargetRenderer() = default;
  targets::TargetLayout layout_;
  camera::CameraIntrinsics camera_;
  RenderOptions options_;
  targets::TargetTexture texture_;
  cv::Mat rays_;  // CV_64FC2 of size (h·s, w·s): undistorted normalised (x, y)
};

}  // namespace hew::sim
