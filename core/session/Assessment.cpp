#include "session/Assessment.h"

#include "base/NumberFormat.h"
#include "session/SessionPipeline.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

namespace hew::session {

namespace {

void judgeUsedSample(SampleAssessment& a, bool inconsistent, double threshold,
                     const CalibrationSettings& settings) {
  std::string why;
  auto add = [&](SampleVerdict v, const std::string& text) {
    if (a.verdict == SampleVerdict::Good) a.verdict = v;
    why += (why.empty() ? "" : "; ") + text;
  };
  a.verdict = SampleVerdict::Good;
  if (inconsistent)
    add(SampleVerdict::Inconsistent,
        "its motions break the screw invariants (eq. 2.22-2.23): robot and camera disagree");
  if (a.testSigmas && threshold > 0.0 && *a.testSigmas > threshold)
    add(SampleVerdict::OverThreshold,
        "the other samples predict its pose " + formatFixed(*a.testSigmas, 1) +
            "σ away (the 3σ level for " + "the set is " + formatFixed(threshold, 1) + "σ)");
  // A tolerance applies to the prediction error, or to the spread when there is none.
  const std::optional<double> rot =
      a.predictedRotationDeg ? a.predictedRotationDeg : a.rotationResidualDeg;
  const std::optional<double> tr =
      a.predictedTranslationMm ? a.predictedTranslationMm : a.translationResidualMm;
  const char* what = a.predictedRotationDeg ? "predicted" : "residual";
  if (settings.maxRotationResidualDeg > 0.0 && rot && *rot > settings.maxRotationResidualDeg)
    add(SampleVerdict::OverThreshold, std::string("rotation ") + what + " " + formatFixed(*rot, 3) +
                                          " deg > " +
                                          formatFixed(settings.maxRotationResidualDeg, 3));
  if (settings.maxTranslationResidualMm > 0.0 && tr && *tr > settings.maxTranslationResidualMm)
    add(SampleVerdict::OverThreshold, std::string("translation ") + what + " " +
                                          formatFixed(*tr, 2) + " mm > " +
                                          formatFixed(settings.maxTranslationResidualMm, 2));
  a.reason = why;
}

// RMS px between the detected corners and the target at the camera pose that the sample's
// robot pose and the estimate from the other samples predict.
std::optional<double> predictedPixels(const Session& s, const Sample& x,
                                      const handeye::SamplePrediction& p) {
  if (!s.camera || !x.detection || !x.detection->found || x.detection->objectPoints.empty() ||
      !p.handEye.allFinite() || p.handEye.matrix().isIdentity(0.0))
    return std::nullopt;
  const geometry::Rigid3 robot =
      s.setup == handeye::Setup::EyeInHand ? x.baseFromGripper : x.baseFromGripper.inverse();
  const geometry::Rigid3 cameraFromTarget = (robot * p.handEye).inverse() * p.world;
  std::vector<Eigen::Vector3d> inCamera;
  for (const auto& q : x.detection->objectPoints) inCamera.push_back(cameraFromTarget * q);
  for (const auto& q : inCamera)
    if (!(q.z() > 1e-6)) return std::nullopt;
  const auto uv = s.camera->intrinsics.project(inCamera);
  double sum = 0.0;
  for (size_t k = 0; k < uv.size(); ++k)
    sum += (Eigen::Vector2d(uv[k].x, uv[k].y) - x.detection->imagePoints[k]).squaredNorm();
  return std::sqrt(sum / static_cast<double>(uv.size()));
}

// Fills the residual, prediction and test of a used sample from the result.
void measures(SampleAssessment& a, const CalibrationResult& r, const handeye::MethodResult* m,
              size_t reportIndex, const std::map<std::string, double>& testSigmas) {
  if (m != nullptr && reportIndex < m->spread.rotationDeg.size()) {
    a.rotationResidualDeg = m->spread.rotationDeg[reportIndex];
    a.translationResidualMm = m->spread.translationM[reportIndex] * 1000.0;
  }
  if (m != nullptr && reportIndex < m->predictions.size()) {
    a.predictedRotationDeg = m->predictions[reportIndex].rotationDeg;
    a.predictedTranslationMm = m->predictions[reportIndex].translationM * 1000.0;
  }
  if (auto t = testSigmas.find(a.id); t != testSigmas.end()) a.testSigmas = t->second;
  // Without a screening, the maximum likelihood's own leave-one-out test.
  if (!a.testSigmas && r.report)
    for (const auto& x : r.report->results)
      if (x.ok && x.method == handeye::Method::MaximumLikelihood &&
          reportIndex < x.predictions.size() && x.predictions[reportIndex].mahalanobis2 >= 0.0)
        a.testSigmas = handeye::sigmasOfChiSquare6(x.predictions[reportIndex].mahalanobis2);
}

}  // namespace

Assessment assessSamples(const Session& s, const CalibrationResult* r,
                         const CalibrationSettings& settings, int method) {
  Assessment out;
  out.maxRotationResidualDeg = settings.maxRotationResidualDeg;
  out.maxTranslationResidualMm = settings.maxTranslationResidualMm;
  const handeye::HandEyeReport* report = r != nullptr && r->report ? &*r->report : nullptr;
  const handeye::MethodResult* result = nullptr;
  if (report != nullptr) {
    const int n = static_cast<int>(report->results.size());
    out.method = (method >= 0 && method < n) ? method : report->selected;
    if (out.method >= 0 && report->results[static_cast<size_t>(out.method)].ok)
      result = &report->results[static_cast<size_t>(out.method)];
  }
  // The 3σ level of the whole set of used samples (screened ones included).
  if (r != nullptr) {
    const size_t used = poseSamples(s).size();
    out.testThresholdSigmas = r->testThresholdMahalanobis2 > 0.0
                                  ? handeye::sigmasOfChiSquare6(r->testThresholdMahalanobis2)
                                  : handeye::sigmasOfChiSquare6(handeye::chiSquare6Quantile(
                                        0.0027 / static_cast<double>(std::max<size_t>(used, 1))));
  }
  std::map<std::string, size_t> reportIndex;
  std::set<std::string> inconsistent;
  std::map<std::string, std::string> outliers;
  if (report != nullptr) {
    for (size_t k = 0; k < report->sampleIds.size(); ++k) reportIndex[report->sampleIds[k]] = k;
    inconsistent.insert(report->diagnostics.inconsistentSamples.begin(),
                        report->diagnostics.inconsistentSamples.end());
  }
  std::map<std::string, double> testSigmas;  // the screening's test of each sample, by id
  if (r != nullptr) {
    for (const auto& o : r->outliers) outliers[o.id] = o.reason;
    for (const auto& t : r->sampleTests) testSigmas[t.id] = t.sigmas;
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
      case SampleState::Detected: {
        if (!smp.pose) {
          a.verdict = SampleVerdict::Rejected;
          a.reason = "no camera pose for this image";
          break;
        }
        if (auto o = outliers.find(smp.id); o != outliers.end()) {
          a.verdict = SampleVerdict::Excluded;
          a.reason =
              "excluded automatically, " + o->second + " (re-take it, or keep it to use it anyway)";
          if (auto t = testSigmas.find(smp.id); t != testSigmas.end()) a.testSigmas = t->second;
          break;
        }
        auto it = reportIndex.find(smp.id);
        if (r != nullptr && it != reportIndex.end()) {
          measures(a, *r, result, it->second, testSigmas);
          if (result != nullptr && it->second < result->predictions.size())
            a.predictedPx = predictedPixels(s, smp, result->predictions[it->second]);
        }
        judgeUsedSample(a, inconsistent.count(smp.id) != 0, out.testThresholdSigmas, settings);
        break;
      }
    }
    out.samples.push_back(std::move(a));
  }
  return out;
}

