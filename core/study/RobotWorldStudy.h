#pragma once
// The robot-world study of thesis section 2.10.3 (fig. 2.16–2.19), AX = ZB, as a controller:
// the linear (Zhuang) and nonlinear methods, with OpenCV's calibrateRobotWorldHandEye (Shah,
// Li) on identical data.
//
// As the thesis: ‖t_X‖ = 229 mm, ‖t_Z‖ = 768 mm, 500 noise configurations per point, the
// errors are the mean angle that aligns the estimated frame with the true one and the mean
// relative translation error; n = 3 for fig. 2.16 (uniform) and 2.17 (Gaussian) with noise on
// the rotation axes; n = 3..8 with Gaussian 6 % on the axes and 2 % on the translations of the
// robot poses only (fig. 2.18) or of the robot and camera poses (fig. 2.19).
// Assumptions (the thesis does not say): in fig. 2.16–2.17 the noise moves the axes of both
// pose kinds and the translations are exact; X, Z and the robot poses B_i have rotations
// uniform on SO(3), B_i's origin 0.2 m around (0.3, 0, 0.4) m; a pose's noise is §2.8's (its
// unit axis moved, angle kept; translation moved by the mean translation norm of that pose
// kind times the noise). The nonlinear method whitens its residuals (README "Methods").

#include "base/Progress.h"
#include "base/Status.h"
#include "study/StudyMarkdown.h"

#include <cstdint>
#include <string>
#include <vector>

namespace hew::study {

struct RobotWorldCase {
  std::string figure;  // "2.16" … "2.19"
  bool gaussian = false;
  bool cameraNoise = true;  // the camera poses are perturbed too (else the robot poses only)
  double axisLevelPct = 0.0, translationLevelPct = 0.0;
  int n = 3;
};

struct RobotWorldStudyRow {
  RobotWorldCase c;
  std::string method;  // zhuang-linear, nonlinear, opencv-shah, opencv-li
  double xRotDeg = 0.0, xTrRel = 0.0, zRotDeg = 0.0, zTrRel = 0.0;  // means; NaN if none
  int solved = 0, failures = 0;
  double coverage1SigmaX = -1.0;  // of the nonlinear method's reported 1σ on X; −1: none
};

struct RobotWorldStudyOptions {
  int trials = 500;
  std::uint32_t seed = 2010;
  std::vector<std::string> figures;  // "2.16" … "2.19"; empty: all
  int threads = 0;
  bool check(std::string* why) const;
};

std::vector<RobotWorldCase> robotWorldStudyCases(const RobotWorldStudyOptions& options);

Expected<std::vector<RobotWorldStudyRow>> runRobotWorldStudy(const RobotWorldStudyOptions& options,
                                                             ProgressSink& progress,
                                                             const StopToken& stop);

std::string robotWorldStudyCsv(const std::vector<RobotWorldStudyRow>& rows);
std::vector<ThesisClaim> robotWorldThesisClaims(const std::vector<RobotWorldStudyRow>& rows);
std::string robotWorldStudyMarkdown(const std::vector<RobotWorldStudyRow>& rows);

}  // namespace hew::study
