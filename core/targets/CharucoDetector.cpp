// ChArUco boards and ArUco grids with OpenCV 4.6 contrib aruco. Markers come from
// cv::aruco::detectMarkers; ChArUco chessboard corners are interpolated here from the layout
// (so that both the 4.6 and the legacy ≤ 4.5 layouts work, opencv_contrib #3291) and checked
// against every marker that touches them: OpenCV's interpolation can place a corner on a
// wrong or far-away position when a marker is misread or the board is seen at an angle
// (opencv_contrib #3301, #3367), so a corner is kept only when the predictions of its two
// markers agree and cornerSubPix stays near them.
#include "targets/ArucoDictionary.h"
#include "targets/DetectorsDetail.h"

#include <opencv2/aruco.hpp>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include <map>

namespace hew::targets::detail {

namespace {

struct Markers {
  std::vector<std::vector<cv::Point2f>> corners;
  std::vector<int> ids;
};

Markers findMarkers(const cv::Mat& gray, const std::string& dictionary) {
  Markers m;
  auto params = cv::aruco::DetectorParameters::create();
  params->cornerRefinementMethod = cv::aruco::CORNER_REFINE_SUBPIX;
  cv::aruco::detectMarkers(gray, arucoDictionary(dictionary), m.corners, m.ids, params);
  return m;
}

cv::Point2f apply(const cv::Mat& h, const Eigen::Vector3d& p) {
  const double x = h.at<double>(0, 0) * p.x() + h.at<double>(0, 1) * p.y() + h.at<double>(0, 2);
  const double y = h.at<double>(1, 0) * p.x() + h.at<double>(1, 1) * p.y() + h.at<double>(1, 2);
  const double w = h.at<double>(2, 0) * p.x() + h.at<double>(2, 1) * p.y() + h.at<double>(2, 2);
  return {static_cast<float>(x / w), static_cast<float>(y / w)};
}

}  // namespace

TargetDetection detectCharuco(const cv::Mat& gray, const TargetLayout& layout,
                              const DetectOptions& o) {
  const TargetSpec& spec = layout.spec;
  TargetDetection d;
  d.detector = spec.legacyCharuco ? "charuco-legacy" : "charuco";
  Markers m = findMarkers(gray, spec.dictionary);
  // Marker id → index of the layout's marker; the square (row, col) of each marker.
  std::map<int, size_t> layoutIndex;
  for (size_t k = 0; k < layout.markers.size(); ++k) layoutIndex[layout.markers[k].id] = k;
  std::map<int, cv::Mat> homography;  // board (x, y) → image, per detected marker
  for (size_t k = 0; k < m.ids.size(); ++k) {
    auto it = layoutIndex.find(m.ids[k]);
    if (it == layoutIndex.end()) continue;
    std::vector<cv::Point2f> src;
    for (const auto& c : layout.markers[it->second].corners)
      src.emplace_back(static_cast<float>(c.x()), static_cast<float>(c.y()));
    cv::Mat h = cv::getPerspectiveTransform(src, m.corners[k]);
    if (!h.empty()) homography[m.ids[k]] = h;
  }
  d.markerCount = static_cast<int>(homography.size());
  if (homography.empty()) {
    d.reason = "no marker of the ChArUco board (" + spec.dictionary + ") was decoded";
    return d;
  }
  const double s = spec.squareSize, off = (s - spec.markerSize) / 2.0;
  // Markers touching inner corner (r, c): the squares (r, c), (r, c+1), (r+1, c), (r+1, c+1).
  std::map<std::pair<int, int>, int> markerAtSquare;
  for (const auto& mk : layout.markers) {
    const int col = static_cast<int>(std::floor(mk.corners[0].x() / s)),
              row = static_cast<int>(std::floor(mk.corners[0].y() / s));
    markerAtSquare[{row, col}] = mk.id;
  }
  std::vector<int> ids;
  std::vector<cv::Point2f> pixels;
  std::vector<double> tolerances;
  for (int r = 0; r + 1 < spec.rows; ++r)
    for (int c = 0; c + 1 < spec.cols; ++c) {
      const int id = r * (spec.cols - 1) + c;
      const Eigen::Vector3d& p = *layout.point(id);
      std::vector<cv::Point2f> predictions;
      double nearestPx = 1e9;
      for (auto [dr, dc] : {std::pair{0, 0}, {0, 1}, {1, 0}, {1, 1}}) {
        auto sq = markerAtSquare.find({r + dr, c + dc});
        if (sq == markerAtSquare.end()) continue;
        auto h = homography.find(sq->second);
        if (h == homography.end()) continue;
        const cv::Point2f q = apply(h->second, p);
        predictions.push_back(q);
        // Nearest marker corner to this chessboard corner, at distance off·√2 on the board.
        const auto& mk = layout.markers[layoutIndex[sq->second]];
        for (const auto& mc : mk.corners) {
          if ((mc - p).norm() < off * 1.5 + 1e-9)
            nearestPx = std::min<double>(nearestPx, cv::norm(apply(h->second, mc) - q));
        }
      }
      if (static_cast<int>(predictions.size()) < o.charucoMinMarkers || predictions.empty())
        continue;
      const double tol = o.charucoMaxDisagreement * nearestPx;
      if (predictions.size() == 2 && cv::norm(predictions[0] - predictions[1]) > tol) {
        ++d.rejectedCorners;
        continue;
      }
      cv::Point2f mean(0, 0);
      for (const auto& q : predictions) mean += q;
      mean *= 1.0f / predictions.size();
      if (mean.x < 0 || mean.y < 0 || mean.x >= gray.cols || mean.y >= gray.rows) continue;
      ids.push_back(id);
      pixels.push_back(mean);
      tolerances.push_back(tol);
    }
  if (!pixels.empty()) {
    // The window must stay clear of the marker corners: half the distance to them.
    double nearest = 1e9;
    for (double t : tolerances) nearest = std::min(nearest, t / o.charucoMaxDisagreement);
    const int w = o.subPixHalfWindow > 0 ? o.subPixHalfWindow
                                         : std::clamp(static_cast<int>(nearest * 0.5), 2, 11);
    std::vector<cv::Point2f> refined = pixels;
    cv::cornerSubPix(gray, refined, cv::Size(w, w), cv::Size(-1, -1),
                     cv::TermCriteria(cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 40, 0.001));
    std::vector<int> keptIds;
    std::vector<cv::Point2f> kept;
    for (size_t k = 0; k < refined.size(); ++k) {
      if (cv::norm(refined[k] - pixels[k]) > tolerances[k]) {
        ++d.rejectedCorners;
        continue;
      }
      keptIds.push_back(ids[k]);
      kept.push_back(refined[k]);
    }
    ids = keptIds;
    pixels = kept;
  }
  if (static_cast<int>(pixels.size()) < std::max(4, o.minPoints)) {
    d.reason = "only " + std::to_string(pixels.size()) +
               " ChArUco corners could be checked against their markers (" +
               std::to_string(d.markerCount) +
               " markers decoded); move the board closer or check --legacy/--dictionary";
    return d;
  }
  setPoints(d, layout, ids, pixels);
  d.found = true;
  return d;
}

TargetDetection detectArucoGrid(const cv::Mat& gray, const TargetLayout& layout,
                                const DetectOptions& o) {
  const TargetSpec& spec = layout.spec;
  TargetDetection d;
  d.detector = "aruco-grid";
  Markers m = findMarkers(gray, spec.dictionary);
  std::vector<int> ids;
  std::vector<cv::Point2f> pixels;
  for (size_t k = 0; k < m.ids.size(); ++k) {
    const int id = m.ids[k];
    if (id < spec.firstId || id >= spec.firstId + spec.rows * spec.cols) continue;
    ++d.markerCount;
    for (int c = 0; c < 4; ++c) {
      ids.push_back(4 * id + c);
      pixels.push_back(m.corners[k][c]);
    }
  }
  if (static_cast<int>(pixels.size()) < std::max(4, o.minPoints)) {
    d.reason = "only " + std::to_string(d.markerCount) + " markers of the ArUco grid (" +
               spec.dictionary + ") decoded";
    return d;
  }
  setPoints(d, layout, ids, pixels);
  d.found = true;
  return d;
}

}  // namespace hew::targets::detail
