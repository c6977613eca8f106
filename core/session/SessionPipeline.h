#pragma once
// The steps from images to hand-eye samples, on a session in memory: detect the target in
// every sample's image, calibrate the intrinsics from the detections when the session has
// none, estimate camera_from_target per sample, and collect the hand-eye PoseSamples.
// A step never reorders or drops samples: it changes their state and reason.

#include "base/Progress.h"
#include "base/Status.h"
#include "camera/IntrinsicCalibration.h"
#include "camera/TargetPose.h"
#include "handeye/HandEyeTypes.h"
#include "session/Session.h"
#include "targets/DetectOptions.h"

#include <vector>

namespace hew::session {

struct PipelineOptions {
  targets::DetectOptions detect;
  camera::IntrinsicCalibrationOptions intrinsics;
  camera::TargetPoseOptions pose;
  int threads = 0;                    // detection threads (0: all cores)
  bool redetect = false;              // detect again samples that already have a detection
  double maxReprojectionRmsPx = 2.0;  // reject a sample whose target pose reprojects worse
  bool rejectAmbiguous = false;       // reject samples flagged ambiguous (default: keep, warn)
  // Open images outside the session folder (SessionImport.h, containedImage).
  bool allowOutsideImages = false;
  // camera_from_target method: "opencv" (solvePnP, IPPE for planar targets) or a core/pose
  // thesis method ("paraperspective", "paraperspective-refined", "nonlinear", "weak-perspective").
  std::string poseMethod = "opencv";

  bool check(std::string* why) const;
};

struct PipelineReport {
  size_t detected = 0, rejected = 0, excluded = 0, pending = 0;
  bool intrinsicsCalibrated = false;
  double intrinsicsRmsPx = 0.0;
  std::vector<std::string>
      messages;  // one line per notable event ("sample 3: no chessboard found")
};

// Detection of every non-excluded sample with an image (in parallel).
Status detectSession(Session& s, const std::string& sessionPath, const PipelineOptions& o,
                     PipelineReport& report, ProgressSink& progress, const StopToken& stop);
// Calibrates the intrinsics from the detections when s.camera is empty.
Status ensureIntrinsics(Session& s, const PipelineOptions& o, PipelineReport& report);
// camera_from_target for every detected sample (given poses are kept).
Status estimatePoses(Session& s, const PipelineOptions& o, PipelineReport& report);
// New intrinsics for `s` (loaded, calibrated): the estimated target poses were computed with
// the old ones, so they are estimated again, and samples the pose step had rejected are judged
// again. Given poses are kept. The caller drops any result computed with the old intrinsics.
Status applyIntrinsics(Session& s, CameraInfo camera, const PipelineOptions& o,
                       PipelineReport& report);
// Detected samples with a pose, in session order.
std::vector<handeye::PoseSample> poseSamples(const Session& s);
void countStates(const Session& s, PipelineReport& report);

}  // namespace hew::session
