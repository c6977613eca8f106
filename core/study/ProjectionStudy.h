#pragma once
// MY = M'YB against AX = XB (thesis Tab. 2.2–2.3): the thesis claims that the formulation on
// projection matrices, which never splits M into intrinsics and extrinsics, is more accurate
// than the classical one. A planar board cannot test it (M = K[R|t] makes both identical), so
// this study synthesises the thesis' kind of rig.
//
// Protocol (§2.9's LIFIA rig, our assumptions where the thesis is silent):
//  - rig: a 10 × 9 grid of points over 300 × 200 mm, at 5 depths over 50 mm (450 points; the
//    thesis: 92 points × 5 = 460); camera αu = αv = 1000 px, (u0, v0) = (320, 240);
//  - n positions (7 as Tab. 2.2, 6 as Tab. 2.3): the camera 0.6–1.0 m from the rig centre,
//    within 40° of its normal, looking at the centre, any roll; X = camera_from_gripper random
//    with ‖t_X‖ = 157 mm;
//  - image noise Gaussian σ px on every point; M_i by Faugeras–Toscani (§2.9);
//  - AX = XB: A_i = the extrinsics of M_i (its RQ decomposition, each image calibrated on its
//    own, as a classical pipeline would); MY = M'YB: the M_i themselves;
//  - optionally robot noise: B_i's rotation by a Gaussian rotation vector, its translation by
//    a Gaussian vector (σ per axis);
//  - the same three solvers on motions against the first sample (eq. 2.9), the thesis' set.
// Errors: what both formulations deliver without further calibration is the line of sight of
// an image-1 pixel in the gripper frame (§2.4, eq. 2.14–2.15); for a 5 × 5 grid of pixels,
// the mean angle between the estimated and true lines and the mean distance between them at
// the rig's depth. Also the thesis' residual metrics (Tab. 2.2–2.3 columns).

#include "base/Progress.h"
#include "base/Status.h"
#include "study/StudyMarkdown.h"

#include <cstdint>
#include <string>
#include <vector>

namespace hew::study {

struct ProjectionCase {
  int n = 7;
  double imageSigmaPx = 0.2;
  double robotSigmaDeg = 0.0, robotSigmaMm = 0.0;
};

struct ProjectionStudyRow {
  ProjectionCase c;
  std::string formulation;                          // "AX = XB", "MY = M'YB"
  std::string method;                               // tsai-lenz, quaternion, nonlinear
  double lineAngleDeg = 0.0, lineDistanceMm = 0.0;  // means over the trials
  double residualRotationSumSq = 0.0, residualTranslationRel = 0.0;  // Tab. 2.2 columns, means
  int solved = 0, failures = 0;
};

struct ProjectionStudyOptions {
  int trials = 200;
  std::uint32_t seed = 2022;
  int threads = 0;
  std::vector<ProjectionCase> cases;  // empty: projectionStudyCases()
  bool check(std::string* why) const;
};

// n = 7 and 6 at image σ 0.1, 0.2, 0.5, 1 px; n = 7 at 0.2 px with robot noise 0.05°, 0.2 mm.
std::vector<ProjectionCase> projectionStudyCases();

Expected<std::vector<ProjectionStudyRow>> runProjectionStudy(const ProjectionStudyOptions& options,
                                                             ProgressSink& progress,
                                                             const StopToken& stop);

std::string projectionStudyCsv(const std::vector<ProjectionStudyRow>& rows);
std::vector<ThesisClaim> projectionThesisClaims(const std::vector<ProjectionStudyRow>& rows);
std::string projectionStudyMarkdown(const std::vector<ProjectionStudyRow>& rows);

}  // namespace hew::study
