#pragma once
// Robot-world and hand-eye calibration together, AX = ZB (thesis section 2.10, eq. 2.45):
//   A_i = targetFromCamera (the inverse of the measured cameraFromTarget),
//   X   = cameraFromGripper,  Z = targetFromBase,  B_i = baseFromGripper.
// OpenCV's calibrateRobotWorldHandEye names the roles the other way round: its inputs are
// camera_from_world (= cameraFromTarget) and gripper_from_base, its outputs world_from_base
// (= Z) and camera_from_gripper (= X).
// Eye-to-hand (camera fixed, target on the flange) uses B_i = gripperFromBase, so that
// X = cameraFromBase and Z = targetFromGripper; callers always pass baseFromGripper and
// cameraFromTarget as measured.

#include "base/Status.h"
#include "handeye/HandEye.h"

#include <vector>

namespace hew::handeye {

enum class RobotWorldMethod {
  Linear,    // Zhuang, Roth & Sudhakar (eq. 2.48–2.53), then translations (eq. 2.47)
  Nonlinear  // X and Z, rotations and translations together (section 2.10.2), Ceres
};
const char* robotWorldMethodName(RobotWorldMethod m);  // "zhuang-linear", "nonlinear"
bool parseRobotWorldMethod(const std::string& name, RobotWorldMethod* out);

struct RobotWorldOptions {
  Setup setup = Setup::EyeInHand;
  std::vector<RobotWorldMethod> methods = {RobotWorldMethod::Linear, RobotWorldMethod::Nonlinear};
  bool computeUncertainty = true;
  // Degeneracy checks and the first AX = XB estimate that fixes the quaternion signs.
  HandEyeOptions handEye;
  bool check(std::string* why) const;
};

// Per-sample residuals of A_i X against Z B_i (`residuals_axzb`).
struct AxzbResiduals {
  std::vector<double> rotationDeg, translationM;
  double rotationDegMean = 0.0, rotationDegMax = 0.0, translationMMean = 0.0, translationMMax = 0.0;
  ThesisResiduals thesis;  // Tab. 2.4–2.5 (HandEyeTypes.h)
};

struct RobotWorldResult {
  RobotWorldMethod method = RobotWorldMethod::Linear;
  bool ok = false;
  std::string error;
  Setup setup = Setup::EyeInHand;
  // By the frames of `setup` (frameNames(setup), as for AX = XB): eye-in-hand
  // handEye = gripper_from_camera (X⁻¹), world = base_from_target (Z⁻¹); eye-to-hand
  // handEye = base_from_camera, world = gripper_from_target.
  Rigid3 handEye, world;
  SpreadResiduals spread;  // as for AX = XB (base_from_target / base_from_camera)
  AxzbResiduals axzb;
  Uncertainty uncertaintyHandEye;  // of handEye
  Uncertainty uncertaintyWorld;    // of world
  int iterations = 0;
  double timeUs = 0.0;
  std::vector<std::string> notes;  // conditioning, pre-rotations applied
};

struct RobotWorldReport {
  Setup setup = Setup::EyeInHand;
  Diagnostics diagnostics;  // of the AX = XB formulation on the same samples
  std::vector<RobotWorldResult> results;
  int selected = -1;
  std::vector<std::string> sampleIds;
};

Expected<RobotWorldReport> solveRobotWorld(const std::vector<PoseSample>& samples,
                                           const RobotWorldOptions& options);

namespace detail {
// The linear method alone on the AX = ZB form, in the thesis' letters (A_i, B_i, X, Z of
// §2.10: eye-in-hand X = camera_from_gripper, Z = target_from_base); the quaternion sign of
// each sample is chosen against (x0, z0). Exposed for tests and studies.
struct ZhuangResult {
  Rigid3 x, z;
  double conditionNumber = 0.0;  // of the 3n×6 system
  std::vector<std::string> notes;
};
Expected<ZhuangResult> solveZhuangLinear(const std::vector<Rigid3>& a, const std::vector<Rigid3>& b,
                                         const Rigid3& x0, const Rigid3& z0);
}  // namespace detail

}  // namespace hew::handeye
