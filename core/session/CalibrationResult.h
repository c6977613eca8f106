#pragma once
// The typed result of a calibration of a session, as `calibrate`, `report` and the GUI
// produce it and as session.json keeps it ("result", the structure of `calibrate --json`,
// README "Result JSON"). It is read back on load, so a reopened session shows its result
// without solving again.

#include "camera/CameraIntrinsics.h"
#include "geometry/Rigid3.h"
#include "handeye/HandEye.h"
#include "handeye/Outliers.h"
#include "session/ConventionCheck.h"

#include <optional>
#include <string>
#include <vector>

namespace hew::session {

// The image-space refinement of the recommended hand-eye result (ReprojectionRefinement.h).
struct RefinementResult {
  geometry::Rigid3 handEye;  // gripper_from_camera (eye-in-hand) or base_from_camera (eye-to-hand)
  geometry::Rigid3 world;    // base_from_target (eye-in-hand) or gripper_from_target (eye-to-hand)
  camera::CameraIntrinsics intrinsics;
  bool refinedIntrinsics = false;
  double rmsBeforePx = 0.0, rmsAfterPx = 0.0;  // over all points, with the initial / refined values
  std::vector<double> perSampleRmsPx;          // after
  handeye::SpreadResiduals
      spread;  // of the constant transform from the PnP poses and the refined hand-eye
  int iterations = 0;
  size_t sampleCount = 0, pointCount = 0;
};

// One vocabulary for what a sample is after a calibration, used by the CLI, the report, the
// GUI's table, colours and retake list alike. Pending, Rejected and Excluded come from the
// session's SampleState; a used sample is Good, OverThreshold or Inconsistent.
enum class SampleVerdict {
  Good,           // used, consistent, within the thresholds
  OverThreshold,  // used, but its residual exceeds a threshold
  Inconsistent,   // flagged by the screw invariants (thesis eq. 2.22–2.23)
  Excluded,       // left out by the user (reason says why)
  Rejected,       // the pipeline could not use it (reason says why)
  Pending         // not detected yet
};
const char* sampleVerdictName(SampleVerdict v);  // "good", "over-threshold", "inconsistent", ...
std::optional<SampleVerdict> sampleVerdictFromName(const std::string& name);

struct SampleAssessment {
  std::string id;
  SampleVerdict verdict = SampleVerdict::Pending;
  std::string reason;  // why it is not Good, in words ("" when Good)
  // Residual of this sample under the assessed method (the spread of the transform that
  // must be constant, README "Result JSON"); empty when the sample was not used.
  std::optional<double> rotationResidualDeg, translationResidualMm;
  // How far the other samples predict this one's constant transform (validation of the
  // assessed method), and the statistical test against the estimated noise in σ
  // (handeye/Outliers.h); empty when not computed.
  std::optional<double> predictedRotationDeg, predictedTranslationMm, testSigmas;
  // The same prediction as the camera sees it: RMS distance between the detected corners and
  // the target projected at the predicted camera_from_target (px).
  std::optional<double> predictedPx;
};

struct Verdict {
  bool passed = false;
  int exitCode = 1;  // 0 passed, 1 a threshold exceeded / degenerate / no result, 2 bad input
  std::string text;  // "all 12 used samples within the thresholds", ...
  std::vector<std::string> flagged;   // "id: reason" of every used sample that is not Good
  std::vector<std::string> retakes;   // ids to take again (over threshold, inconsistent, outlier)
  std::vector<std::string> outliers;  // "id: reason" of every sample excluded automatically
};

struct Assessment {
  int method = -1;  // index into the report's results that was assessed (the recommended one)
  double maxRotationResidualDeg = 0.0, maxTranslationResidualMm = 0.0;  // 0: no tolerance
  double testThresholdSigmas = 0.0;       // the statistical flag's level (3σ for the whole set)
  std::vector<SampleAssessment> samples;  // every sample of the session, in session order
  Verdict verdict;
};

struct CalibrationResult {
  // The solve over the used samples. Absent when the solve failed (solveError says why).
  std::optional<handeye::HandEyeReport> report;
  std::string solveError;
  bool degenerate = false;
  // Thresholds the diagnostics used (written beside them).
  double invariantAngleToleranceDeg = 1.0, invariantPitchToleranceM = 0.01;
  double minMotionAngleDeg = 2.0, minAxisSpreadDeg = 2.0;
  std::optional<RefinementResult> refinement;
  std::string refinementError;  // when the refinement was asked for and failed
  // Samples excluded automatically as outliers (handeye/Outliers.h), not in the report.
  struct Outlier {
    std::string id, reason;
  };
  std::vector<Outlier> outliers;
  // Every used sample's test against the others (σ, as SampleAssessment::testSigmas).
  std::vector<handeye::SampleTest> sampleTests;
  double testThresholdMahalanobis2 = 0.0;
  // The usual convention mistakes tried on the used samples as given (ConventionCheck.h); a
  // finding fails the verdict.
  ConventionCheck conventions;
  Assessment assessment;
};

}  // namespace hew::session
