#pragma once
// Windowed centroid tracking of bright blobs (§5.9.2): each blob's centre is the centroid
// (moments of order 0 and 1) of the grey levels above a threshold inside its window.
// (1) Fixed: constant-size windows centred on the previous centroid, sized so that a blob
//     stays inside over two frames.
// (2) DepthAdapted: the size follows the target depth from the pose (the blob's image
//     radius α r / z plus a margin) and the centre is predicted as the previous centroid plus
//     d = g (s* − s) t_e, the displacement the control law asks for.

#include "base/Status.h"
#include "pose/PinholeIntrinsics.h"

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include <string>
#include <vector>

namespace hew::servo {

enum class WindowMode { Fixed, DepthAdapted };
const char* windowModeName(WindowMode mode);  // "fixed", "depth-adapted"

struct BlobTrackerOptions {
  WindowMode mode = WindowMode::Fixed;
  int fixedHalfSizePx = 24;      // (1): half the window side
  double blobRadiusM = 0.01;     // (2): the disk radius, for the size from the depth
  double depthSizeFactor = 1.5;  // (2): half size = factor · max(α_u, α_v) r / z + margin
  int marginPx = 4;              // (2)
  int minHalfSizePx = 4;
  // Weight of a pixel: its grey level above threshold = min + thresholdFraction (max − min)
  // of the window; a window whose contrast (max − min) is below minContrast has lost its blob.
  double thresholdFraction = 0.5;
  double minContrast = 40.0;

  bool check(std::string* why) const;
};

struct TrackWindow {
  Eigen::Vector2d centrePx = Eigen::Vector2d::Zero();
  int halfSizePx = 0;
};

class BlobTracker {
 public:
  // initialCentresPx: rough centres of the blobs in the first image (the first windows).
  BlobTracker(const BlobTrackerOptions& options, const pose::PinholeIntrinsics& intrinsics,
              std::vector<Eigen::Vector2d> initialCentresPx);

  // Centroids in this image, in the order of the initial centres; Degenerate ("blob 2
  // lost") when a window holds no blob or a blob touches the window's edge twice.
  Expected<std::vector<Eigen::Vector2d>> track(const cv::Mat& image);
  // (2): the next windows from the control law's displacement and the target depth.
  // (1) ignores it: the next windows are centred on the last centroids.
  void predict(const std::vector<Eigen::Vector2d>& displacementPx, double depthM);

  const std::vector<TrackWindow>& windows() const { return windows_; }
  const std::vector<Eigen::Vector2d>& centroids() const { return centroids_; }

 private:
  BlobTrackerOptions options_;
  pose::PinholeIntrinsics intrinsics_;
  std::vector<TrackWindow> windows_;
  std::vector<Eigen::Vector2d> centroids_;
  bool first_ = true;
};

// The centroid of the grey levels above the window's threshold; sets *touchesEdge when the
// blob reaches the window border. Degenerate when the window has no contrast.
Expected<Eigen::Vector2d> windowCentroid(const cv::Mat& image, const TrackWindow& window,
                                         const BlobTrackerOptions& options, bool* touchesEdge);

}  // namespace hew::servo
