#include "session/Session.h"

namespace hew::session {

bool intrinsicsKnown(const Session& s) {
  if (!s.camera || !s.camera->intrinsics.check(nullptr)) return false;
  const std::string& src = s.camera->source;
  return src.rfind("file:", 0) == 0 || src == "calibrated" || src == "given" ||
         src == "ground-truth";
}

const char* sampleStateName(SampleState s) {
  switch (s) {
    case SampleState::Pending:
      return "pending";
    case SampleState::Detected:
      return "detected";
    case SampleState::Rejected:
      return "rejected";
    case SampleState::Excluded:
      return "excluded";
  }
  return "pending";
}

std::optional<SampleState> sampleStateFromName(const std::string& n) {
  if (n == "pending") return SampleState::Pending;
  if (n == "detected") return SampleState::Detected;
  if (n == "rejected") return SampleState::Rejected;
  if (n == "excluded") return SampleState::Excluded;
  return std::nullopt;
}

const char* sampleVerdictName(SampleVerdict v) {
  switch (v) {
    case SampleVerdict::Good:
      return "good";
    case SampleVerdict::OverThreshold:
      return "over-threshold";
    case SampleVerdict::Inconsistent:
      return "inconsistent";
    case SampleVerdict::Excluded:
      return "excluded";
    case SampleVerdict::Rejected:
      return "rejected";
    case SampleVerdict::Pending:
      return "pending";
  }
  return "pending";
}

std::optional<SampleVerdict> sampleVerdictFromName(const std::string& n) {
  for (SampleVerdict v :
       {SampleVerdict::Good, SampleVerdict::OverThreshold, SampleVerdict::Inconsistent,
        SampleVerdict::Excluded, SampleVerdict::Rejected, SampleVerdict::Pending})
    if (n == sampleVerdictName(v)) return v;
  return std::nullopt;
}

bool CalibrationSettings::check(std::string* why) const {
  auto fail = [&](const std::string& m) {
    if (why) *why = m;
    return false;
  };
  if (methods.empty()) return fail("settings: no solver method selected");
  if (!(maxRotationResidualDeg >= 0.0 && maxRotationResidualDeg < 180.0))
    return fail(
        "settings: max_rotation_residual_deg must be in [0, 180) degrees (0: no tolerance), got " +
        std::to_string(maxRotationResidualDeg));
  if (!(maxTranslationResidualMm >= 0.0 && maxTranslationResidualMm < 1e6))
    return fail(
        "settings: max_translation_residual_mm must be 0 (no tolerance) or positive (mm), "
        "got " +
        std::to_string(maxTranslationResidualMm));
  if (!(invariantAngleToleranceDeg > 0.0 && invariantAngleToleranceDeg < 180.0))
    return fail("settings: invariant_angle_tolerance_deg must be in (0, 180) degrees");
  if (!(invariantPitchToleranceMm > 0.0 && invariantPitchToleranceMm < 1e6))
    return fail("settings: invariant_pitch_tolerance_mm must be positive (mm)");
  return true;
}

handeye::HandEyeOptions CalibrationSettings::handEyeOptions(handeye::Setup setup) const {
  handeye::HandEyeOptions o;
  o.setup = setup;
  o.motions = motions;
  o.methods = methods;
  o.invariantAngleToleranceDeg = invariantAngleToleranceDeg;
  o.invariantPitchToleranceM = invariantPitchToleranceMm / 1000.0;
  return o;
}

Sample* Session::find(const std::string& id) {
  for (auto& s : samples)
    if (s.id == id) return &s;
  return nullptr;
}

const Sample* Session::find(const std::string& id) const {
  for (const auto& s : samples)
    if (s.id == id) return &s;
  return nullptr;
}

size_t Session::count(SampleState st) const {
  size_t n = 0;
  for (const auto& s : samples) n += s.state == st;
  return n;
}

}  // namespace hew::session
