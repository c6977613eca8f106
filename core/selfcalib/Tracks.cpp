#include "selfcalib/Tracks.h"

#include <opencv2/calib3d.hpp>
#include <opencv2/features2d.hpp>

#include <map>
#include <numeric>

namespace hew::selfcalib {

namespace {

struct Features {
  std::vector<cv::KeyPoint> keypoints;
  cv::Mat descriptors;
};

cv::Ptr<cv::Feature2D> makeDetector(const FeatureTrackOptions& o) {
  switch (o.kind) {
    case FeatureKind::Orb:
      return cv::ORB::create(o.maxFeatures);
    case FeatureKind::Akaze:
      return cv::AKAZE::create();
    case FeatureKind::Sift:
      break;
  }
  return cv::SIFT::create(o.maxFeatures);
}

int findRoot(std::vector<int>& parent, int a) {
  while (parent[static_cast<size_t>(a)] != a)
    a = parent[static_cast<size_t>(a)] =
        parent[static_cast<size_t>(parent[static_cast<size_t>(a)])];
  return a;
}

// Ratio-tested, F-verified matches between two images (indices into their keypoints).
std::vector<cv::DMatch> verifiedMatches(const Features& a, const Features& b,
                                        const FeatureTrackOptions& o) {
  if (a.descriptors.empty() || b.descriptors.empty()) return {};
  const bool binary = a.descriptors.type() == CV_8U;
  cv::BFMatcher matcher(binary ? cv::NORM_HAMMING : cv::NORM_L2);
  std::vector<std::vector<cv::DMatch>> knn;
  matcher.knnMatch(a.descriptors, b.descriptors, knn, 2);
  std::vector<cv::DMatch> good;
  for (const auto& m : knn)
    if (m.size() == 2 && m[0].distance < o.ratio * m[1].distance) good.push_back(m[0]);
  if (static_cast<int>(good.size()) < o.minMatches) return {};
  std::vector<cv::Point2f> pa, pb;
  for (const auto& m : good) {
    pa.push_back(a.keypoints[static_cast<size_t>(m.queryIdx)].pt);
    pb.push_back(b.keypoints[static_cast<size_t>(m.trainIdx)].pt);
  }
  std::vector<uchar> inlier;
  const cv::Mat f = cv::findFundamentalMat(pa, pb, cv::FM_RANSAC, o.ransacPx, 0.999, inlier);
  if (f.empty()) return {};
  std::vector<cv::DMatch> out;
  for (size_t k = 0; k < good.size(); ++k)
    if (inlier[k]) out.push_back(good[k]);
  return static_cast<int>(out.size()) < o.minMatches ? std::vector<cv::DMatch>{} : out;
}

}  // namespace

bool parseFeatureKind(const std::string& name, FeatureKind* kind) {
  if (name == "orb")
    *kind = FeatureKind::Orb;
  else if (name == "sift")
    *kind = FeatureKind::Sift;
  else if (name == "akaze")
    *kind = FeatureKind::Akaze;
  else
    return false;
  return true;
}

bool FeatureTrackOptions::check(std::string* why) const {
  if (maxFeatures < 10 || !(ratio > 0.0 && ratio < 1.0) || !(ransacPx > 0.0) || minMatches < 8 ||
      minTrackLength < 2) {
    if (why)
      *why =
          "feature options: maxFeatures >= 10, ratio in (0, 1), ransacPx > 0, minMatches >= 8, "
          "minTrackLength >= 2";
    return false;
  }
  return true;
}

Expected<TrackSet> featureTracks(const std::vector<cv::Mat>& images, const FeatureTrackOptions& o,
                                 ProgressSink& progress, const StopToken& stop) {
  if (std::string why; !o.check(&why)) return Status::invalidInput(why);
  std::vector<Features> f(images.size());
  cv::Ptr<cv::Feature2D> detector = makeDetector(o);
  std::vector<int> offset(images.size() + 1, 0);
  for (size_t i = 0; i < images.size(); ++i) {
    if (stop.stopRequested()) return Status::cancelled("stopped while detecting features");
    progress.report(0.5 * i / images.size(),
                    "features " + std::to_string(i + 1) + "/" + std::to_string(images.size()));
    if (images[i].empty())
      return Status::invalidInput("image " + std::to_string(i + 1) + " is empty");
    detector->detectAndCompute(images[i], cv::noArray(), f[i].keypoints, f[i].descriptors);
    offset[i + 1] = offset[i] + static_cast<int>(f[i].keypoints.size());
  }
  std::vector<int> parent(static_cast<size_t>(offset.back()));
  std::iota(parent.begin(), parent.end(), 0);
  for (size_t i = 0; i < images.size(); ++i)
    for (size_t k = i + 1; k < images.size(); ++k) {
      if (stop.stopRequested()) return Status::cancelled("stopped while matching features");
      for (const auto& m : verifiedMatches(f[i], f[k], o)) {
        const int a = findRoot(parent, offset[i] + m.queryIdx),
                  b = findRoot(parent, offset[k] + m.trainIdx);
        if (a != b) parent[static_cast<size_t>(std::max(a, b))] = std::min(a, b);
      }
    }
  std::map<int, Track> byRoot;
  std::map<int, bool> conflicted;
  for (size_t i = 0; i < images.size(); ++i)
    for (size_t k = 0; k < f[i].keypoints.size(); ++k) {
      const int root = findRoot(parent, offset[i] + static_cast<int>(k));
      Track& t = byRoot[root];
      if (!t.images.empty() && t.images.back() == static_cast<int>(i))
        conflicted[root] = true;  // two features, one image
      t.images.push_back(static_cast<int>(i));
      t.pixels.emplace_back(f[i].keypoints[k].pt.x, f[i].keypoints[k].pt.y);
    }
  TrackSet out;
  out.imageCount = static_cast<int>(images.size());
  for (auto& [root, t] : byRoot)
    if (!conflicted.count(root) && static_cast<int>(t.images.size()) >= o.minTrackLength)
      out.tracks.push_back(std::move(t));
  progress.report(1.0, std::to_string(out.tracks.size()) + " tracks");
  if (out.tracks.empty())
    return Status::degenerate("no feature track spans " + std::to_string(o.minTrackLength) +
                              " images");
  return out;
}

TrackSet cornerTracks(const std::vector<std::optional<targets::TargetDetection>>& detections,
                      int minTrackLength) {
  std::map<int, Track> byId;
  for (size_t i = 0; i < detections.size(); ++i) {
    if (!detections[i] || !detections[i]->found) continue;
    const auto& d = *detections[i];
    for (size_t k = 0; k < d.imagePoints.size(); ++k) {
      Track& t = byId[d.pointIds.empty() ? static_cast<int>(k) : d.pointIds[k]];
      t.images.push_back(static_cast<int>(i));
      t.pixels.push_back(d.imagePoints[k]);
    }
  }
  TrackSet out;
  out.imageCount = static_cast<int>(detections.size());
  for (auto& [id, t] : byId)
    if (static_cast<int>(t.images.size()) >= minTrackLength) out.tracks.push_back(std::move(t));
  return out;
}

}  // namespace hew::selfcalib
