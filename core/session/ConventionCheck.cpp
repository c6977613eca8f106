#include "session/ConventionCheck.h"

#include "geometry/Rotation.h"
#include "geometry/Units.h"
#include "handeye/HandEye.h"

#include <cmath>
#include <functional>
#include <iomanip>
#include <limits>
#include <sstream>

namespace hew::session {
namespace {

using geometry::Rigid3;
using handeye::PoseSample;
using handeye::Setup;

// One reading of the data: the setup and a change of every sample.
struct Hypothesis {
  std::string name, fix;
  bool flipSetup = false;
  std::function<void(PoseSample&)> apply;
  bool changesCamera = false;
};

Rigid3 scaled(const Rigid3& t, double factor) {
  return Rigid3(t.rotation(), t.translation() * factor);
}

// The rotation whose quaternion (x, y, z, w) is the given one with its components moved.
// wFirstReadAsLast: the file held w x y z and was read as x y z w; else the other way round.
Rigid3 requaternion(const Rigid3& t, bool wFirstReadAsLast) {
  const Eigen::Vector4d q = t.quaternionXyzw();  // as read
  const Eigen::Vector4d x = wFirstReadAsLast ? Eigen::Vector4d(q[1], q[2], q[3], q[0])
                                             : Eigen::Vector4d(q[3], q[0], q[1], q[2]);
  return Rigid3::fromTranslationQuaternionXyzw(t.translation(), x[0], x[1], x[2], x[3]);
}

Eigen::Matrix3d axis(int i, double angle) {
  return geometry::rotationFromAxisAngle(Eigen::Vector3d::Unit(i), angle);
}

// The angles (a, b, c) a robot printed under `c`, recovered from the rotation it gave.
Eigen::Vector3d eulerAngles(const Eigen::Matrix3d& r, EulerConvention c) {
  if (c == EulerConvention::IntrinsicXyz) {
    // Rx(a)·Ry(b)·Rz(c) = (Rz(−c)·Ry(−b)·Rx(−a))ᵀ
    const auto rpy = geometry::rollPitchYawFromRotation(r.transpose());
    return {-rpy.roll, -rpy.pitch, -rpy.yaw};
  }
  const auto rpy = geometry::rollPitchYawFromRotation(r);  // Rz(yaw)·Ry(pitch)·Rx(roll)
  if (c == EulerConvention::ExtrinsicXyz) return {rpy.roll, rpy.pitch, rpy.yaw};
  return {rpy.yaw, rpy.pitch, rpy.roll};  // IntrinsicZyx: Rz(a)·Ry(b)·Rx(c)
}

Eigen::Matrix3d fromEuler(const Eigen::Vector3d& v, EulerConvention c) {
  switch (c) {
    case EulerConvention::ExtrinsicXyz:
      return axis(2, v[2]) * axis(1, v[1]) * axis(0, v[0]);
    case EulerConvention::IntrinsicZyx:
      return axis(2, v[0]) * axis(1, v[1]) * axis(0, v[2]);
    case EulerConvention::IntrinsicXyz:
    case EulerConvention::Unknown:
      break;
  }
  return axis(0, v[0]) * axis(1, v[1]) * axis(2, v[2]);
}

const char* eulerName(EulerConvention c) {
  switch (c) {
    case EulerConvention::ExtrinsicXyz:
      return "euler-xyz-deg";
    case EulerConvention::IntrinsicZyx:
      return "euler-zyx-deg";
    case EulerConvention::IntrinsicXyz:
    case EulerConvention::Unknown:
      break;
  }
  return "euler-intrinsic-xyz-deg";
}

std::vector<Hypothesis> hypotheses(Setup setup, EulerConvention euler) {
  const std::string other = setup == Setup::EyeInHand ? "eye-to-hand" : "eye-in-hand";
  std::vector<Hypothesis> h = {
      {other + " setup", "declare the setup as " + other + " (--setup " + other + ")", true,
       [](PoseSample&) {}},
      {"robot poses inverted (gripper_from_base given for base_from_gripper)",
       "read the robot poses as gripper_from_base (--robot-direction gripper-from-base)", false,
       [](PoseSample& s) { s.baseFromGripper = s.baseFromGripper.inverse(); }},
      {"camera poses inverted (target_from_camera given for camera_from_target)",
       "invert the camera poses (camera_from_target maps target points into the camera frame)",
       false, [](PoseSample& s) { s.cameraFromTarget = s.cameraFromTarget.inverse(); }, true},
      {"robot translations in millimetres read as metres",
       "declare the robot unit as millimetres (--units mm)", false,
       [](PoseSample& s) { s.baseFromGripper = scaled(s.baseFromGripper, 1e-3); }},
      {"robot translations in metres read as millimetres",
       "declare the robot unit as metres (--units m)", false,
       [](PoseSample& s) { s.baseFromGripper = scaled(s.baseFromGripper, 1e3); }},
      {"camera translations in millimetres read as metres (target size in mm?)",
       "give the camera poses, or the target's square size, in metres", false,
       [](PoseSample& s) { s.cameraFromTarget = scaled(s.cameraFromTarget, 1e-3); }, true},
      {"camera translations in metres read as millimetres",
       "give the camera poses, or the target's square size, in metres", false,
       [](PoseSample& s) { s.cameraFromTarget = scaled(s.cameraFromTarget, 1e3); }, true},
      {"robot quaternions in w-first order (qw qx qy qz) read as qx qy qz qw",
       "declare the robot rotation as quaternion-wxyz (--rotation quaternion-wxyz)", false,
       [](PoseSample& s) { s.baseFromGripper = requaternion(s.baseFromGripper, true); }},
      {"robot quaternions in qx qy qz qw order read as w-first",
       "declare the robot rotation as quaternion-xyzw (--rotation quaternion-xyzw)", false,
       [](PoseSample& s) { s.baseFromGripper = requaternion(s.baseFromGripper, false); }},
      {"camera quaternions in w-first order (qw qx qy qz) read as qx qy qz qw",
       "write the camera poses' quaternions as qx qy qz qw", false,
       [](PoseSample& s) { s.cameraFromTarget = requaternion(s.cameraFromTarget, true); }, true},
  };
  if (euler == EulerConvention::Unknown) return h;
  for (EulerConvention e : {EulerConvention::ExtrinsicXyz, EulerConvention::IntrinsicZyx,
                            EulerConvention::IntrinsicXyz}) {
    if (e == euler) continue;
    h.push_back(
        {std::string("robot angles in the ") + eulerName(e) + " order read as " + eulerName(euler),
         std::string("declare the robot rotation as ") + eulerName(e) + " (--rotation " +
             eulerName(e) + ")",
         false, [euler, e](PoseSample& s) {
           s.baseFromGripper.rotation() =
               fromEuler(eulerAngles(s.baseFromGripper.rotation(), euler), e);
         }});
  }
  return h;
}

double cost(const ConventionFit& f) {
  if (!f.solved) return std::numeric_limits<double>::infinity();
  return std::max(f.rotationDegRms, 0.01) / 0.1 + std::max(f.translationMmRms, 0.1) / 1.0;
}

ConventionFit fit(const std::vector<PoseSample>& samples, Setup setup) {
  ConventionFit f;
  f.setup = setup;
  handeye::HandEyeOptions o;
  o.setup = setup;
  o.methods = {handeye::Method::QuaternionWeighted};
  o.computeUncertainty = false;
  o.validate = false;
  auto report = handeye::solveHandEye(samples, o);
  if (!report) {
    f.error = report.status().message();
    return f;
  }
  const auto& r = report->results.front();
  if (!r.ok) {
    f.error = r.error;
    return f;
  }
  f.solved = std::isfinite(r.spread.rotationDegRms) && std::isfinite(r.spread.translationMRms);
  f.rotationDegRms = r.spread.rotationDegRms;
  f.translationMmRms = r.spread.translationMRms * 1e3;
  f.handEye = r.handEye;
  f.world = r.world;
  return f;
}

// How physical a reading is, when the data cannot tell several apart (see the header): the
// target in front of the camera in every camera pose, the flange-mounted transform the
// shorter, and the camera poses (a PnP output) left as given.
double plausibility(const ConventionFit& f, const std::vector<PoseSample>& samples,
                    bool changesCamera) {
  double inFront = 0.0;
  for (const auto& s : samples) inFront += s.cameraFromTarget.translation().z() > 0.0 ? 1.0 : 0.0;
  const Rigid3& onGripper = f.setup == Setup::EyeInHand ? f.handEye : f.world;
  const Rigid3& fixed = f.setup == Setup::EyeInHand ? f.world : f.handEye;
  const bool shorter = onGripper.translation().norm() <= fixed.translation().norm();
  return inFront / static_cast<double>(std::max<size_t>(samples.size(), 1)) +
         (shorter ? 0.5 : 0.0) + (changesCamera ? 0.0 : 0.1);
}

// Fits within a factor 1.5 of the best in cost cannot be told apart by the data (eye-to-hand
// with B is eye-in-hand with B⁻¹, and the whole chain inverted is the camera poses inverted
// with the roles of the two transforms swapped): the most plausible is named, the others as
// its equivalents.
std::vector<ConventionFit> mergeIndistinguishable(std::vector<ConventionFit> fits) {
  if (fits.size() < 2) return fits;
  const double best = cost(fits.front());
  size_t n = 1;
  while (n < fits.size() && cost(fits[n]) <= 1.5 * best) ++n;
  if (n == 1) return fits;
  std::stable_sort(fits.begin(), fits.begin() + static_cast<std::ptrdiff_t>(n),
                   [](const ConventionFit& a, const ConventionFit& b) {
                     return a.plausibility > b.plausibility;
                   });
  for (size_t i = 1; i < n; ++i) fits.front().equivalent += (i > 1 ? "; " : "") + fits[i].name;
  fits.erase(fits.begin() + 1, fits.begin() + static_cast<std::ptrdiff_t>(n));
  return fits;
}

std::vector<PoseSample> subsample(const std::vector<PoseSample>& samples, size_t maxSamples) {
  if (samples.size() <= maxSamples || maxSamples < 3) return samples;
  std::vector<PoseSample> out;
  out.reserve(maxSamples);
  for (size_t k = 0; k < maxSamples; ++k)
    out.push_back(samples[k * (samples.size() - 1) / (maxSamples - 1)]);
  return out;
}

std::string spreadText(const ConventionFit& f) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(2);
  if (!f.solved) return "does not solve (" + f.error + ")";
  s << "rotation spread " << f.rotationDegRms << "°, translation spread " << std::setprecision(1)
    << f.translationMmRms << " mm";
  return s.str();
}

std::string describe(const ConventionCheck& c) {
  const ConventionFit& b = c.better.front();
  std::ostringstream s;
  s << "the poses fit far better with " << b.name << ": " << spreadText(b) << ", against "
    << spreadText(c.asGiven) << " as given.";
  if (!b.equivalent.empty())
    s << " The data fit as well: " << b.equivalent
      << " (named after: less physical, with the target behind the camera, the flange-mounted "
         "transform the longer, or the camera poses changed).";
  s << " Not switched: " << b.fix << " and solve again.";
  for (size_t i = 1; i < c.better.size() && i < 3; ++i)
    s << " Also fits better: " << c.better[i].name << " (" << spreadText(c.better[i]) << ").";
  return s.str();
}

}  // namespace

