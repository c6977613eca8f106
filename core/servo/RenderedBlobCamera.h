#pragma once
// A sensor for the end-to-end simulation: renders the disks at the simulated arm's true
// pose (servo/BlobRenderer.h) and tracks them with windows (servo/BlobTracker.h), taking
// the servo loop's predicted displacement for depth-adapted windows (§5.9.2).

#include "servo/BlobRenderer.h"
#include "servo/BlobTracker.h"
#include "servo/ServoRobot.h"

#include <opencv2/core.hpp>

#include <random>
#include <vector>

namespace hew::servo {

class RenderedBlobCamera final : public FeatureSensor {
 public:
  // initialGuessPx: where the blobs roughly are in the first image (the first windows).
  RenderedBlobCamera(const SimulatedArm& arm, const pose::PinholeIntrinsics& intrinsics,
                     std::vector<Eigen::Vector3d> centresInGripper, const BlobRenderOptions& render,
                     const BlobTrackerOptions& tracking,
                     std::vector<Eigen::Vector2d> initialGuessPx, unsigned seed = 1);
  Expected<std::vector<Eigen::Vector2d>> measure() override;
  void expectMotion(const std::vector<Eigen::Vector2d>& displacementPx, double depthM) override;

  const cv::Mat& lastImage() const { return image_; }
  const BlobTracker& tracker() const { return tracker_; }
  int framesRendered() const { return frames_; }

 private:
  const SimulatedArm& arm_;
  pose::PinholeIntrinsics intrinsics_;
  std::vector<Eigen::Vector3d> centresInGripper_;
  BlobRenderOptions render_;
  BlobTracker tracker_;
  std::mt19937 rng_;
  cv::Mat image_;
  int frames_ = 0;
};

}  // namespace hew::servo
