#include "session/Assessment.h"

#include <iomanip>
#include <map>
#include <set>
#include <sstream>

namespace hew::session {

namespace {

std::string fixed(double v, int digits) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(digits) << v;
  return s.str();
}

void judgeUsedSample(SampleAssessment& a, bool inconsistent, const CalibrationSettings& settings) {
  std::string why;
  a.verdict = SampleVerdict::Good;
  if (inconsistent) {
    a.verdict = SampleVerdict::Inconsistent;
    why = "its motions break the screw invariants (eq. 2.22-2.23): robot and camera disagree";
  }
  if (a.rotationResidualDeg && *a.rotationResidualDeg > settings.maxRotationResidualDeg) {
    if (a.verdict == SampleVerdict::Good) a.verdict = SampleVerdict::OverThreshold;
    why += (why.empty() ? "" : "; ") + std::string("rotation residual ") +
           fixed(*a.rotationResidualDeg, 3) + " deg > " + fixed(settings.maxRotationResidualDeg, 3);
  }
  if (a.translationResidualMm && *a.translationResidualMm > settings.maxTranslationResidualMm) {
    if (a.verdict == SampleVerdict::Good) a.verdict = SampleVerdict::OverThreshold;
    why += (why.empty() ? "" : "; ") + std::string("translation residual ") +
           fixed(*a.translationResidualMm, 2) + " mm > " +
           fixed(settings.maxTranslationResidualMm, 2);
  }
  a.reason = why;
}

}  // namespace

Assessment assessSamples(const Session& s, const handeye::HandEyeReport* report,
                         const CalibrationSettings& settings, int method) {
  Assessment out;
  out.maxRotationResidualDeg = settings.maxRotationResidualDeg;
  out.maxTranslationResidualMm = settings.maxTranslationResidualMm;
  const handeye::MethodResult* result = nullptr;
  if (report != nullptr) {
    const int n = static_cast<int>(report->results.size());
    out.method = (method >= 0 && method < n) ? method : report->selected;
    if (out.method >= 0 && report->results[static_cast<size_t>(out.method)].ok)
      result = &report->results[static_cast<size_t>(out.method)];
  }
  std::map<std::string, size_t> reportIndex;
  std::set<std::string> inconsistent;
  if (report != nullptr) {
    for (size_t k = 0; k < report->sampleIds.size(); ++k) reportIndex[report->sampleIds[k]] = k;
    inconsistent.insert(report->diagnostics.inconsistentSamples.begin(),
                        report->diagnostics.inconsistentSamples.end());
  }
  for (const auto& smp : s.samples) {
    SampleAssessment a;
    a.id = smp.id;
    switch (smp.state) {
      case SampleState::Pending:
        a.verdict = SampleVerdict::Pending;
        a.reason = smp.reason.empty() ? "not detected yet" : smp.reason;
        break;
      case SampleState::Rejected:
        a.verdict = SampleVerdict::Rejected;
        a.reason = smp.reason.empty() ? "no usable camera pose" : smp.reason;
        break;
      case SampleState::Excluded:
        a.verdict = SampleVerdict::Excluded;
        a.reason = smp.reason.empty() ? "excluded by the user" : smp.reason;
        break;
      case SampleState::Detected:
        if (!smp.pose) {
          a.verdict = SampleVerdict::Rejected;
          a.reason = "no camera pose for this image";
          break;
        }
        if (result != nullptr) {
          auto it = reportIndex.find(smp.id);
          if (it != reportIndex.end() && it->second < result->spread.rotationDeg.size()) {
            a.rotationResidualDeg = result->spread.rotationDeg[it->second];
            a.translationResidualMm = result->spread.translationM[it->second] * 1000.0;
          }
        }
        judgeUsedSample(a, inconsistent.count(smp.id) != 0, settings);
        break;
    }
    out.samples.push_back(std::move(a));
  }
  return out;
}

void decideVerdict(CalibrationResult& r, size_t usedSamples) {
  Verdict& v = r.assessment.verdict;
  v = Verdict{};
  for (const auto& a : r.assessment.samples) {
    if (a.verdict != SampleVerdict::OverThreshold && a.verdict != SampleVerdict::Inconsistent)
      continue;
    v.flagged.push_back(a.id + ": " + a.reason);
    v.retakes.push_back(a.id);
  }
  if (!r.report) {
    v.exitCode = r.degenerate ? 1 : 2;
    v.text = (r.degenerate ? "degenerate data: " : "cannot solve: ") + r.solveError;
  } else if (r.report->selected < 0) {
    v.exitCode = 1;
    v.text = "no method produced a result";
  } else if (!v.flagged.empty()) {
    v.exitCode = 1;
    v.text = std::to_string(v.flagged.size()) + " sample(s) beyond the thresholds or inconsistent";
  } else {
    v.exitCode = 0;
    v.text = "all " + std::to_string(usedSamples) + " used samples within the thresholds";
  }
  v.passed = v.exitCode == 0;
}

std::vector<MotionInvariantsById> motionInvariantsById(const handeye::HandEyeReport& report) {
  std::vector<MotionInvariantsById> out;
  out.reserve(report.diagnostics.invariants.size());
  for (const auto& m : report.diagnostics.invariants) {
    if (m.from >= report.sampleIds.size() || m.to >= report.sampleIds.size()) continue;
    out.push_back({report.sampleIds[m.from], report.sampleIds[m.to], m});
  }
  return out;
}

}  // namespace hew::session
