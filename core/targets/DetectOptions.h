#pragma once

#include <cstdint>
#include <string>

namespace hew::targets {

struct DetectOptions {
  // Half size of the cornerSubPix window in pixels (0: from the spacing of the corners).
  int subPixHalfWindow = 0;
  // ChArUco: a chessboard corner is interpolated from each detected marker that touches it;
  // require this many (1 or 2). With 2 the two predictions must agree.
  int charucoMinMarkers = 2;
  // ChArUco: the two predictions, and the refined corner against them, may differ by at most
  // this fraction of the distance from the corner to the nearest marker corner.
  double charucoMaxDisagreement = 0.5;
  // AprilTag detector: decimation of the quad search (1: full resolution) and blur sigma.
  double aprilQuadDecimate = 1.0;
  double aprilQuadSigma = 0.0;
  // Minimum points for a usable detection of partial targets (charuco, aruco, aprilgrid).
  int minPoints = 6;
  // Images whose header declares more pixels are refused before decoding (ImageFile.h).
  int64_t maxImagePixels = 50'000'000;

  bool check(std::string* why) const;
};

}  // namespace hew::targets
