#pragma once
// The calibration report a CI keeps after each re-calibration: result.json (the
// `calibrate --json` structure with the verdict) and report.html (verdict, transforms with
// their 1σ, every method, warnings, figures, the sample table). Qt-free: `report`, `--headless`
// and the GUI's Export Report write the same files; figures are rendered by the caller (the
// widgets' EGL renderer) and only linked here.

#include "base/Status.h"
#include "session/CalibrationResult.h"
#include "session/Session.h"

#include <string>
#include <vector>

namespace hew::jobs {

struct ReportContent {
  std::string sessionLabel;          // shown in the report ("projects/sample/session.json")
  std::vector<std::string> figures;  // file names in the report folder, in display order
  std::string generatedBy = "handeye-workbench report";
  // The OpenGL renderer the figures were drawn with, as the caller's renderer names it
  // ("llvmpipe (LLVM 15.0.6, 256 bits) via EGL surfaceless"); empty: no figures drawn.
  std::string glRenderer;
};

// One transform as HTML: the 4×4 matrix, translation in mm, quaternion, axis-angle and
// roll-pitch-yaw (REP-103), with the 1σ when given (the report and the GUI's result panel).
std::string transformHtml(const std::string& name, const geometry::Rigid3& t,
                          const handeye::Uncertainty* sigma);

// The verdict and results as a short terminal text (PASS/FAIL line last).
std::string reportText(const session::Session& s, const session::CalibrationResult& r,
                       size_t usedSamples);

// Writes result.json and report.html atomically into `dir` (created when missing).
Status writeReport(const std::string& dir, const session::Session& s,
                   const session::CalibrationResult& r, const ReportContent& content);

// The HTML alone (a pure function of its inputs, for tests).
std::string reportHtml(const session::Session& s, const session::CalibrationResult& r,
                       const ReportContent& content);

}  // namespace hew::jobs
