#include "jobs/Report.h"

#include "base/JsonRead.h"
#include "geometry/Rotation.h"
#include "geometry/Units.h"
#include "session/PoseCsv.h"
#include "session/ResultJson.h"

#include <chrono>
#include <ctime>
#include <filesystem>
#include <iomanip>
#include <sstream>

namespace hew::jobs {

namespace {

using geometry::kDegPerRad;

std::string esc(const std::string& s) {
  std::string out;
  out.reserve(s.size());
  for (char c : s) {
    switch (c) {
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '&':
        out += "&amp;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&#39;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string num(double v, int digits) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(digits) << v;
  return s.str();
}

}  // namespace

// The metrics of the thesis' Tab. 2.1–2.3 (handeye::ThesisResiduals), to set a result beside
// the thesis' real-data tables.
std::string thesisResidualsHtml(const handeye::HandEyeReport& report) {
  std::string h =
      "<h3>Thesis residuals (Tab. 2.1–2.3)</h3><p>Over the " +
      std::to_string(report.diagnostics.motionCount) + " motions (" +
      esc(report.diagnostics.motionSet) +
      ") the solver used.</p><table><tr><th>method</th><th>Σ‖R<sub>A</sub>R<sub>X</sub> − "
      "R<sub>X</sub>R<sub>B</sub>‖²</th><th>Σ‖(R<sub>A</sub> − I)t<sub>X</sub> − "
      "R<sub>X</sub>t<sub>B</sub> + t<sub>A</sub>‖² / Σ‖R<sub>X</sub>t<sub>B</sub> − "
      "t<sub>A</sub>‖²</th></tr>";
  for (const auto& m : report.results) {
    if (!m.ok || !m.motionResiduals.thesis.available) continue;
    h += std::string("<tr><td>") + handeye::methodName(m.method) + "</td><td>" +
         num(m.motionResiduals.thesis.rotationSumSq, 6) + "</td><td>" +
         num(m.motionResiduals.thesis.translationRelative, 6) + "</td></tr>";
  }
  return h + "</table>";
}

std::string transformHtml(const std::string& name, const geometry::Rigid3& t,
                          const handeye::Uncertainty* sigma) {
  const Eigen::Matrix4d m = t.matrix();
  std::string h = "<h3>" + esc(name) + "</h3><pre>";
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) {
      std::ostringstream cell;
      cell << std::setw(12) << std::fixed << std::setprecision(c == 3 && r < 3 ? 6 : 7) << m(r, c);
      h += cell.str();
    }
    h += "\n";
  }
  h += "</pre><table>";
  const Eigen::Vector3d tr = t.translation() * 1000.0;
  const Eigen::Vector4d q = t.quaternionXyzw();
  const auto aa = geometry::axisAngleFromRotation(t.rotation());
  const auto rpy = geometry::rollPitchYawFromRotation(t.rotation());
  const bool hasSigma = sigma != nullptr && sigma->available;
  h += "<tr><td>translation</td><td><tt>" + num(tr.x(), 3) + ", " + num(tr.y(), 3) + ", " +
       num(tr.z(), 3) + " mm" +
       (hasSigma ? " ± " + num(sigma->translationM * 1000.0, 3) + " mm (1σ)" : "") +
       "</tt></td></tr>";
  h += "<tr><td>quaternion x y z w</td><td><tt>" + num(q(0), 7) + ", " + num(q(1), 7) + ", " +
       num(q(2), 7) + ", " + num(q(3), 7) + "</tt></td></tr>";
  h += "<tr><td>axis-angle</td><td><tt>(" + num(aa.axis.x(), 5) + ", " + num(aa.axis.y(), 5) +
       ", " + num(aa.axis.z(), 5) + ") " + num(aa.angle * kDegPerRad, 4) + "°" +
       (hasSigma ? " ± " + num(sigma->rotationDeg, 4) + "° (1σ)" : "") + "</tt></td></tr>";
  h += "<tr><td>roll x, pitch y, yaw z</td><td><tt>" + num(rpy.roll * kDegPerRad, 4) + "°, " +
       num(rpy.pitch * kDegPerRad, 4) + "°, " + num(rpy.yaw * kDegPerRad, 4) +
       "°</tt></td></tr></table>";
  return h;
}

namespace {

std::string utcNow() {
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm tm{};
  gmtime_r(&now, &tm);
  std::ostringstream s;
  s << std::put_time(&tm, "%Y-%m-%dT%H:%M:%SZ");
  return s.str();
}

const char* verdictColour(session::SampleVerdict v) {
  switch (v) {
    case session::SampleVerdict::Good:
      return "#2ea84d";
    case session::SampleVerdict::OverThreshold:
      return "#f58f14";
    case session::SampleVerdict::Inconsistent:
      return "#db1f24";
    case session::SampleVerdict::Excluded:
      return "#9e9e9e";
    case session::SampleVerdict::Rejected:
      return "#5c4d6b";
    case session::SampleVerdict::Pending:
      return "#737387";
  }
  return "#000";
}

}  // namespace

std::string reportText(const session::Session& s, const session::CalibrationResult& r,
                       size_t usedSamples) {
  std::ostringstream out;
  out << s.samples.size() << " samples, " << usedSamples << " used\n";
  if (r.report) out << session::handEyeReportToText(*r.report);
  if (r.refinement)
    out << "reprojection refinement over " << r.refinement->sampleCount << " images: RMS "
        << r.refinement->rmsBeforePx << " -> " << r.refinement->rmsAfterPx << " px\n";
  for (const auto& f : r.assessment.verdict.flagged) out << "  flagged " << f << "\n";
  for (const auto& o : r.assessment.verdict.outliers)
    out << "  excluded automatically " << o << "\n";
  if (!r.conventions.message.empty()) out << "convention check: " << r.conventions.message << "\n";
  return out.str();
}

std::string reportHtml(const session::Session& s, const session::CalibrationResult& r,
                       const ReportContent& c) {
  const session::Verdict& v = r.assessment.verdict;
  const handeye::FrameNames names = handeye::frameNames(s.setup);
  std::string h =
      "<!DOCTYPE html><html><head><meta charset='utf-8'><title>Hand-eye calibration "
      "report</title><style>"
      "body{font-family:sans-serif;max-width:1300px;margin:auto;padding:1em;color:#222}"
      "table{border-collapse:collapse}td,th{border:1px solid #ccc;padding:3px 8px;text-align:left}"
      ".pass{background:#e3f6e6;border:2px solid #2ea84d;padding:8px}"
      ".fail{background:#fde6e6;border:2px solid #d02030;padding:8px}"
      "img{max-width:100%;border:1px solid "
      "#ccc}pre{background:#f6f6f6;padding:6px}</style></head><body>"
      "<h1>Hand-eye calibration report</h1>";
  size_t used = 0;
  for (const auto& a : r.assessment.samples)
    used += a.verdict == session::SampleVerdict::Good ||
            a.verdict == session::SampleVerdict::OverThreshold ||
            a.verdict == session::SampleVerdict::Inconsistent;
  h += "<p>Session <code>" + esc(c.sessionLabel) + "</code>, " + std::to_string(s.samples.size()) +
       " samples (" + std::to_string(used) + " used), setup " + handeye::setupName(s.setup) +
       ". Generated " + utcNow() + " by " + esc(c.generatedBy) + ".</p>";
  std::string thresholds = "a sample is flagged beyond " +
                           num(r.assessment.testThresholdSigmas, 1) +
                           "σ of the estimated noise (3σ for the whole set)";
  if (r.assessment.maxRotationResidualDeg > 0.0)
    thresholds += ", or predicted more than " + num(r.assessment.maxRotationResidualDeg, 3) + "°";
  if (r.assessment.maxTranslationResidualMm > 0.0)
    thresholds +=
        ", or predicted more than " + num(r.assessment.maxTranslationResidualMm, 3) + " mm";
  h += std::string("<p class='") + (v.passed ? "pass" : "fail") + "'><b>" +
       (v.passed ? "PASS" : "FAIL") + "</b> " + esc(v.text) + " (" + esc(thresholds) + ")</p>";
  if (r.report && !r.report->noise.text.empty())
    h += "<p>Noise estimated from the data: " + esc(r.report->noise.text) + ".</p>";
  if (!r.conventions.message.empty())
    h += "<h2>Input conventions</h2><p class='fail'>" + esc(r.conventions.message) + "</p>";
  if (!v.outliers.empty()) {
    h += "<h2>Excluded automatically</h2><ul>";
    for (const auto& o : v.outliers) h += "<li>" + esc(o) + "</li>";
    h += "</ul><p>Re-take these samples, or keep them (GUI: Keep sample) to use them anyway.</p>";
  }
  if (r.report && r.report->selected >= 0) {
    const auto& best = r.report->results[static_cast<size_t>(r.report->selected)];
    h += transformHtml(
        std::string(names.handEye) + " (" + handeye::methodName(best.method) + ", recommended)",
        best.handEye, &best.uncertainty);
    h += transformHtml(names.world, best.world, nullptr);
    h += "<h2>Methods</h2><p>Recommended: the method whose estimate from the other samples "
         "predicts each sample best (leave-one-out).</p><table><tr><th>method</th><th>status</th>"
         "<th>predicted (°, mean)</th><th>predicted (mm, mean)</th><th>spread RMS (°)</th>"
         "<th>spread RMS (mm)</th><th>1σ rotation (°)</th><th>1σ translation "
         "(mm)</th><th>time (ms)</th></tr>";
    for (size_t i = 0; i < r.report->results.size(); ++i) {
      const auto& m = r.report->results[i];
      h += std::string("<tr><td>") + handeye::methodName(m.method) +
           (static_cast<int>(i) == r.report->selected ? " (recommended)" : "") + "</td><td>" +
           (m.ok ? "ok" : esc(m.error)) + "</td><td>" +
           (m.prediction.available ? num(m.prediction.rotationDegMean, 4) : "–") + "</td><td>" +
           (m.prediction.available ? num(m.prediction.translationMMean * 1000.0, 3) : "–") +
           "</td><td>" + num(m.spread.rotationDegRms, 4) + "</td><td>" +
           num(m.spread.translationMRms * 1000.0, 3) + "</td><td>" +
           (m.uncertainty.available ? num(m.uncertainty.rotationDeg, 4) : "–") + "</td><td>" +
           (m.uncertainty.available ? num(m.uncertainty.translationM * 1000.0, 3) : "–") +
           "</td><td>" + num(m.timeUs / 1000.0, 2) + "</td></tr>";
    }
    h += "</table>";
    h += thesisResidualsHtml(*r.report);
    for (const auto& w : r.report->diagnostics.warnings) h += "<p>⚠ " + esc(w) + "</p>";
  } else if (!r.solveError.empty()) {
    h += "<p><b>" +
         std::string(r.degenerate ? "The samples cannot determine the calibration"
                                  : "The solve failed") +
         ":</b> " + esc(r.solveError) + "</p>";
  }
  if (r.refinement) {
    h += "<h2>Image-space refinement</h2><p>Reprojection RMS " + num(r.refinement->rmsBeforePx, 3) +
         " → " + num(r.refinement->rmsAfterPx, 3) + " px over " +
         std::to_string(r.refinement->sampleCount) + " images (" +
         std::to_string(r.refinement->pointCount) + " points).</p>";
    h += transformHtml(std::string(names.handEye) + " (refined in image space)",
                       r.refinement->handEye, nullptr);
  } else if (!r.refinementError.empty()) {
    h += "<p>Image-space refinement: " + esc(r.refinementError) + "</p>";
  }
  if (!c.glRenderer.empty())
    h += "<p class='renderer'>Figures drawn by the GL renderer: " + esc(c.glRenderer) + ".</p>";
  for (const auto& f : c.figures)
    h += "<h2>" + esc(f) + "</h2><img src='" + esc(f) + "' alt='" + esc(f) + "'>";
  h += "<h2>Samples</h2><table><tr><th>sample</th><th>state</th><th>residual (°)</th>"
       "<th>residual (mm)</th><th>predicted (°)</th><th>predicted (mm)</th><th>predicted (px)</th>"
       "<th>test (σ)</th>"
       "<th>why</th></tr>";
  auto opt = [](const std::optional<double>& v, int digits) {
    return v ? num(*v, digits) : std::string("–");
  };
  for (const auto& a : r.assessment.samples)
    h += "<tr><td>" + esc(a.id) + "</td><td style='color:" + verdictColour(a.verdict) + "'><b>" +
         session::sampleVerdictName(a.verdict) + "</b></td><td>" + opt(a.rotationResidualDeg, 3) +
         "</td><td>" + opt(a.translationResidualMm, 2) + "</td><td>" +
         opt(a.predictedRotationDeg, 3) + "</td><td>" + opt(a.predictedTranslationMm, 2) +
         "</td><td>" + opt(a.predictedPx, 2) + "</td><td>" + opt(a.testSigmas, 1) + "</td><td>" +
         esc(a.reason) + "</td></tr>";
  h += "</table></body></html>\n";
  return h;
}

Status writeReport(const std::string& dir, const session::Session& s,
                   const session::CalibrationResult& r, const ReportContent& content) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec || !std::filesystem::is_directory(dir))
    return Status::ioError("cannot create the report folder " + dir +
                           (ec ? ": " + ec.message() : std::string()) +
                           ": choose a writable folder");
  nlohmann::json j = session::calibrationResultToJson(r, s);
  j["session"] = content.sessionLabel;
  j["passed"] = r.assessment.verdict.passed;
  j["figures"] = content.figures;
  if (!content.glRenderer.empty()) j["gl_renderer"] = content.glRenderer;
  const std::filesystem::path d(dir);
  if (Status st = checkJsonFinite(j, (d / "result.json").string()); !st) return st;
  if (Status st = session::writeFileAtomically((d / "result.json").string(), j.dump(2) + "\n"); !st)
    return st;
  return session::writeFileAtomically((d / "report.html").string(), reportHtml(s, r, content));
}

}  // namespace hew::jobs
