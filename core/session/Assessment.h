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

// A fit that no consistent robot and camera poses give (review D6): the recommended result's
// mean spread beyond either limit fails the verdict whatever the per-sample flags say. The
// samples' spread is 0.03° / 0.5 mm, real cells stay below 0.5° / 5 mm; eye-to-hand data
// solved as eye-in-hand gives 24° / 43 mm (projects/sample-eye-to-hand), and the statistical
// flags cannot see it (the noise estimate grows with the misfit).
struct FitLimits {
  double maxMeanRotationSpreadDeg = 2.0;
  double maxMeanTranslationSpreadMm = 50.0;
};

// The verdict of a finished calibration: degenerate or failed solves fail with the solver's
// message (exit 1 for degenerate data or no result, 2 for bad input), a recommended result
// beyond the fit limits fails (exit 1), flagged samples fail (exit 1), otherwise it passes
// (exit 0). Fills result.assessment.verdict.
void decideVerdict(CalibrationResult& result, size_t usedSamples, const FitLimits& limits = {});

// The verdict of a bare solve (`solve`): decideVerdict on the report alone, every sample of
// the report used, default settings (no screening, no tolerance).
Verdict verdictOfReport(const handeye::HandEyeReport& report);

// The invariants of the motions the solver used (report.diagnostics.invariants), by sample id.
struct MotionInvariantsById {
  std::string from, to;
  handeye::MotionInvariants invariants;
};
std::vector<MotionInvariantsById> motionInvariantsById(const handeye::HandEyeReport& report);

}  // namespace hew::session
