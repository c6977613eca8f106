#pragma once
// Intrinsic calibration from images as one controller, used by `intrinsics` (a folder or a
// session) and the GUI's intrinsics panel (a session's images, in a worker): detect the target
// in every image (in parallel), keep the images of the most common size, calibrate with
// camera/IntrinsicCalibration (per-image RMS, outlier images). Progress: detection to 80 %.

#include "base/Progress.h"
#include "base/Status.h"
#include "camera/IntrinsicCalibration.h"
#include "session/Session.h"
#include "targets/DetectOptions.h"
#include "targets/TargetDetection.h"
#include "targets/TargetSpec.h"

#include <string>
#include <vector>

namespace hew::jobs {

struct ImageIntrinsicsOptions {
  camera::IntrinsicCalibrationOptions calibration;
  targets::DetectOptions detect;
  int threads = 0;  // detection threads (0: all cores)

  bool check(std::string* why) const;
};

struct ImageIntrinsicsOutcome {
  camera::IntrinsicCalibrationResult result;         // result.views index into paths
  std::vector<std::string> paths;                    // every image tried, in the order given
  std::vector<targets::TargetDetection> detections;  // one per path
  // One line per image the target was not found in, and one when the sizes differ.
  std::vector<std::string> warnings;
};

// Degenerate when the target is found in no image or the views do not determine the
// intrinsics (the message says what to do); Cancelled on a stop.
Expected<ImageIntrinsicsOutcome> calibrateIntrinsicsFromImages(
    const std::vector<std::string>& paths, const targets::TargetSpec& target,
    const ImageIntrinsicsOptions& options, ProgressSink& progress, const StopToken& stop);

// The images of a session's samples that are not excluded, in session order, each with its
// sample id; an image outside the session's folder is left out (listed in `refused`) unless
// `allowOutside` or the session allows it (session/SessionImport.h, containedImage).
struct SessionImages {
  std::vector<std::string> paths, sampleIds, refused;
};
SessionImages sessionImages(const session::Session& s, const std::string& sessionPath,
                            bool allowOutside);

}  // namespace hew::jobs