namespace {

// Why the recommended result is beyond the fit limits, "" when it is not.
std::string beyondFitLimits(const handeye::HandEyeReport& report, const FitLimits& limits) {
  const handeye::MethodResult& m = report.results[static_cast<size_t>(report.selected)];
  if (!m.ok) return "";
  const double rotDeg = m.spread.rotationDegMean, trMm = 1000.0 * m.spread.translationMMean;
  if (rotDeg <= limits.maxMeanRotationSpreadDeg && trMm <= limits.maxMeanTranslationSpreadMm)
    return "";
  return std::string("the recommended result (") + handeye::methodName(m.method) +
         ") does not fit the data: " + handeye::frameNames(report.setup).spreadOf + " spreads by " +
         formatFixed(rotDeg, 2) + "° / " + formatFixed(trMm, 1) +
         " mm on average over the samples, beyond the " +
         formatFixed(limits.maxMeanRotationSpreadDeg, 1) + "° / " +
         formatFixed(limits.maxMeanTranslationSpreadMm, 0) +
         " mm that consistent poses give: check the setup (eye-in-hand or eye-to-hand), the "
         "direction, units and rotation format of the robot poses, and that both files come "
         "from the same session";
}

}  // namespace

void decideVerdict(CalibrationResult& r, size_t usedSamples, const FitLimits& limits) {
  Verdict& v = r.assessment.verdict;
  v = Verdict{};
  for (const auto& a : r.assessment.samples) {
    if (a.verdict != SampleVerdict::OverThreshold && a.verdict != SampleVerdict::Inconsistent)
      continue;
    v.flagged.push_back(a.id + ": " + a.reason);
    v.retakes.push_back(a.id);
  }
  for (const auto& o : r.outliers) {
    v.outliers.push_back(o.id + ": " + o.reason);
    v.retakes.push_back(o.id);
  }
  const std::string excluded = r.outliers.empty()
                                   ? ""
                                   : "; " + std::to_string(r.outliers.size()) +
                                         " outlier sample(s) excluded automatically (re-take them)";
  const std::string convention = r.conventions.better.empty()
                                     ? ""
                                     : "the poses fit far better with " +
                                           r.conventions.better.front().name + " (" +
                                           r.conventions.better.front().fix + ")";
  if (!r.report) {
    v.exitCode = r.degenerate ? 1 : 2;
    v.text = (r.degenerate ? "degenerate data: " : "cannot solve: ") + r.solveError;
    if (!convention.empty()) v.text += "; " + convention;
  } else if (!convention.empty()) {
    v.exitCode = 1;
    v.text = "input conventions: " + convention;
  } else if (r.report->selected < 0) {
    v.exitCode = 1;
    v.text = "no method produced a result";
  } else if (std::string misfit = beyondFitLimits(*r.report, limits); !misfit.empty()) {
    v.exitCode = 1;
    v.text = misfit + excluded;
  } else if (!v.flagged.empty()) {
    v.exitCode = 1;
    v.text = std::to_string(v.flagged.size()) + " sample(s) beyond the thresholds or inconsistent" +
             excluded;
  } else {
    v.exitCode = 0;
    v.text =
        "all " + std::to_string(usedSamples) + " used samples within the thresholds" + excluded;
  }
  v.passed = v.exitCode == 0;
}

Verdict verdictOfReport(const handeye::HandEyeReport& report) {
  Session s;
  s.setup = report.setup;
  for (const auto& id : report.sampleIds) {
    Sample x;
    x.id = id;
    x.state = SampleState::Detected;
    x.pose = SamplePose{};
    s.samples.push_back(std::move(x));
  }
  CalibrationResult r;
  r.report = report;
  r.assessment = assessSamples(s, &r, s.settings);
  decideVerdict(r, report.sampleIds.size());
  return r.assessment.verdict;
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