ConventionCheck checkConventions(const std::vector<PoseSample>& all, Setup setup,
                                 const ConventionCheckOptions& options, const StopToken* stop) {
  ConventionCheck out;
  const std::vector<PoseSample> samples = subsample(all, options.maxSamples);
  out.asGiven = fit(samples, setup);
  out.asGiven.name = "the data as given";
  if (out.asGiven.solved && out.asGiven.rotationDegRms <= options.suspectRotationDeg &&
      out.asGiven.translationMmRms <= options.suspectTranslationMm)
    return out;
  out.checked = true;
  const double given = cost(out.asGiven);
  const Setup other = setup == Setup::EyeInHand ? Setup::EyeToHand : Setup::EyeInHand;
  std::vector<ConventionFit> fits;
  for (const Hypothesis& h : hypotheses(setup, options.robotEuler)) {
    if (stop && stop->stopRequested()) return ConventionCheck{};
    std::vector<PoseSample> changed = samples;
    for (auto& s : changed) h.apply(s);
    ConventionFit f = fit(changed, h.flipSetup ? other : setup);
    f.name = h.name;
    f.fix = h.fix;
    f.plausibility = plausibility(f, changed, h.changesCamera);
    if (!f.solved) continue;
    const bool far = out.asGiven.solved ? cost(f) * options.improvementFactor <= given
                                        : f.rotationDegRms <= options.goodRotationDeg &&
                                              f.translationMmRms <= options.goodTranslationMm;
    if (far) fits.push_back(std::move(f));
  }
  std::stable_sort(fits.begin(), fits.end(), [](const ConventionFit& a, const ConventionFit& b) {
    return cost(a) < cost(b);
  });
  out.better = mergeIndistinguishable(std::move(fits));
  if (!out.better.empty()) out.message = describe(out);
  return out;
}

