#pragma once
// A calibration target described by data, never by code (issue 4). What rows and cols count
// depends on the type (README "Targets"):
//   chessboard            inner corners (a 9 × 6 board has 10 × 7 squares)
//   charuco               squares (OpenCV CharucoBoard squaresX = cols, squaresY = rows)
//   aruco-grid            markers (OpenCV GridBoard markersX = cols, markersY = rows)
//   aprilgrid             tags (Kalibr tagCols = cols, tagRows = rows)
//   apriltag              one tag (rows = cols = 1)
//   circles, acircles     circles per row (cols) and rows, as OpenCV's findCirclesGrid
// Lengths are metres.

#include <optional>
#include <string>

namespace hew::targets {

enum class TargetType {
  Chessboard,
  Charuco,
  ArucoGrid,
  AprilGrid,
  AprilTag,
  CircleGrid,  // symmetric
  AsymmetricCircleGrid
};
// "chessboard", "charuco", "aruco-grid", "aprilgrid", "apriltag", "circles", "acircles"
const char* targetTypeName(TargetType type);
std::optional<TargetType> targetTypeFromName(const std::string& name);

enum class ChessboardDetector {
  Classic,     // findChessboardCorners + cornerSubPix
  SectorBased  // findChessboardCornersSB
};
const char* chessboardDetectorName(ChessboardDetector d);  // "classic", "sb"
std::optional<ChessboardDetector> chessboardDetectorFromName(const std::string& name);

struct TargetSpec {
  TargetType type = TargetType::Chessboard;
  int rows = 6;
  int cols = 9;
  // chessboard / charuco: side of a square; circles: centre-to-centre spacing (for acircles
  // OpenCV's convention: the object point of circle (r, c) is ((2c + r mod 2)·s, r·s)).
  double squareSize = 0.025;
  // charuco / aruco-grid / apriltag / aprilgrid: side of the marker's black border.
  // circles: diameter of a circle (0: half the spacing).
  double markerSize = 0.0;
  // aruco-grid: gap between markers in metres; aprilgrid: gap divided by the tag size
  // (Kalibr's tagSpacing ratio).
  double spacing = 0.0;
  // charuco / aruco-grid: OpenCV dictionary name ("DICT_4X4_50", ...);
  // apriltag / aprilgrid: apriltag family ("tag36h11", "tag25h9", "tag16h5", "tagStandard41h12"...)
  std::string dictionary;
  // aruco-grid / aprilgrid: id of the first marker; apriltag: the tag's id (−1: any single tag)
  int firstId = 0;
  // charuco: boards printed by OpenCV ≤ 4.5 with an even number of rows have a marker in the
  // top-left square (opencv_contrib #3291); OpenCV 4.6 leaves that square black.
  bool legacyCharuco = false;
  ChessboardDetector chessboardDetector = ChessboardDetector::Classic;

  bool check(std::string* why) const;
  // One line for logs: "chessboard 9x6 inner corners, square 0.0236 m".
  std::string describe() const;
  bool isPlanar() const { return true; }
};

}  // namespace hew::targets
