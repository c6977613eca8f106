#pragma once
// The calibration of a session as one controller, used by `calibrate`, `report` and the GUI
// alike, so that one session gives one answer whichever front end runs it:
//   prepare  detect the target in images that need it, calibrate the intrinsics when the
//            session has none, estimate camera_from_target per image (core/session pipeline)
//   solve    every selected hand-eye method over the used samples (thesis chapter 2)
//   refine   the image-space refinement of the recommended result, when the session has
//            detections, a target and intrinsics (settings.refine)
//   assess   per-sample verdicts, the pass/fail verdict and the retake list (Assessment.h)
// Each step takes the progress sink and the stop token; a stop returns a Cancelled status
// and leaves the caller's session as it was handed in (the job works on its own copy only
// where it says so).

#include "base/Progress.h"
#include "base/Status.h"
#include "session/CalibrationResult.h"
#include "session/Session.h"
#include "session/SessionPipeline.h"

#include <optional>
#include <string>

namespace hew::jobs {

struct CalibrationOptions {
  session::PipelineOptions pipeline;
  bool prepare = true;  // run the prepare step on samples that need it
  // Overrides the session's settings for this run (not saved unless the caller saves them).
  std::optional<session::CalibrationSettings> settings;

  bool check(std::string* why) const;
};

struct CalibrationOutcome {
  session::PipelineReport pipeline;  // what the prepare step did
  session::CalibrationResult result;
  size_t usedSamples = 0;
};

// Whether any sample still needs detection or a camera pose.
bool needsPreparation(const session::Session& s);

// The prepare step alone, in place on `s` (the GUI runs it when a session is opened).
// `sessionPath` locates the images. Samples are never reordered or dropped.
Status prepareSession(session::Session& s, const std::string& sessionPath,
                      const session::PipelineOptions& options, session::PipelineReport& report,
                      ProgressSink& progress, const StopToken& stop);

// Solve, refine and assess a prepared session with `settings` (the GUI's Solve). Degenerate
// data and failed solves are results (their verdict says why), not errors; errors are bad
// settings and a stop (Cancelled).
Expected<session::CalibrationResult> solveSession(const session::Session& s,
                                                  const session::CalibrationSettings& settings,
                                                  ProgressSink& progress, const StopToken& stop);

// The whole pipeline: prepare in place on `s`, then solveSession. The result is returned,
// not stored in `s` (the caller decides whether to keep it and save).
Expected<CalibrationOutcome> runCalibration(session::Session& s, const std::string& sessionPath,
                                            const CalibrationOptions& options,
                                            ProgressSink& progress, const StopToken& stop);

}  // namespace hew::jobs