namespace {

nlohmann::json fitToJson(const ConventionFit& f) {
  nlohmann::json j = {
      {"name", f.name}, {"setup", handeye::setupName(f.setup)}, {"solved", f.solved}};
  if (!f.fix.empty()) j["fix"] = f.fix;
  if (f.solved) {
    j["rotation_spread_deg_rms"] = f.rotationDegRms;
    j["translation_spread_mm_rms"] = f.translationMmRms;
  } else {
    j["error"] = f.error;
  }
  if (!f.equivalent.empty()) j["equivalent"] = f.equivalent;
  return j;
}

ConventionFit fitFromJson(const nlohmann::json& j) {
  ConventionFit f;
  if (!j.is_object()) return f;
  auto text = [&](const char* key) {
    return j.contains(key) && j[key].is_string() ? j[key].get<std::string>() : std::string();
  };
  auto number = [&](const char* key) {
    return j.contains(key) && j[key].is_number() ? j[key].get<double>() : 0.0;
  };
  f.name = text("name");
  f.fix = text("fix");
  f.error = text("error");
  f.equivalent = text("equivalent");
  handeye::parseSetup(text("setup"), &f.setup);
  f.solved = j.contains("solved") && j["solved"].is_boolean() && j["solved"].get<bool>();
  f.rotationDegRms = number("rotation_spread_deg_rms");
  f.translationMmRms = number("translation_spread_mm_rms");
  return f;
}

}  // namespace

nlohmann::json conventionCheckToJson(const ConventionCheck& c) {
  nlohmann::json better = nlohmann::json::array();
  for (const auto& f : c.better) better.push_back(fitToJson(f));
  return {{"checked", c.checked},
          {"as_given", fitToJson(c.asGiven)},
          {"better", better},
          {"message", c.message}};
}

ConventionCheck conventionCheckFromJson(const nlohmann::json& j) {
  ConventionCheck c;
  if (!j.is_object()) return c;
  c.checked = j.contains("checked") && j["checked"].is_boolean() && j["checked"].get<bool>();
  if (j.contains("as_given")) c.asGiven = fitFromJson(j["as_given"]);
  if (j.contains("better") && j["better"].is_array())
    for (const auto& f : j["better"]) c.better.push_back(fitFromJson(f));
  if (j.contains("message") && j["message"].is_string())
    c.message = j["message"].get<std::string>();
  return c;
}

}  // namespace hew::session
