#pragma once
// The usual convention mistakes of hand-eye data, named when the data say so (issue 17). The
// first complaint of hand-eye users is a large spread that comes from the input, not the
// solver: the wrong setup, robot poses given as gripper_from_base, camera poses given as
// target_from_camera, millimetres read as metres, quaternions in the other order, another Euler
// order. When the poses as given fit badly, each of these is undone in turn and the data
// solved again (quaternion-weighted closed form, the sample's own motions); a hypothesis that
// fits far better is reported by name with both spreads. Nothing is ever switched silently:
// the result stays the one of the data as given, and the check's message says what to fix.
//
// Some readings are the same equations: eye-to-hand with base_from_gripper B_i is exactly
// eye-in-hand with B_i⁻¹ (both read B_i⁻¹ · H · A_i = constant), and inverting the whole chain
// B_i X A_i = Z gives A_i⁻¹ X⁻¹ B_i⁻¹ = Z⁻¹, the camera poses inverted with the roles of the two
// transforms swapped. The data cannot tell them apart; the check names the most physical one
// (the target in front of the camera in every camera pose; the transform mounted on the flange
// shorter than the fixed one; the camera poses, a PnP output, left as given) and the others as
// its equivalents.

#include "base/Progress.h"
#include "handeye/HandEyeTypes.h"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace hew::session {

// The Euler convention the robot poses were read with, when known (the CLI's --rotation or
// preset); the other Euler orders are then tried too. Values as in RobotPoseFormat.
enum class EulerConvention {
  Unknown,
  ExtrinsicXyz,  // R = Rz(c)·Ry(b)·Rx(a) (FANUC W P R)
  IntrinsicZyx,  // R = Rz(a)·Ry(b)·Rx(c) (KUKA A B C)
  IntrinsicXyz   // R = Rx(a)·Ry(b)·Rz(c)
};

struct ConventionCheckOptions {
  // The hypotheses are tried only when the data as given spread beyond one of these (or do not
  // solve at all).
  double suspectRotationDeg = 0.5;
  double suspectTranslationMm = 5.0;
  // A hypothesis is named when its cost (rotation spread / 0.1° + translation spread / 1 mm,
  // RMS over the samples) is at least this many times lower than that of the data as given,
  double improvementFactor = 10.0;
  // and, when the data as given do not solve, its spread is within these.
  double goodRotationDeg = 1.0;
  double goodTranslationMm = 10.0;
  EulerConvention robotEuler = EulerConvention::Unknown;
  size_t maxSamples = 60;  // evenly subsampled beyond (the check is a few closed-form solves)
};

// One way of reading the data and how well it fits.
struct ConventionFit {
  std::string name;  // "the data as given", "eye-to-hand setup", "robot poses inverted", ...
  std::string fix;   // what to change in the input ("--setup eye-to-hand", ...)
  handeye::Setup setup = handeye::Setup::EyeInHand;
  bool solved = false;
  std::string error;  // when !solved
  double rotationDegRms = 0.0, translationMmRms = 0.0;
  geometry::Rigid3 handEye, world;  // by frameNames(setup)
  std::string equivalent;     // the readings the data cannot tell from this one ("; "-separated)
  double plausibility = 0.0;  // ranks readings that fit alike (ConventionCheck.cpp)
};

struct ConventionCheck {
  bool checked = false;  // the data as given were suspect and the hypotheses were tried
  ConventionFit asGiven;
  std::vector<ConventionFit> better;  // fits far better than the data as given, best first
  std::string message;                // one paragraph naming the best; empty when none
};

// Samples as the solver takes them (baseFromGripper, cameraFromTarget) and the setup they were
// declared with. A stop ends the check early (no finding).
ConventionCheck checkConventions(const std::vector<handeye::PoseSample>& samples,
                                 handeye::Setup setup, const ConventionCheckOptions& options = {},
                                 const StopToken* stop = nullptr);

// As the result JSON keeps it ("convention_check"); the fits' transforms are not kept.
nlohmann::json conventionCheckToJson(const ConventionCheck& c);
ConventionCheck conventionCheckFromJson(const nlohmann::json& j);  // lenient: {} when absent

}  // namespace hew::session
