#pragma once
// Decisions about a calibrated session, made once for every front end: which samples are
// good, over a threshold or inconsistent, the verdict a CI reads (and its exit code), and the
// samples to take again. `calibrate`, `report`, the GUI's table, colours, guided panel and
// the report all call these.

#include "session/CalibrationResult.h"
#include "session/Session.h"

namespace hew::session {

// Assesses every sample of `s` under result `method` of the result's report (−1: the
// recommended one): residual, prediction error, statistical test (3σ of the estimated noise
// for the whole set) and the settings' tolerances. The result's outliers are Excluded with
// their reason. `result` may be null or without a report (unsolved): used samples are then
// Good with no residual.
Assessment assessSamples(const Session& s, const CalibrationResult* result,
                         const CalibrationSettings& settings, int method = -1);

// The verdict of a finished calibration: degenerate or failed solves fail with the solver's
// message (exit 1 for degenerate data or no result, 2 for bad input), flagged samples fail
// (exit 1), otherwise it passes (exit 0). Fills result.assessment.verdict.
void decideVerdict(CalibrationResult& result, size_t usedSamples);

// The invariants of the motions the solver used (report.diagnostics.invariants), by sample id.
struct MotionInvariantsById {
  std::string from, to;
  handeye::MotionInvariants invariants;
};
std::vector<MotionInvariantsById> motionInvariantsById(const handeye::HandEyeReport& report);

}  // namespace hew::session
