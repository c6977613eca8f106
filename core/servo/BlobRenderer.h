#pragma once
// Images of the §5.9 target: white disks on a black plate fixed on the gripper, seen by the
// fixed pinhole camera. Each (sub)pixel ray is intersected with the disk's plane, so the
// perspective shape of every disk is exact. (sim/TargetRenderer draws printed calibration
// targets through a lens model; the servo needs only bright blobs, so it has its own.)

#include "geometry/Rigid3.h"
#include "pose/PinholeIntrinsics.h"

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include <random>
#include <string>
#include <vector>

namespace hew::servo {

struct BlobRenderOptions {
  int width = 512, height = 512;                               // §5.7: u_c = v_c = 256
  double radiusM = 0.01;                                       // disk radius
  Eigen::Vector3d normalInGripper = Eigen::Vector3d::UnitZ();  // of the plate
  double background = 20.0, foreground = 230.0;                // grey levels
  int supersampling = 3;                                       // samples per pixel side
  double noiseSigma = 0.0;  // additive Gaussian noise, grey levels

  bool check(std::string* why) const;
};

// An 8-bit image (CV_8UC1) of the disks centred on centresInGripper at cameraFromGripper.
// Pixel (i, j) covers u ∈ [i − ½, i + ½], v ∈ [j − ½, j + ½] with u = α_u x/z + u_c.
cv::Mat renderBlobs(const BlobRenderOptions& options, const pose::PinholeIntrinsics& intrinsics,
                    const geometry::Rigid3& cameraFromGripper,
                    const std::vector<Eigen::Vector3d>& centresInGripper,
                    std::mt19937* rng = nullptr);

}  // namespace hew::servo
