#pragma once
// Closed-form solvers for the common problem of section 2.5.

#include "base/Progress.h"
#include "base/Status.h"
#include "handeye/RotationTranslationProblem.h"

#include <Eigen/Core>

namespace hew::handeye {

// Tsai–Lenz (section 2.6.1, eq. 2.40): S(v + v') m = v' − v with m = tan(θ/2) n, solved
// by least squares. m is singular when R itself rotates by π (a camera mounted 180° about
// the flange axis), so the solver pre-rotates: with R0 a rotation, it solves
// v' = (R R0ᵀ)(R0 v) for the residual rotation, with R0 the first of I and 90° turns about
// x, y, z whose system is well conditioned, then again with R0 = the estimate (at most three
// times, until the residual rotation is below 90°), so that m stays well conditioned.
// weighted: motion i's rows scaled by problem.weight[i] (RotationTranslationProblem.h).
Expected<Eigen::Matrix3d> solveRotationTsaiLenz(const RotationTranslationProblem& problem,
                                                bool weighted = false);

// Unit quaternion (eq. 2.41): the eigenvector of the smallest eigenvalue of
// 𝒜 = Σ (Q(v'_i) − W(v_i))ᵀ (Q(v'_i) − W(v_i)).
// weighted: as for Tsai–Lenz; this is then the weighting OpenCV's Horaud form has implicitly.
Expected<Eigen::Matrix3d> solveRotationQuaternion(const RotationTranslationProblem& problem,
                                                  bool weighted = false);

// Section 2.6.2: t = G† y with G = [K_i − I], y = [R p_i − p'_i], through the 3×3 normal
// equations (accumulated, no 3n×3 matrix is formed).
Expected<Eigen::Vector3d> solveTranslationLinear(const RotationTranslationProblem& problem,
                                                 const Eigen::Matrix3d& rotation);

// Whether the screw convention decides the axis signs of motion i: both translations along
// the axes (d_A = d_B, eq. 2.23) well above zero.
bool screwConventionDecides(const RotationTranslationProblem& problem, size_t i);

// Orients near-π axes (see AxisOrientationReport). `firstEstimate` is optional. Stops early
// when `stop` is requested (the caller checks it).
AxisOrientationReport orientNearPiAxes(RotationTranslationProblem& problem,
                                       const Eigen::Matrix3d* firstEstimate, double nearPiRad,
                                       const StopToken& stop = StopToken());

}  // namespace hew::handeye
