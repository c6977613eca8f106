#include "servo/RenderedBlobCamera.h"

namespace hew::servo {

RenderedBlobCamera::RenderedBlobCamera(const SimulatedArm& arm,
                                       const pose::PinholeIntrinsics& intrinsics,
                                       std::vector<Eigen::Vector3d> centresInGripper,
                                       const BlobRenderOptions& render,
                                       const BlobTrackerOptions& tracking,
                                       std::vector<Eigen::Vector2d> initialGuessPx, unsigned seed)
    : arm_(arm),
      intrinsics_(intrinsics),
      centresInGripper_(std::move(centresInGripper)),
      render_(render),
      tracker_(tracking, intrinsics, std::move(initialGuessPx)),
      rng_(seed) {}

Expected<std::vector<Eigen::Vector2d>> RenderedBlobCamera::measure() {
  image_ = renderBlobs(render_, intrinsics_, arm_.cameraFromGripper(), centresInGripper_, &rng_);
  ++frames_;
  return tracker_.track(image_);
}

void RenderedBlobCamera::expectMotion(const std::vector<Eigen::Vector2d>& displacementPx,
                                      double depthM) {
  tracker_.predict(displacementPx, depthM);
}

}  // namespace hew::servo
