// Reading back the result JSON (ResultJson.h) and the whole calibration result of a session.
#include "base/JsonRead.h"
#include "session/ResultJson.h"
#include "session/SessionJson.h"

#include <cmath>
#include <map>

namespace hew::session {

using nlohmann::json;

namespace {

// Kept as written: a non-finite number makes the save refuse the file (checkJsonFinite in
// saveSession), it is never stored as 0.
double finite(double v) { return v; }

// Numbers of an optional array field; empty when absent.
std::vector<double> numbers(const json& j, const char* key) {
  std::vector<double> out;
  if (!j.contains(key)) return out;
  const json& a = j.at(key);
  if (!a.is_array())
    throw json::type_error::create(302, std::string(key) + " must be an array of numbers", &a);
  out.reserve(a.size());
  for (const auto& v : a) out.push_back(v.is_number() ? v.get<double>() : 0.0);
  return out;
}

handeye::SpreadResiduals spreadFromJson(const json& j) {
  handeye::SpreadResiduals s;
  s.rotationDegMean = j.value("rotation_deg_mean", 0.0);
  s.rotationDegRms = j.value("rotation_deg_rms", 0.0);
  s.rotationDegMax = j.value("rotation_deg_max", 0.0);
  s.translationMMean = j.value("translation_m_mean", 0.0);
  s.translationMRms = j.value("translation_m_rms", 0.0);
  s.translationMMax = j.value("translation_m_max", 0.0);
  s.rotationDeg = numbers(j, "per_sample_rotation_deg");
  s.translationM = numbers(j, "per_sample_translation_m");
  return s;
}

handeye::Uncertainty uncertaintyFromJson(const json& j) {
  handeye::Uncertainty u;
  u.available = j.value("available", false);
  u.note = j.value("note", std::string());
  if (!u.available) return u;
  u.rotationDeg = j.value("rotation_deg_1sigma", 0.0);
  u.translationM = j.value("translation_m_1sigma", 0.0);
  const auto cov = numbers(j, "covariance_rad_m_row_major");
  if (cov.size() == 36)
    for (int a = 0; a < 6; ++a)
      for (int b = 0; b < 6; ++b)
        u.covariance(a, b) = cov[static_cast<size_t>(a) * 6 + static_cast<size_t>(b)];
  return u;
}

json verdictToJson(const Verdict& v) {
  return {{"passed", v.passed},   {"exit_code", v.exitCode}, {"text", v.text},
          {"flagged", v.flagged}, {"retakes", v.retakes},    {"outliers", v.outliers}};
}

Verdict verdictFromJson(const json& j) {
  Verdict v;
  v.passed = j.value("passed", false);
  v.exitCode = jsonInt(j, "exit_code", 0, 255, 1);
  v.text = j.value("text", std::string());
  v.flagged = j.value("flagged", std::vector<std::string>{});
  v.retakes = j.value("retakes", std::vector<std::string>{});
  v.outliers = j.value("outliers", std::vector<std::string>{});
  return v;
}

void predictionFromJson(const json& j, handeye::MethodResult& r) {
  r.prediction.available = j.value("available", false);
  r.prediction.scheme = j.value("scheme", std::string());
  if (!r.prediction.available) return;
  r.prediction.rotationDegMean = j.value("rotation_deg_mean", 0.0);
  r.prediction.rotationDegRms = j.value("rotation_deg_rms", 0.0);
  r.prediction.translationMMean = j.value("translation_m_mean", 0.0);
  r.prediction.translationMRms = j.value("translation_m_rms", 0.0);
  const auto rot = numbers(j, "per_sample_rotation_deg");
  const auto tr = numbers(j, "per_sample_translation_m");
  const auto m2 = numbers(j, "per_sample_mahalanobis2");
  for (size_t k = 0; k < rot.size() && k < tr.size(); ++k)
    r.predictions.push_back({rot[k], tr[k], k < m2.size() ? m2[k] : -1.0, {}, {}});
}

handeye::NoiseEstimate noiseFromJson(const json& j) {
  handeye::NoiseEstimate n;
  n.text = j.value("text", std::string());
  n.available = j.value("estimated", false);
  n.tied = j.value("tied", false);
  n.robotRotationDeg = j.value("robot_rotation_deg", 0.0);
  n.robotTranslationM = j.value("robot_translation_m", 0.0);
  n.cameraRotationDeg = j.value("camera_rotation_deg", 0.0);
  n.cameraTranslationM = j.value("camera_translation_m", 0.0);
  n.cornerSigmaPx = j.value("corner_px", 0.0);
  return n;
}

}  // namespace

Expected<handeye::HandEyeReport> handEyeReportFromJson(const json& j,
                                                       handeye::HandEyeOptions* options) {
  using namespace handeye;
  try {
    HandEyeReport report;
    if (!parseSetup(j.at("setup").get<std::string>(), &report.setup))
      return Status::invalidInput("result: setup must be eye-in-hand or eye-to-hand");
    report.sampleIds = j.value("sample_ids", std::vector<std::string>{});
    const FrameNames names = frameNames(report.setup);
    const std::string selected = j.value("selected_method", json()).is_string()
                                     ? j["selected_method"].get<std::string>()
                                     : "";
    for (const auto& e : j.value("results", json::array())) {
      MethodResult r;
      r.setup = report.setup;
      if (!parseMethod(e.at("method").get<std::string>(), &r.method))
        return Status::invalidInput("result: unknown method '" + e.at("method").get<std::string>() +
                                    "'");
      r.ok = e.value("ok", false);
      r.error = e.value("error", std::string());
      r.timeUs = e.value("time_us", 0.0);
      if (r.ok) {
        const json& t = e.at("transforms");
        auto he = rigidFromJson16(t.at(names.handEye), std::string("result ") + names.handEye);
        if (!he) return he.status();
        auto w = rigidFromJson16(t.at(names.world), std::string("result ") + names.world);
        if (!w) return w.status();
        r.handEye = *he;
        r.world = *w;
        r.spread = spreadFromJson(e.value("residuals", json::object()));
        const json m = e.value("residuals_motion", json::object());
        r.motionResiduals.rotationDegMean = m.value("rotation_deg_mean", 0.0);
        r.motionResiduals.translationMMean = m.value("translation_m_mean", 0.0);
        r.motionResiduals.rotationDeg = numbers(m, "per_motion_rotation_deg");
        r.motionResiduals.translationM = numbers(m, "per_motion_translation_m");
        const json thesis = e.value("residuals_thesis", json());
        if (thesis.is_object()) {
          r.motionResiduals.thesis.available = true;
          r.motionResiduals.thesis.rotationSumSq = thesis.value("rotation_sum_sq", 0.0);
          r.motionResiduals.thesis.translationRelative = thesis.value("translation_relative", 0.0);
        }
        r.uncertainty = uncertaintyFromJson(e.value("uncertainty", json::object()));
        predictionFromJson(e.value("prediction", json::object()), r);
        r.iterations = jsonInt(e, "iterations", 0, 1000000000, 0);
      }
      if (r.ok && selected == methodName(r.method))
        report.selected = static_cast<int>(report.results.size());
      report.results.push_back(std::move(r));
    }
    if (j.contains("noise")) report.noise = noiseFromJson(j["noise"]);
    const json d = j.value("diagnostics", json::object());
    Diagnostics& g = report.diagnostics;
    g.sampleCount = d.value("sample_count", report.sampleIds.size());
    g.motionCount = static_cast<size_t>(jsonInt(d, "motion_count", 0, 2000000000, 0));
    g.motionSet = j.value("motion_set", std::string());
    g.minMotionAngleDeg = d.value("motion_angle_deg_min", 0.0);
    g.medianMotionAngleDeg = d.value("motion_angle_deg_median", 0.0);
    g.maxMotionAngleDeg = d.value("motion_angle_deg_max", 0.0);
    const auto sv = numbers(d, "axis_singular_values");
    if (sv.size() == 3) g.axisSingularValues = Eigen::Vector3d(sv[0], sv[1], sv[2]);
    g.largestAxisSpreadDeg = d.value("axis_spread_deg", 0.0);
    g.nearPiMotions = d.value("near_pi_motions", false);
    g.inconsistentSamples = d.value("inconsistent_samples", std::vector<std::string>{});
    g.warnings = d.value("warnings", std::vector<std::string>{});
    std::map<std::string, size_t> index;
    for (size_t k = 0; k < report.sampleIds.size(); ++k) index[report.sampleIds[k]] = k;
    for (const auto& m : d.value("screw_invariants", json::array())) {
      MotionInvariants inv;
      auto from = index.find(m.at("from").get<std::string>());
      auto to = index.find(m.at("to").get<std::string>());
      if (from == index.end() || to == index.end())
        return Status::invalidInput(
            "result: a screw invariant names a sample that is not in sample_ids");
      inv.from = from->second;
      inv.to = to->second;
      inv.angleCameraDeg = m.value("angle_camera_deg", 0.0);
      inv.angleGripperDeg = m.value("angle_gripper_deg", 0.0);
      inv.pitchCameraM = m.value("pitch_camera_m", 0.0);
      inv.pitchGripperM = m.value("pitch_gripper_m", 0.0);
      inv.angleMismatchDeg = m.value("angle_mismatch_deg", 0.0);
      inv.pitchMismatchM = m.value("pitch_mismatch_m", 0.0);
      inv.inconsistent = m.value("inconsistent", false);
      g.invariants.push_back(inv);
    }
    if (options != nullptr) {
      const json t = d.value("thresholds", json::object());
      options->setup = report.setup;
      options->invariantAngleToleranceDeg =
          t.value("invariant_angle_deg", options->invariantAngleToleranceDeg);
      options->invariantPitchToleranceM =
          t.value("invariant_pitch_m", options->invariantPitchToleranceM);
      options->minMotionAngleDeg = t.value("min_motion_angle_deg", options->minMotionAngleDeg);
      options->minAxisSpreadDeg = t.value("min_axis_spread_deg", options->minAxisSpreadDeg);
    }
    return report;
  } catch (const json::exception& e) {
    return Status::invalidInput("result: malformed hand-eye report: " + jsonErrorText(e));
  }
}

json refinementToJson(const RefinementResult& r, handeye::Setup setup) {
  const handeye::FrameNames names = handeye::frameNames(setup);
  json j = {{"ok", true},
            {"method", "reprojection (Ceres, all images jointly)"},
            {"refined_intrinsics", r.refinedIntrinsics},
            {"reprojection_px_rms_before", finite(r.rmsBeforePx)},
            {"reprojection_px_rms_after", finite(r.rmsAfterPx)},
            {"per_sample_reprojection_px_rms", r.perSampleRmsPx},
            {"iterations", r.iterations},
            {"samples", r.sampleCount},
            {"points", r.pointCount}};
  j["transforms"] = {{names.handEye, rigidToJson(r.handEye)}, {names.world, rigidToJson(r.world)}};
  j["details"] = {{names.handEye, rigidDetailsToJson(r.handEye)},
                  {names.world, rigidDetailsToJson(r.world)}};
  j["residuals"] = {{"of", names.spreadOf},
                    {"rotation_deg_mean", finite(r.spread.rotationDegMean)},
                    {"rotation_deg_rms", finite(r.spread.rotationDegRms)},
                    {"rotation_deg_max", finite(r.spread.rotationDegMax)},
                    {"translation_m_mean", finite(r.spread.translationMMean)},
                    {"translation_m_rms", finite(r.spread.translationMRms)},
                    {"translation_m_max", finite(r.spread.translationMMax)},
                    {"per_sample_rotation_deg", r.spread.rotationDeg},
                    {"per_sample_translation_m", r.spread.translationM}};
  if (r.refinedIntrinsics) j["camera"] = intrinsicsToJson(r.intrinsics);
  return j;
}

Expected<RefinementResult> refinementFromJson(const json& j, handeye::Setup setup) {
  const handeye::FrameNames names = handeye::frameNames(setup);
  try {
    RefinementResult r;
    const json& t = j.at("transforms");
    auto he = rigidFromJson16(t.at(names.handEye), std::string("refinement ") + names.handEye);
    if (!he) return he.status();
    auto w = rigidFromJson16(t.at(names.world), std::string("refinement ") + names.world);
    if (!w) return w.status();
    r.handEye = *he;
    r.world = *w;
    r.refinedIntrinsics = j.value("refined_intrinsics", false);
    r.rmsBeforePx = j.value("reprojection_px_rms_before", 0.0);
    r.rmsAfterPx = j.value("reprojection_px_rms_after", 0.0);
    r.perSampleRmsPx = numbers(j, "per_sample_reprojection_px_rms");
    r.iterations = jsonInt(j, "iterations", 0, 1000000000, 0);
    r.sampleCount = static_cast<size_t>(jsonInt(j, "samples", 0, 2000000000, 0));
    r.pointCount = static_cast<size_t>(jsonInt(j, "points", 0, 2000000000, 0));
    r.spread = spreadFromJson(j.value("residuals", json::object()));
    if (r.refinedIntrinsics && j.contains("camera")) {
      auto c = intrinsicsFromJson(j["camera"]);
      if (!c) return c.status();
      r.intrinsics = *c;
    }
    return r;
  } catch (const json::exception& e) {
    return Status::invalidInput("result: malformed refinement: " + jsonErrorText(e));
  }
}

json calibrationResultToJson(const CalibrationResult& r, const Session& s) {
  handeye::HandEyeOptions options;
  options.setup = s.setup;
  options.invariantAngleToleranceDeg = r.invariantAngleToleranceDeg;
  options.invariantPitchToleranceM = r.invariantPitchToleranceM;
  options.minMotionAngleDeg = r.minMotionAngleDeg;
  options.minAxisSpreadDeg = r.minAxisSpreadDeg;
  json j;
  if (r.report) {
    j = handEyeReportToJson(*r.report, options);
  } else {
    j["setup"] = handeye::setupName(s.setup);
    j["results"] = json::array();
    j["selected_method"] = nullptr;
    j["solve_error"] = r.solveError;
    j["degenerate"] = r.degenerate;
  }
  j["problem"] = "hand-eye";
  if (s.target) j["target"] = targetToJson(*s.target);
  if (s.camera) {
    j["camera"] = intrinsicsToJson(s.camera->intrinsics);
    j["camera"]["source"] = s.camera->source;
  }
  std::map<std::string, const SampleAssessment*> byId;
  for (const auto& a : r.assessment.samples) byId[a.id] = &a;
  json per = json::array();
  for (const auto& x : s.samples) {
    json e = {{"id", x.id}, {"state", sampleStateName(x.state)}};
    if (!x.reason.empty()) e["reason"] = x.reason;
    if (x.pose) {
      e["reprojection_px_rms"] = finite(x.pose->reprojectionRmsPx);
      e["ambiguous"] = x.pose->ambiguous;
      if (!x.pose->method.empty()) e["pose_method"] = x.pose->method;
      if (!x.pose->fallback.empty()) e["pose_fallback"] = x.pose->fallback;
    }
    if (auto it = byId.find(x.id); it != byId.end()) {
      const SampleAssessment& a = *it->second;
      e["verdict"] = sampleVerdictName(a.verdict);
      if (!a.reason.empty()) e["verdict_reason"] = a.reason;
      if (a.rotationResidualDeg) e["rotation_residual_deg"] = finite(*a.rotationResidualDeg);
      if (a.translationResidualMm) e["translation_residual_mm"] = finite(*a.translationResidualMm);
      if (a.predictedRotationDeg) e["predicted_rotation_deg"] = finite(*a.predictedRotationDeg);
      if (a.predictedTranslationMm)
        e["predicted_translation_mm"] = finite(*a.predictedTranslationMm);
      if (a.testSigmas) e["test_sigmas"] = finite(*a.testSigmas);
      if (a.predictedPx) e["predicted_px"] = finite(*a.predictedPx);
    }
    per.push_back(e);
  }
  j["samples"] = per;
  if (r.refinement)
    j["refinement"] = refinementToJson(*r.refinement, s.setup);
  else if (!r.refinementError.empty())
    j["refinement"] = {{"ok", false}, {"error", r.refinementError}};
  j["assessment"] = {{"method_index", r.assessment.method},
                     {"max_rotation_residual_deg", r.assessment.maxRotationResidualDeg},
                     {"max_translation_residual_mm", r.assessment.maxTranslationResidualMm},
                     {"test_threshold_sigmas", finite(r.assessment.testThresholdSigmas)}};
  json outliers = json::array();
  for (const auto& o : r.outliers) outliers.push_back({{"id", o.id}, {"reason", o.reason}});
  j["outliers"] = outliers;
  json tests = json::array();
  for (const auto& t : r.sampleTests)
    tests.push_back({{"id", t.id},
                     {"mahalanobis2", finite(t.mahalanobis2)},
                     {"sigmas", finite(t.sigmas)},
                     {"rotation_deg", finite(t.rotationDeg)},
                     {"translation_m", finite(t.translationM)},
                     {"outlier", t.outlier},
                     {"breaks_invariants", t.breaksInvariants}});
  j["sample_tests"] = tests;
  j["test_threshold_mahalanobis2"] = finite(r.testThresholdMahalanobis2);
  j["convention_check"] = conventionCheckToJson(r.conventions);
  j["verdict"] = verdictToJson(r.assessment.verdict);
  return j;
}

Expected<CalibrationResult> calibrationResultFromJson(const json& j, handeye::Setup setup) {
  if (!j.is_object()) return Status::invalidInput("result: expected a JSON object");
  try {
    CalibrationResult r;
    if (j.contains("solve_error")) {
      r.solveError = j["solve_error"].get<std::string>();
      r.degenerate = j.value("degenerate", false);
    } else {
      handeye::HandEyeOptions options;
      auto report = handEyeReportFromJson(j, &options);
      if (!report) return report.status();
      if (report->setup != setup)
        return Status::invalidInput("result: its setup differs from the session's");
      r.report = std::move(*report);
      r.invariantAngleToleranceDeg = options.invariantAngleToleranceDeg;
      r.invariantPitchToleranceM = options.invariantPitchToleranceM;
      r.minMotionAngleDeg = options.minMotionAngleDeg;
      r.minAxisSpreadDeg = options.minAxisSpreadDeg;
    }
    if (j.contains("refinement")) {
      const json& f = j["refinement"];
      if (f.value("ok", false)) {
        auto ref = refinementFromJson(f, setup);
        if (!ref) return ref.status();
        r.refinement = std::move(*ref);
      } else {
        r.refinementError = f.value("error", std::string("refinement failed"));
      }
    }
    const json a = j.value("assessment", json::object());
    r.assessment.method = a.value("method_index", r.report ? r.report->selected : -1);
    r.assessment.maxRotationResidualDeg = a.value("max_rotation_residual_deg", 0.0);
    r.assessment.maxTranslationResidualMm = a.value("max_translation_residual_mm", 0.0);
    r.assessment.testThresholdSigmas = a.value("test_threshold_sigmas", 0.0);
    for (const auto& o : j.value("outliers", json::array()))
      r.outliers.push_back({o.at("id").get<std::string>(), o.value("reason", std::string())});
    for (const auto& t : j.value("sample_tests", json::array())) {
      handeye::SampleTest x;
      x.id = t.at("id").get<std::string>();
      x.mahalanobis2 = t.value("mahalanobis2", 0.0);
      x.sigmas = t.value("sigmas", 0.0);
      x.rotationDeg = t.value("rotation_deg", 0.0);
      x.translationM = t.value("translation_m", 0.0);
      x.outlier = t.value("outlier", false);
      x.breaksInvariants = t.value("breaks_invariants", false);
      r.sampleTests.push_back(x);
    }
    r.testThresholdMahalanobis2 = j.value("test_threshold_mahalanobis2", 0.0);
    if (j.contains("convention_check"))
      r.conventions = conventionCheckFromJson(j["convention_check"]);
    for (const auto& e : j.value("samples", json::array())) {
      if (!e.contains("verdict")) continue;
      SampleAssessment s;
      s.id = e.at("id").get<std::string>();
      auto v = sampleVerdictFromName(e["verdict"].get<std::string>());
      if (!v) return Status::invalidInput("result: sample " + s.id + ": unknown verdict");
      s.verdict = *v;
      s.reason = e.value("verdict_reason", std::string());
      if (e.contains("rotation_residual_deg"))
        s.rotationResidualDeg = e["rotation_residual_deg"].get<double>();
      if (e.contains("translation_residual_mm"))
        s.translationResidualMm = e["translation_residual_mm"].get<double>();
      if (e.contains("predicted_rotation_deg"))
        s.predictedRotationDeg = e["predicted_rotation_deg"].get<double>();
      if (e.contains("predicted_translation_mm"))
        s.predictedTranslationMm = e["predicted_translation_mm"].get<double>();
      if (e.contains("test_sigmas")) s.testSigmas = e["test_sigmas"].get<double>();
      if (e.contains("predicted_px")) s.predictedPx = e["predicted_px"].get<double>();
      r.assessment.samples.push_back(std::move(s));
    }
    if (j.contains("verdict")) r.assessment.verdict = verdictFromJson(j["verdict"]);
    return r;
  } catch (const json::exception& e) {
    return Status::invalidInput("result: malformed: " + jsonErrorText(e));
  }
}

}  // namespace hew::session
