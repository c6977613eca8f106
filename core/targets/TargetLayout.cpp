#include "targets/TargetLayout.h"

#include "targets/AprilTagFamily.h"
#include "targets/ArucoDictionary.h"

#include <opencv2/aruco.hpp>
#include <opencv2/imgproc.hpp>

extern "C" {
#include <apriltag.h>
}

#include <cmath>

namespace hew::targets {

const Eigen::Vector3d* TargetLayout::point(int id) const {
  auto it = indexOfId.find(id);
  return it == indexOfId.end() ? nullptr : &points[it->second];
}

namespace {

void addPoint(TargetLayout& l, int id, const Eigen::Vector3d& p) {
  l.indexOfId[id] = l.points.size();
  l.pointIds.push_back(id);
  l.points.push_back(p);
}

// ChArUco: does square (row, col) (from the top left) carry a marker?
bool charucoSquareHasMarker(const TargetSpec& s, int row, int col) {
  const bool legacyFlip = s.legacyCharuco && (s.rows % 2 == 0);
  // OpenCV 4.6: the top-left square is black, markers on (row + col) odd. OpenCV ≤ 4.5 counted
  // rows from the bottom, which for an even number of rows puts a marker on the top-left square.
  return legacyFlip ? (row + col) % 2 == 0 : (row + col) % 2 == 1;
}

}  // namespace

Expected<TargetLayout> makeLayout(const TargetSpec& spec) {
  std::string why;
  if (!spec.check(&why)) return Status::invalidInput(why);
  TargetLayout l;
  l.spec = spec;
  const double s = spec.squareSize;
  switch (spec.type) {
    case TargetType::Chessboard:
      for (int r = 0; r < spec.rows; ++r)
        for (int c = 0; c < spec.cols; ++c) addPoint(l, r * spec.cols + c, {c * s, r * s, 0.0});
      l.printMin = {-2 * s, -2 * s};
      l.printMax = {(spec.cols + 1) * s, (spec.rows + 1) * s};
      break;
    case TargetType::Charuco: {
      for (int r = 0; r + 1 < spec.rows; ++r)
        for (int c = 0; c + 1 < spec.cols; ++c)
          addPoint(l, r * (spec.cols - 1) + c, {(c + 1) * s, (r + 1) * s, 0.0});
      const double m = spec.markerSize, off = (s - m) / 2.0;
      int id = 0;
      for (int r = 0; r < spec.rows; ++r)
        for (int c = 0; c < spec.cols; ++c) {
          if (!charucoSquareHasMarker(spec, r, c)) continue;
          MarkerPlacement mp;
          mp.id = id++;
          const Eigen::Vector3d tl(c * s + off, r * s + off, 0.0);
          mp.corners = {tl, tl + Eigen::Vector3d(m, 0, 0), tl + Eigen::Vector3d(m, m, 0),
                        tl + Eigen::Vector3d(0, m, 0)};
          l.markers.push_back(mp);
        }
      l.printMin = {-0.5 * s, -0.5 * s};
      l.printMax = {(spec.cols + 0.5) * s, (spec.rows + 0.5) * s};
      break;
    }
    case TargetType::ArucoGrid: {
      const double m = spec.markerSize, step = m + spec.spacing;
      for (int r = 0; r < spec.rows; ++r)
        for (int c = 0; c < spec.cols; ++c) {
          MarkerPlacement mp;
          mp.id = spec.firstId + r * spec.cols + c;
          const Eigen::Vector3d tl(c * step, r * step, 0.0);
          mp.corners = {tl, tl + Eigen::Vector3d(m, 0, 0), tl + Eigen::Vector3d(m, m, 0),
                        tl + Eigen::Vector3d(0, m, 0)};
          for (int k = 0; k < 4; ++k) addPoint(l, 4 * mp.id + k, mp.corners[k]);
          l.markers.push_back(mp);
        }
      const double margin = std::max(spec.spacing, 0.25 * m);
      l.printMin = {-margin, -margin};
      l.printMax = {spec.cols * step - spec.spacing + margin,
                    spec.rows * step - spec.spacing + margin};
      break;
    }
    case TargetType::AprilGrid: {
      const double t = spec.markerSize, step = t * (1.0 + spec.spacing);
      for (int r = 0; r < spec.rows; ++r)
        for (int c = 0; c < spec.cols; ++c) {
          MarkerPlacement mp;
          mp.id = spec.firstId + r * spec.cols + c;
          const Eigen::Vector3d bl(c * step, r * step, 0.0);  // y up (Kalibr)
          mp.corners = {bl, bl + Eigen::Vector3d(t, 0, 0), bl + Eigen::Vector3d(t, t, 0),
                        bl + Eigen::Vector3d(0, t, 0)};
          for (int k = 0; k < 4; ++k) addPoint(l, 4 * (mp.id - spec.firstId) + k, mp.corners[k]);
          l.markers.push_back(mp);
        }
      const double margin = std::max(t * spec.spacing * 2.0, 0.3 * t);
      l.printMin = {-margin, -margin};
      l.printMax = {spec.cols * step - t * spec.spacing + margin,
                    spec.rows * step - t * spec.spacing + margin};
      break;
    }
    case TargetType::AprilTag: {
      const double h = spec.markerSize / 2.0;
      MarkerPlacement mp;
      mp.id = spec.firstId < 0 ? 0 : spec.firstId;
      mp.corners = {
          Eigen::Vector3d(-h, -h, 0), Eigen::Vector3d(h, -h, 0), Eigen::Vector3d(h, h, 0),
          Eigen::Vector3d(-h, h, 0)};  // y up: bottom-left, bottom-right, top-right, top-left
      for (int k = 0; k < 4; ++k) addPoint(l, k, mp.corners[k]);
      l.markers.push_back(mp);
      l.printMin = {-1.6 * h, -1.6 * h};
      l.printMax = {1.6 * h, 1.6 * h};
      break;
    }
    case TargetType::CircleGrid:
    case TargetType::AsymmetricCircleGrid: {
      const bool asym = spec.type == TargetType::AsymmetricCircleGrid;
      double maxX = 0;
      for (int r = 0; r < spec.rows; ++r)
        for (int c = 0; c < spec.cols; ++c) {
          const double x = asym ? (2 * c + r % 2) * s : c * s;
          maxX = std::max(maxX, x);
          addPoint(l, r * spec.cols + c, {x, r * s, 0.0});
        }
      l.printMin = {-s, -s};
      l.printMax = {maxX + s, (spec.rows - 1) * s + s};
      break;
    }
  }
  if (spec.type == TargetType::AprilGrid || spec.type == TargetType::AprilTag)
    l.faceNormal = Eigen::Vector3d(0, 0, 1);
  return l;
}

namespace {

// Board-axis orientation of the print: for y-up frames the first image row is the largest y.
bool yUp(TargetType t) { return t == TargetType::AprilGrid || t == TargetType::AprilTag; }

void fillQuad(cv::Mat& img, const TargetTexture& tex, const Eigen::Vector2d& a,
              const Eigen::Vector2d& b, unsigned char value) {
  // Axis-aligned rectangle with corners a, b in board coordinates (pixel edges exact).
  const Eigen::Vector2d pa = tex.pixelFromBoard * Eigen::Vector3d(a.x(), a.y(), 1.0);
  const Eigen::Vector2d pb = tex.pixelFromBoard * Eigen::Vector3d(b.x(), b.y(), 1.0);
  const int x0 = static_cast<int>(std::lround(std::min(pa.x(), pb.x())));
  const int x1 = static_cast<int>(std::lround(std::max(pa.x(), pb.x())));
  const int y0 = static_cast<int>(std::lround(std::min(pa.y(), pb.y())));
  const int y1 = static_cast<int>(std::lround(std::max(pa.y(), pb.y())));
  cv::Rect r(x0, y0, x1 - x0, y1 - y0);
  r &= cv::Rect(0, 0, img.cols, img.rows);
  if (r.area() > 0) img(r).setTo(value);
}

// Paste a square marker image (cells × cells, 0/255) over the axis-aligned square whose board
// corners are `lo`..`hi`, the marker's top row at the printed top.
void pasteMarker(cv::Mat& img, const TargetTexture& tex, const cv::Mat& marker,
                 const Eigen::Vector2d& lo, const Eigen::Vector2d& hi) {
  const Eigen::Vector2d pa = tex.pixelFromBoard * Eigen::Vector3d(lo.x(), lo.y(), 1.0);
  const Eigen::Vector2d pb = tex.pixelFromBoard * Eigen::Vector3d(hi.x(), hi.y(), 1.0);
  const int x0 = static_cast<int>(std::lround(std::min(pa.x(), pb.x())));
  const int x1 = static_cast<int>(std::lround(std::max(pa.x(), pb.x())));
  const int y0 = static_cast<int>(std::lround(std::min(pa.y(), pb.y())));
  const int y1 = static_cast<int>(std::lround(std::max(pa.y(), pb.y())));
  cv::Rect r(x0, y0, x1 - x0, y1 - y0);
  if (r.width <= 0 || r.height <= 0 || (r & cv::Rect(0, 0, img.cols, img.rows)) != r) return;
  cv::Mat scaled;
  cv::resize(marker, scaled, r.size(), 0, 0, cv::INTER_NEAREST);
  scaled.copyTo(img(r));
}

}  // namespace

Expected<TargetTexture> renderTargetTexture(const TargetLayout& l, double ppm) {
  const TargetSpec& spec = l.spec;
  if (!(ppm > 0)) return Status::invalidInput("texture resolution must be > 0 pixels per metre");
  TargetTexture tex;
  const double w = (l.printMax.x() - l.printMin.x()) * ppm,
               h = (l.printMax.y() - l.printMin.y()) * ppm;
  if (w * h > 64e6)
    return Status::invalidInput("target texture would be too large; lower the resolution");
  tex.image = cv::Mat(static_cast<int>(std::ceil(h)), static_cast<int>(std::ceil(w)), CV_8UC1,
                      cv::Scalar(255));
  if (yUp(spec.type))
    tex.pixelFromBoard << ppm, 0, -l.printMin.x() * ppm, 0, -ppm, l.printMax.y() * ppm;
  else
    tex.pixelFromBoard << ppm, 0, -l.printMin.x() * ppm, 0, ppm, -l.printMin.y() * ppm;
  cv::Mat& img = tex.image;
  const double s = spec.squareSize;
  switch (spec.type) {
    case TargetType::Chessboard:
      // squares (i, j) for i in 0..cols, j in 0..rows, square (0, 0) beyond the origin corner.
      for (int j = 0; j <= spec.rows; ++j)
        for (int i = 0; i <= spec.cols; ++i)
          if ((i + j) % 2 == 0) fillQuad(img, tex, {(i - 1) * s, (j - 1) * s}, {i * s, j * s}, 0);
      break;
    case TargetType::Charuco: {
      for (int r = 0; r < spec.rows; ++r)
        for (int c = 0; c < spec.cols; ++c) {
          const bool marker =
              (spec.legacyCharuco && spec.rows % 2 == 0) ? (r + c) % 2 == 0 : (r + c) % 2 == 1;
          if (!marker) fillQuad(img, tex, {c * s, r * s}, {(c + 1) * s, (r + 1) * s}, 0);
        }
      auto dict = arucoDictionary(spec.dictionary);
      for (const auto& m : l.markers) {
        cv::Mat mk;
        cv::aruco::drawMarker(dict, m.id, dict->markerSize + 2, mk, 1);
        pasteMarker(img, tex, mk, m.corners[0].head<2>(), m.corners[2].head<2>());
      }
      break;
    }
    case TargetType::ArucoGrid: {
      auto dict = arucoDictionary(spec.dictionary);
      for (const auto& m : l.markers) {
        cv::Mat mk;
        cv::aruco::drawMarker(dict, m.id, dict->markerSize + 2, mk, 1);
        pasteMarker(img, tex, mk, m.corners[0].head<2>(), m.corners[2].head<2>());
      }
      break;
    }
    case TargetType::AprilGrid:
    case TargetType::AprilTag: {
      AprilTagFamily fam(spec.dictionary);
      if (!fam.valid()) return Status::invalidInput("unknown AprilTag family " + spec.dictionary);
      const double t = spec.markerSize;
      const double cell = t / fam.borderWidth();
      const double pad = cell * (fam.totalWidth() - fam.borderWidth()) / 2.0;
      for (const auto& m : l.markers) {
        if (m.id >= fam.tagCount())
          return Status::invalidInput("tag id " + std::to_string(m.id) + " is not in family " +
                                      spec.dictionary);
        image_u8_t* tag = apriltag_to_image(fam.get(), m.id);
        cv::Mat mk(tag->height, tag->width, CV_8UC1, tag->buf, tag->stride);
        // corners[0] is bottom-left, corners[2] top-right (y up): the marker's lo/hi in x and y.
        const Eigen::Vector2d lo = m.corners[0].head<2>() - Eigen::Vector2d(pad, pad);
        const Eigen::Vector2d hi = m.corners[2].head<2>() + Eigen::Vector2d(pad, pad);
        pasteMarker(img, tex, mk.clone(), lo, hi);
        image_u8_destroy(tag);
      }
      if (spec.type == TargetType::AprilGrid && !fam.get()->reversed_border) {
        // Kalibr's small black squares in the gaps between tags: their corners touch the tag
        // corners and make X-junctions that sub-pixel refinement locks onto.
        const double g = t * spec.spacing, step = t + g;
        for (int r = 0; r <= spec.rows; ++r)
          for (int c = 0; c <= spec.cols; ++c) {
            const Eigen::Vector2d lo(c * step - g, r * step - g);
            fillQuad(img, tex, lo, lo + Eigen::Vector2d(g, g), 0);
          }
      }
      break;
    }
    case TargetType::CircleGrid:
    case TargetType::AsymmetricCircleGrid: {
      const double d = spec.markerSize > 0 ? spec.markerSize : 0.5 * s;
      for (const auto& p : l.points) {
        const Eigen::Vector2d c = tex.pixelFromBoard * Eigen::Vector3d(p.x(), p.y(), 1.0);
        // Sub-pixel centre with 4 fractional bits so the ideal print is exact.
        cv::circle(img,
                   cv::Point(static_cast<int>(std::lround(c.x() * 16 - 8)),
                             static_cast<int>(std::lround(c.y() * 16 - 8))),
                   static_cast<int>(std::lround(d / 2 * ppm * 16)), cv::Scalar(0), cv::FILLED,
                   cv::LINE_AA, 4);
      }
      break;
    }
  }
  return tex;
}

}  // namespace hew::targets
