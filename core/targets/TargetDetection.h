#pragma once
// What a detector found in one image: point ids of the layout, their image positions and
// board-frame coordinates, in the same order. A failed detection is a value (found = false
// with the reason), not an error: the sample keeps its place in the session.

#include <Eigen/Core>

#include <string>
#include <vector>

namespace hew::targets {

struct TargetDetection {
  bool found = false;
  std::string reason;    // when !found: why, in words a technician can act on
  std::string detector;  // "chessboard-classic", "chessboard-sb", "charuco", "aruco-grid", ...
  int imageWidth = 0, imageHeight = 0;
  std::vector<int> pointIds;
  std::vector<Eigen::Vector2d>
      imagePoints;  // pixels, OpenCV convention (centre of the first pixel at 0, 0)
  std::vector<Eigen::Vector3d> objectPoints;  // board frame, metres
  int markerCount = 0;                        // markers or tags decoded (marker targets)
  int rejectedCorners = 0;  // ChArUco corners dropped by the marker consistency check
  bool reordered = false;   // the detector's order was changed to the layout's frame

  size_t size() const { return imagePoints.size(); }
};

}  // namespace hew::targets
