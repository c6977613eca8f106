#pragma once
// Builds the SceneSnapshot that the views and the report draw, from the samples of a
// session and the report of the last solve. Qt-free and VTK-free: the GUI calls it on the
// GUI thread after a solve, the headless report calls it directly.

#include "handeye/HandEye.h"
#include "widgets/SceneSnapshot.h"

#include <string>
#include <vector>

namespace hew::widgets {

struct SampleInput {
  handeye::PoseSample pose;
  bool excluded = false;     // by the user
  bool rejected = false;     // no usable camera pose (failed detection)
  std::string reason;        // the user's or the detector's reason
  std::string imagePath;
  std::vector<Eigen::Vector2d> detectedCorners;
};

struct SnapshotInput {
  handeye::Setup setup = handeye::Setup::EyeInHand;
  std::string title;
  std::vector<SampleInput> samples;  // every sample of the session, in session order
  const handeye::HandEyeReport* report = nullptr;  // solve over the used samples, or null
  int method = -1;                   // index into report->results; −1 = the recommended one
  CameraIntrinsics camera;
  TargetLayoutView target;
  double maxRotationResidualDeg = 0.5;
  double maxTranslationResidualMm = 2.0;
  double invariantAngleToleranceDeg = 1.0;
  double invariantPitchToleranceMm = 10.0;
  int selectedSample = -1;
};

SceneSnapshot makeSnapshot(const SnapshotInput& input);

// The samples a solve uses: neither excluded nor rejected.
std::vector<handeye::PoseSample> usedSamples(const std::vector<SampleInput>& samples);

}  // namespace hew::widgets
