#pragma once
// What a self-calibration (thesis chapter 3) runs on, gathered once for the `selfcalibrate`
// command and the GUI's self-calibration page: the tracks and robot poses of an eye-in-hand
// session (target corners as anonymous points, or OpenCV features of its images), or the
// synthetic Tab. 3.1 scene with its truth; and the controller's options for that input.
// A separate library (hew_selfcalib_session) so that hew_selfcalib does not depend on session.

#include "base/Progress.h"
#include "base/Status.h"
#include "geometry/Rigid3.h"
#include "selfcalib/SelfCalibTypes.h"
#include "selfcalib/SelfCalibration.h"
#include "selfcalib/SyntheticScene.h"

#include <optional>
#include <string>
#include <vector>

namespace hew::selfcalib {

struct SelfCalibInput {
  TrackSet tracks;
  std::vector<geometry::Rigid3> baseFromGripper;  // one per image
  std::vector<std::string> ids;                   // sample ids (synthetic: "p1", "p2", …)
  std::vector<std::string> imagePaths;            // resolved image files (synthetic: none)
  int width = 0, height = 0;                      // image size (px)
  std::string features;                           // how the tracks were made
  // The truth when the input is simulated: intrinsics and X = camera_from_gripper.
  std::optional<Intrinsics5> trueIntrinsics;
  std::optional<geometry::Rigid3> trueCameraFromGripper;
  // What the session already knows from its target (never used by the run, only shown next
  // to the result): its intrinsics, and the hand-eye X of its last target-based calibration.
  std::optional<Intrinsics5> targetIntrinsics;
  std::string targetIntrinsicsSource;  // the session's "calibrated", "given", "file:…"
  std::optional<geometry::Rigid3> targetCameraFromGripper;
  // The start of the linear step (§3.4.2) when the input brings one (synthetic: Tab. 3.1's
  // initialisation and X̃ off the truth by 5° and 2 cm, as in the study); otherwise the
  // controller's rough start.
  std::optional<Intrinsics5> initialIntrinsics;
  std::optional<geometry::Rigid3> initialCameraFromGripper;
};

// "orb", "sift", "akaze" or "target-corners".
bool isSelfCalibFeatures(const std::string& features);

// An eye-in-hand session file: its usable samples (not excluded, with an image; for
// target-corners with a detection, detecting the target first where needed). InvalidInput
// for a bad session, features name or image; the feature matcher's error otherwise.
Expected<SelfCalibInput> loadSessionInput(const std::string& sessionPath,
                                          const std::string& features, ProgressSink& progress,
                                          const StopToken& stop);

// The synthetic Tab. 3.1 scene (SyntheticScene.h) as an input, with its truth.
SelfCalibInput syntheticInput(const SceneOptions& scene);

// The bundle's noise model and whether it runs (`selfcalibrate`'s flags).
struct SelfCalibSettings {
  bool euclideanBundle = true;
  double pixelSigmaPx = 0.3;
  double robotSigmaDeg = 0.2;  // 0: robot poses exact
  double robotSigmaMm = 2.0;
};

// The controller's options for `input`: image size, its start, bundle, a Huber loss for
// feature tracks (outliers) and none for target corners or synthetic tracks.
SelfCalibOptions selfCalibOptionsFor(const SelfCalibInput& input, const SelfCalibSettings& s);

// Errors of a result against the input's truth, or else against the session's target-based
// values (nullopt without either; `againstTruth` tells which).
struct TruthComparison {
  double rotationErrorDeg = 0, translationErrorMm = 0;  // of camera_from_gripper
  Intrinsics5 intrinsicsErrorPercent;                   // |est − true| / |true| · 100
                                                        // (skew and centre: / α_v)
  bool againstTruth = true;
  bool hasCameraFromGripper = true;  // false: only the intrinsics could be compared
};
std::optional<TruthComparison> compareToTruth(const SelfCalibInput& input,
                                              const SelfCalibResult& result);

// Every observation of image i beside its reprojection through the result (C, X, the points
// and, after the bundle, the robot corrections Δ_i): what the per-image RMS is made of.
struct ImageResiduals {
  std::vector<Eigen::Vector2d> observedPx, predictedPx;
};
std::vector<ImageResiduals> imageResiduals(const SelfCalibInput& input,
                                           const SelfCalibResult& result);

}  // namespace hew::selfcalib
