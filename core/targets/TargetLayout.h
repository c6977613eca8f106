#pragma once
// The geometry of a target in its board frame (README "Board frames"):
//
//   chessboard   origin at the first inner corner, x along a row of `cols` corners, y along
//                the `rows` direction, z = x × y into the board. The outer square diagonally
//                beyond the origin is black (squares (i, j) counted from that outer square
//                are black when i + j is even). Point id = r·cols + c at (c·s, r·s, 0).
//   charuco      OpenCV 4.6 cv::aruco: origin at the top-left outer corner of the board, x to
//                the right, y down, z into the board; the top-left square is black (4.6) or,
//                for legacy boards with an even number of rows, white with marker 0 (≤ 4.5).
//                Chessboard corner id = r·(cols−1) + c at ((c+1)·s, (r+1)·s, 0); markers are
//                numbered row by row from the top left (firstId = 0).
//   aruco-grid   OpenCV GridBoard: origin at the top-left corner of the first marker, x right,
//                y down, z into the board; marker k at row k / cols, column k mod cols.
//                Point id = 4·markerId + corner (corners top-left, top-right, bottom-right,
//                bottom-left as printed).
//   aprilgrid    Kalibr: tag firstId at the bottom left as printed, ids row by row upwards;
//                origin at the bottom-left corner of that tag, x right, y up, z out of the
//                board (towards the viewer). Point id = 4·(tagId − firstId) + corner, corners
//                bottom-left, bottom-right, top-right, top-left (Kalibr's order).
//   apriltag     one tag, origin at its centre, x right, y up, z out of the tag
//                (cv::aruco's single-marker convention); corners as printed: bottom-left,
//                bottom-right, top-right, top-left (apriltag's detection order).
//   circles      OpenCV: circle (r, c) at (c·s, r·s, 0); acircles at ((2c + r mod 2)·s, r·s, 0);
//                x along a row, y along the rows, z into the board.

#include "base/Status.h"
#include "targets/TargetSpec.h"

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include <array>
#include <map>
#include <vector>

namespace hew::targets {

struct MarkerPlacement {
  int id = 0;                              // dictionary / family id
  std::array<Eigen::Vector3d, 4> corners;  // board frame, in the detector's corner order
};

struct TargetLayout {
  TargetSpec spec;
  std::vector<int> pointIds;             // every point the detector can report
  std::vector<Eigen::Vector3d> points;   // board frame, metres, z = 0
  std::vector<MarkerPlacement> markers;  // charuco, aruco-grid, aprilgrid, apriltag
  std::map<int, size_t> indexOfId;
  // For a grid of squares (chessboard, charuco): whether square (row, col) is black, with
  // rows/cols counted over the printed squares.
  // Printed extent in the board frame (x, y of two opposite corners, including a margin).
  Eigen::Vector2d printMin = Eigen::Vector2d::Zero(), printMax = Eigen::Vector2d::Zero();
  // Unit normal of the printed face, pointing towards a viewer who can read the print:
  // (0, 0, −1) for the OpenCV frames (z into the board), (0, 0, +1) for aprilgrid/apriltag.
  Eigen::Vector3d faceNormal = Eigen::Vector3d(0, 0, -1);

  const Eigen::Vector3d* point(int id) const;
};

Expected<TargetLayout> makeLayout(const TargetSpec& spec);

// An ideal, printable image of the target (white paper, black ink), and the affine map from
// board coordinates (x, y, metres) to its pixel coordinates (pixel centres at integer + 0.5).
struct TargetTexture {
  cv::Mat image;  // CV_8UC1
  Eigen::Matrix<double, 2, 3> pixelFromBoard = Eigen::Matrix<double, 2, 3>::Zero();
};
Expected<TargetTexture> renderTargetTexture(const TargetLayout& layout, double pixelsPerMetre);

}  // namespace hew::targets
