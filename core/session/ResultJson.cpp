#include "session/ResultJson.h"

#include "base/JsonRead.h"
#include "geometry/Rotation.h"
#include "geometry/Units.h"
#include "session/PoseCsv.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

namespace hew::session {

namespace {
using geometry::kDegPerRad;

// JSON has no NaN: writeJsonFile refuses a non-finite number (checkJsonFinite) rather than
// writing null, or 0 for an infinite residual.
double finite(double v) { return v; }
}  // namespace

nlohmann::json rigidToJson(const geometry::Rigid3& t) {
  nlohmann::json a = nlohmann::json::array();
  for (double v : t.toRowMajor()) a.push_back(finite(v));
  return a;
}

nlohmann::json rigidDetailsToJson(const geometry::Rigid3& t) {
  const Eigen::Vector4d q = t.quaternionXyzw();
  const auto aa = geometry::axisAngleFromRotation(t.rotation());
  const auto rpy = geometry::rollPitchYawFromRotation(t.rotation());
  return {{"translation_m", {t.translation().x(), t.translation().y(), t.translation().z()}},
          {"quaternion_xyzw", {q(0), q(1), q(2), q(3)}},
          {"axis", {aa.axis.x(), aa.axis.y(), aa.axis.z()}},
          {"angle_deg", aa.angle * kDegPerRad},
          {"rpy_deg",
           {{"roll_x", rpy.roll * kDegPerRad},
            {"pitch_y", rpy.pitch * kDegPerRad},
            {"yaw_z", rpy.yaw * kDegPerRad}}}};
}

namespace {

// Per-motion residuals are written one by one up to kMaxPerMotionValues motions; beyond,
// as a summary (count, max, RMS), so that 1,000 samples with --motions all-pairs (499,500
// motions) no longer write a 325 MB file (review D11).
constexpr size_t kMaxPerMotionValues = 10000;

nlohmann::json perMotionSummary(const std::vector<double>& v) {
  double mx = 0, ss = 0;
  for (double x : v) {
    mx = std::max(mx, std::abs(x));
    ss += x * x;
  }
  return {{"count", v.size()},
          {"max", finite(mx)},
          {"rms", finite(v.empty() ? 0.0 : std::sqrt(ss / static_cast<double>(v.size())))}};
}

// The thesis' table metrics (handeye::ThesisResiduals): over `count` motions (AX = XB) or
// samples (AX = ZB).
nlohmann::json thesisResidualsToJson(const handeye::ThesisResiduals& t, const char* tables,
                                     size_t count) {
  if (!t.available) return nullptr;
  return {{"tables", tables},
          {"rotation_sum_sq", finite(t.rotationSumSq)},
          {"translation_relative", finite(t.translationRelative)},
          {"terms", count}};
}

nlohmann::json motionResidualsToJson(const handeye::MotionResiduals& m) {
  nlohmann::json j = {{"rotation_deg_mean", finite(m.rotationDegMean)},
                      {"translation_m_mean", finite(m.translationMMean)}};
  if (m.rotationDeg.size() <= kMaxPerMotionValues && m.translationM.size() <= kMaxPerMotionValues) {
    j["per_motion_rotation_deg"] = m.rotationDeg;
    j["per_motion_translation_m"] = m.translationM;
  } else {
    j["per_motion_rotation_deg_summary"] = perMotionSummary(m.rotationDeg);
    j["per_motion_translation_m_summary"] = perMotionSummary(m.translationM);
    j["per_motion_omitted"] = "more than " + std::to_string(kMaxPerMotionValues) + " motions";
  }
  return j;
}

// Every motion's screw invariants up to kMaxPerMotionValues motions; beyond, only the
// inconsistent ones (at most that many) and a summary of all.
nlohmann::json invariantsToJson(const std::vector<handeye::MotionInvariants>& all,
                                const std::vector<std::string>& ids) {
  const bool every = all.size() <= kMaxPerMotionValues;
  nlohmann::json list = nlohmann::json::array();
  size_t inconsistent = 0;
  double angleMax = 0, pitchMax = 0;
  for (const auto& m : all) {
    inconsistent += m.inconsistent ? 1 : 0;
    angleMax = std::max(angleMax, std::abs(m.angleMismatchDeg));
    pitchMax = std::max(pitchMax, std::abs(m.pitchMismatchM));
    if (!every && (!m.inconsistent || list.size() >= kMaxPerMotionValues)) continue;
    list.push_back({{"from", ids[m.from]},
                    {"to", ids[m.to]},
                    {"angle_camera_deg", m.angleCameraDeg},
                    {"angle_gripper_deg", m.angleGripperDeg},
                    {"pitch_camera_m", m.pitchCameraM},
                    {"pitch_gripper_m", m.pitchGripperM},
                    {"angle_mismatch_deg", m.angleMismatchDeg},
                    {"pitch_mismatch_m", m.pitchMismatchM},
                    {"inconsistent", m.inconsistent}});
  }
  nlohmann::json j = {{"list", list}};
  if (!every)
    j["summary"] = {{"count", all.size()},
                    {"inconsistent", inconsistent},
                    {"angle_mismatch_deg_max", finite(angleMax)},
                    {"pitch_mismatch_m_max", finite(pitchMax)},
                    {"listed", "inconsistent motions only (more than " +
                                   std::to_string(kMaxPerMotionValues) + " motions)"}};
  return j;
}

nlohmann::json spreadToJson(const handeye::SpreadResiduals& s, const char* of) {
  return {{"of", of},
          {"rotation_deg_mean", finite(s.rotationDegMean)},
          {"rotation_deg_rms", finite(s.rotationDegRms)},
          {"rotation_deg_max", finite(s.rotationDegMax)},
          {"translation_m_mean", finite(s.translationMMean)},
          {"translation_m_rms", finite(s.translationMRms)},
          {"translation_m_max", finite(s.translationMMax)},
          {"per_sample_rotation_deg", s.rotationDeg},
          {"per_sample_translation_m", s.translationM}};
}

nlohmann::json uncertaintyToJson(const handeye::Uncertainty& u, const char* of) {
  nlohmann::json j = {{"available", u.available}, {"note", u.note}, {"of", of}};
  if (!u.available) return j;
  j["rotation_deg_1sigma"] = finite(u.rotationDeg);
  j["translation_m_1sigma"] = finite(u.translationM);
  nlohmann::json cov = nlohmann::json::array();
  for (int a = 0; a < 6; ++a)
    for (int b = 0; b < 6; ++b) cov.push_back(finite(u.covariance(a, b)));
  j["covariance_rad_m_row_major"] = cov;
  j["per_axis_rotation_deg_1sigma"] = {std::sqrt(u.covariance(0, 0)) * kDegPerRad,
                                       std::sqrt(u.covariance(1, 1)) * kDegPerRad,
                                       std::sqrt(u.covariance(2, 2)) * kDegPerRad};
  j["per_axis_translation_m_1sigma"] = {
      std::sqrt(u.covariance(3, 3)), std::sqrt(u.covariance(4, 4)), std::sqrt(u.covariance(5, 5))};
  return j;
}

}  // namespace

nlohmann::json robotWorldReportToJson(const handeye::RobotWorldReport& report,
                                      const handeye::RobotWorldOptions& options) {
  using namespace handeye;
  const bool inHand = report.setup == Setup::EyeInHand;
  HandEyeReport shell;
  shell.setup = report.setup;
  shell.diagnostics = report.diagnostics;
  shell.sampleIds = report.sampleIds;
  nlohmann::json j = handEyeReportToJson(shell, options.handEye);
  j["problem"] = "robot-world";
  j["frames"] = inHand ? nlohmann::json{{"X", "camera_from_gripper"},
                                        {"Z", "target_from_base"},
                                        {"reported", {"gripper_from_camera", "base_from_target"}}}
                       : nlohmann::json{{"X", "camera_from_base"},
                                        {"Z", "target_from_gripper"},
                                        {"reported", {"base_from_camera", "gripper_from_target"}}};
  j["results"] = nlohmann::json::array();
  for (const auto& r : report.results) {
    nlohmann::json e = {
        {"method", robotWorldMethodName(r.method)}, {"ok", r.ok}, {"time_us", finite(r.timeUs)}};
    if (!r.ok) {
      e["error"] = r.error;
      j["results"].push_back(e);
      continue;
    }
    const geometry::Rigid3& he = r.handEye;
    const geometry::Rigid3& w = r.world;
    const char* heName = inHand ? "gripper_from_camera" : "base_from_camera";
    const char* wName = inHand ? "base_from_target" : "gripper_from_target";
    e["transforms"] = {
        {heName, rigidToJson(he)},
        {wName, rigidToJson(w)},
        {inHand ? "camera_from_gripper" : "camera_from_base", rigidToJson(he.inverse())},
        {inHand ? "target_from_base" : "target_from_gripper", rigidToJson(w.inverse())}};
    e["details"] = {{heName, rigidDetailsToJson(he)}, {wName, rigidDetailsToJson(w)}};
    e["residuals"] = spreadToJson(r.spread, inHand ? "base_from_target" : "base_from_camera");
    e["residuals_axzb"] = {{"rotation_deg_mean", finite(r.axzb.rotationDegMean)},
                           {"rotation_deg_max", finite(r.axzb.rotationDegMax)},
                           {"translation_m_mean", finite(r.axzb.translationMMean)},
                           {"translation_m_max", finite(r.axzb.translationMMax)},
                           {"per_sample_rotation_deg", r.axzb.rotationDeg},
                           {"per_sample_translation_m", r.axzb.translationM}};
    e["residuals_thesis"] =
        thesisResidualsToJson(r.axzb.thesis, "2.4-2.5", r.axzb.rotationDeg.size());
    e["uncertainty"] = uncertaintyToJson(r.uncertaintyHandEye, heName);
    e["uncertainty_world"] = uncertaintyToJson(r.uncertaintyWorld, wName);
    e["iterations"] = r.iterations;
    e["notes"] = r.notes;
    j["results"].push_back(e);
  }
  j["selected_method"] = report.selected >= 0
                             ? nlohmann::json(robotWorldMethodName(
                                   report.results[static_cast<size_t>(report.selected)].method))
                             : nlohmann::json(nullptr);
  return j;
}

std::string robotWorldReportToText(const handeye::RobotWorldReport& report) {
  using namespace handeye;
  const bool inHand = report.setup == Setup::EyeInHand;
  std::ostringstream s;
  s << "robot-world AX = ZB, setup " << setupName(report.setup) << ", " << report.sampleIds.size()
    << " samples\n";
  s << (inHand ? "X = camera_from_gripper, Z = target_from_base (reported: gripper_from_camera, "
                 "base_from_target)\n"
               : "X = camera_from_base, Z = target_from_gripper (reported: base_from_camera, "
                 "gripper_from_target)\n");
  s << std::left << std::setw(16) << "method" << std::right << std::setw(11) << "spread°"
    << std::setw(11) << "spread mm" << std::setw(11) << "AX-ZB°" << std::setw(11) << "AX-ZB mm"
    << std::setw(10) << "1σ° X" << std::setw(10) << "1σ mm X" << std::setw(10) << "time µs"
    << "\n";
  for (size_t i = 0; i < report.results.size(); ++i) {
    const auto& r = report.results[i];
    s << std::left << std::setw(16)
      << (std::string(robotWorldMethodName(r.method)) +
          (static_cast<int>(i) == report.selected ? " *" : ""));
    if (!r.ok) {
      s << "failed: " << r.error << "\n";
      continue;
    }
    s << std::right << std::fixed << std::setprecision(4) << std::setw(11)
      << r.spread.rotationDegMean << std::setw(11) << std::setprecision(3)
      << r.spread.translationMMean * 1e3 << std::setw(11) << std::setprecision(4)
      << r.axzb.rotationDegMean << std::setw(11) << std::setprecision(3)
      << r.axzb.translationMMean * 1e3;
    if (r.uncertaintyHandEye.available)
      s << std::setw(10) << std::setprecision(4) << r.uncertaintyHandEye.rotationDeg
        << std::setw(10) << std::setprecision(3) << r.uncertaintyHandEye.translationM * 1e3;
    else
      s << std::setw(10) << "-" << std::setw(10) << "-";
    s << std::setw(10) << std::setprecision(0) << r.timeUs << "\n";
  }
  if (report.selected >= 0) {
    const auto& r = report.results[static_cast<size_t>(report.selected)];
    const geometry::Rigid3& he = r.handEye;
    const geometry::Rigid3& w = r.world;
    s << std::setprecision(6) << (inHand ? "gripper_from_camera" : "base_from_camera") << ": t = ["
      << he.translation().transpose() << "] m, q_xyzw = [" << he.quaternionXyzw().transpose()
      << "]\n";
    s << (inHand ? "base_from_target" : "gripper_from_target") << ": t = ["
      << w.translation().transpose() << "] m, q_xyzw = [" << w.quaternionXyzw().transpose()
      << "]\n";
  }
  for (const auto& w : report.diagnostics.warnings) s << "warning: " << w << "\n";
  return s.str();
}

// Validation by prediction (handeye/Validation.h), per sample in the report's sample order.
nlohmann::json predictionToJson(const handeye::MethodResult& r) {
  const auto& p = r.prediction;
  nlohmann::json j = {{"available", p.available}, {"scheme", p.scheme}};
  if (!p.available) return j;
  std::vector<double> rot, tr, m2;
  for (const auto& s : r.predictions) {
    rot.push_back(finite(s.rotationDeg));
    tr.push_back(finite(s.translationM));
    m2.push_back(finite(s.mahalanobis2));
  }
  j["rotation_deg_mean"] = finite(p.rotationDegMean);
  j["rotation_deg_rms"] = finite(p.rotationDegRms);
  j["translation_m_mean"] = finite(p.translationMMean);
  j["translation_m_rms"] = finite(p.translationMRms);
  j["per_sample_rotation_deg"] = rot;
  j["per_sample_translation_m"] = tr;
  j["per_sample_mahalanobis2"] = m2;
  return j;
}

nlohmann::json handEyeReportToJson(const handeye::HandEyeReport& report,
                                   const handeye::HandEyeOptions& options) {
  using namespace handeye;
  nlohmann::json j;
  j["setup"] = setupName(report.setup);
  j["motion_set"] = report.diagnostics.motionSet;
  j["sample_ids"] = report.sampleIds;
  j["results"] = nlohmann::json::array();
  for (const auto& r : report.results) {
    nlohmann::json e;
    e["method"] = methodName(r.method);
    e["ok"] = r.ok;
    if (!r.ok) {
      e["error"] = r.error;
      e["time_us"] = finite(r.timeUs);
      j["results"].push_back(e);
      continue;
    }
    const FrameNames names = frameNames(report.setup);
    nlohmann::json transforms, details;
    transforms[names.handEye] = rigidToJson(r.handEye);
    transforms[names.handEyeInverse] = rigidToJson(r.handEye.inverse());
    transforms[names.world] = rigidToJson(r.world);
    details[names.handEye] = rigidDetailsToJson(r.handEye);
    details[names.world] = rigidDetailsToJson(r.world);
    e["transforms"] = transforms;
    e["details"] = details;
    e["residuals"] = spreadToJson(r.spread, names.spreadOf);
    e["residuals_motion"] = motionResidualsToJson(r.motionResiduals);
    e["residuals_thesis"] = thesisResidualsToJson(r.motionResiduals.thesis, "2.1-2.3",
                                                  r.motionResiduals.rotationDeg.size());
    e["uncertainty"] = uncertaintyToJson(r.uncertainty, names.handEye);
    e["prediction"] = predictionToJson(r);
    e["iterations"] = r.iterations;
    e["time_us"] = finite(r.timeUs);
    j["results"].push_back(e);
  }
  j["selected_method"] =
      report.selected >= 0
          ? nlohmann::json(methodName(report.results[static_cast<size_t>(report.selected)].method))
          : nlohmann::json(nullptr);
  if (report.noise.available || !report.noise.text.empty())
    j["noise"] = {{"text", report.noise.text},
                  {"estimated", report.noise.available},
                  {"tied", report.noise.tied},
                  {"robot_rotation_deg", finite(report.noise.robotRotationDeg)},
                  {"robot_translation_m", finite(report.noise.robotTranslationM)},
                  {"camera_rotation_deg", finite(report.noise.cameraRotationDeg)},
                  {"camera_translation_m", finite(report.noise.cameraTranslationM)},
                  {"corner_px", finite(report.noise.cornerSigmaPx)}};
  const auto& d = report.diagnostics;
  const nlohmann::json inv = invariantsToJson(d.invariants, report.sampleIds);
  j["diagnostics"] = {{"sample_count", d.sampleCount},
                      {"motion_count", d.motionCount},
                      {"motion_angle_deg_min", d.minMotionAngleDeg},
                      {"motion_angle_deg_median", d.medianMotionAngleDeg},
                      {"motion_angle_deg_max", d.maxMotionAngleDeg},
                      {"axis_singular_values",
                       {d.axisSingularValues(0), d.axisSingularValues(1), d.axisSingularValues(2)}},
                      {"axis_spread_deg", d.largestAxisSpreadDeg},
                      {"near_pi_motions", d.nearPiMotions},
                      {"inconsistent_samples", d.inconsistentSamples},
                      {"warnings", d.warnings},
                      {"screw_invariants", inv.at("list")},
                      {"thresholds",
                       {{"invariant_angle_deg", options.invariantAngleToleranceDeg},
                        {"invariant_pitch_m", options.invariantPitchToleranceM},
                        {"min_motion_angle_deg", options.minMotionAngleDeg},
                        {"min_axis_spread_deg", options.minAxisSpreadDeg}}}};
  if (inv.contains("summary")) j["diagnostics"]["screw_invariants_summary"] = inv["summary"];
  return j;
}

std::string handEyeReportToText(const handeye::HandEyeReport& report) {
  using namespace handeye;
  std::ostringstream s;
  const bool inHand = report.setup == Setup::EyeInHand;
  s << "setup " << setupName(report.setup) << ", " << report.diagnostics.sampleCount << " samples, "
    << report.diagnostics.motionCount << " motions (" << report.diagnostics.motionSet << ")\n";
  s << std::left << std::setw(21) << "method" << std::right << std::setw(11) << "spread°"
    << std::setw(11) << "spread mm" << std::setw(11) << "predict°" << std::setw(11) << "predict mm"
    << std::setw(10) << "1σ rot°" << std::setw(9) << "1σ mm" << std::setw(11) << "time µs"
    << "\n";
  for (size_t i = 0; i < report.results.size(); ++i) {
    const auto& r = report.results[i];
    s << std::left << std::setw(21)
      << (std::string(methodName(r.method)) + (static_cast<int>(i) == report.selected ? " *" : ""));
    if (!r.ok) {
      s << "failed: " << r.error << "\n";
      continue;
    }
    s << std::right << std::fixed << std::setprecision(4) << std::setw(11)
      << r.spread.rotationDegMean << std::setw(11) << std::setprecision(3)
      << r.spread.translationMMean * 1000.0;
    if (r.prediction.available)
      s << std::setw(11) << std::setprecision(4) << r.prediction.rotationDegMean << std::setw(11)
        << std::setprecision(3) << r.prediction.translationMMean * 1000.0;
    else
      s << std::setw(11) << "-" << std::setw(11) << "-";
    if (r.uncertainty.available)
      s << std::setw(10) << std::setprecision(4) << r.uncertainty.rotationDeg << std::setw(9)
        << std::setprecision(3) << r.uncertainty.translationM * 1000.0;
    else
      s << std::setw(10) << "-" << std::setw(9) << "-";
    s << std::setw(11) << std::setprecision(0) << r.timeUs << "\n";
  }
  if (report.selected >= 0) {
    const auto& r = report.results[static_cast<size_t>(report.selected)];
    const geometry::Rigid3& x = r.handEye;
    const geometry::Rigid3& z = r.world;
    const Eigen::Vector4d q = x.quaternionXyzw(), qz = z.quaternionXyzw();
    s << std::setprecision(6) << (inHand ? "gripper_from_camera" : "base_from_camera") << " ("
      << methodName(r.method) << "): t = [" << x.translation().transpose() << "] m, q_xyzw = ["
      << q.transpose() << "]\n";
    s << (inHand ? "base_from_target" : "gripper_from_target") << ": t = ["
      << z.translation().transpose() << "] m, q_xyzw = [" << qz.transpose() << "]\n";
  }
  s << "* recommended: the lowest error predicting each sample from the others (predict)\n";
  if (!report.noise.text.empty()) s << "noise: " << report.noise.text << "\n";
  for (const auto& w : report.diagnostics.warnings) s << "warning: " << w << "\n";
  return s.str();
}

bool writeJsonFile(const std::string& path, const nlohmann::json& j, std::string* why) {
  Status st = checkJsonFinite(j, "'" + path + "'");
  if (st) st = session::writeFileAtomically(path, j.dump(2) + "\n");
  if (!st.isOk() && why) *why = st.message();
  return st.isOk();
}

}  // namespace hew::session
