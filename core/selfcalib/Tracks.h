#pragma once
// Tracks of anonymous scene points for self-calibration (thesis §3.4.2 step 2):
// - from OpenCV features (ORB, SIFT or AKAZE): every image matched against every later one
//   with Lowe's ratio test and a fundamental-matrix RANSAC, the pairwise matches joined into
//   tracks (union–find), tracks seen twice in one image dropped;
// - from the target corners of an ordinary session, used as anonymous points (a known
//   answer on real data): the layout's point id joins the observations, nothing else of the
//   target is used.

#include "base/Progress.h"
#include "base/Status.h"
#include "selfcalib/SelfCalibTypes.h"
#include "targets/TargetDetection.h"

#include <opencv2/core.hpp>

#include <optional>
#include <string>
#include <vector>

namespace hew::selfcalib {

enum class FeatureKind { Orb, Sift, Akaze };
bool parseFeatureKind(const std::string& name, FeatureKind* kind);  // "orb", "sift", "akaze"

struct FeatureTrackOptions {
  FeatureKind kind = FeatureKind::Sift;
  int maxFeatures = 4000;
  double ratio = 0.8;     // Lowe's ratio test
  double ransacPx = 1.5;  // fundamental-matrix inlier threshold
  int minMatches = 20;    // a pair with fewer verified matches is ignored
  int minTrackLength = 3;

  bool check(std::string* why) const;
};

Expected<TrackSet> featureTracks(const std::vector<cv::Mat>& images,
                                 const FeatureTrackOptions& options, ProgressSink& progress,
                                 const StopToken& stop);

// One entry per image (std::nullopt or !found: no observations in that image).
TrackSet cornerTracks(const std::vector<std::optional<targets::TargetDetection>>& detections,
                      int minTrackLength = 3);

}  // namespace hew::selfcalib
