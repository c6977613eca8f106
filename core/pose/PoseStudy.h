#pragma once
// The performance study of thesis section 4.10 and the iteration tables of section 4.11, run
// on synthetic images, with OpenCV's solvePnP (ITERATIVE, EPNP, SQPNP, IPPE for planar
// models) on the same images. Focal 800 px, no clipping; errors as in section 4.10.1: the
// angle that aligns the estimated and the true orientation, ‖t − t_true‖ / ‖t_true‖.
//  A  accuracy (fig. 4.12–4.14): tetrahedron and cube of 10 cm, 13 distances 2–26× the size
//     on the optical axis, `rotations` random Euler rotations each, image noise Gaussian
//     σ = 1 px or uniform ±0.5 / ±1 px, (u_c, v_c) ±15 %, (α_u, α_v) ±10 %. P_0 = the corner
//     (section 4.10.1); ε tolerance = the library default (1e-10). Fig. 4.12a's curves:
//     raw rows (the thesis' plain curve: i, j and k not orthogonal), orthogonalised once at
//     convergence (the library default) and at every iteration (section 4.7, dotted).
//     Orientation error of a matrix M that is not a rotation (the raw rows): the rotation
//     angle formula applied to E = R_trueᵀ M unchanged, θ = atan2(½‖vee(E − Eᵀ)‖,
//     ½(tr E − 1)) (geometry::rotationAngle). It equals the angle for a rotation; for
//     M = R_true (I + [δ]× + S), S symmetric, it is ‖δ‖ to first order: the rotation part,
//     blind to the non-orthogonality S, which is reported apart as ‖M Mᵀ − I‖_F.
//  B  convergence (fig. 4.15–4.16): tetrahedron at 23°, 30°, 35° off the optical axis,
//     σ = 1 px; iterations and convergence percentage of both linear iterations, P_0 = the
//     corner and the nearest-centroid rule, at the thesis tolerance and at 1e-10.
//  T1 Tab. 4.1 analogue: the first n = 4..11 vertices of an 11-vertex polyhedron (a 10 cm
//     cube with a gabled roof) at 5–10× on the axis, uniform ±0.5 px; paraperspective
//     iterations at every tolerance of a sweep, nonlinear (Levenberg–Marquardt) iterations.
//  C  coplanar accuracy (fig. 4.18): 8 coplanar points in a 10 cm square, distances 4, 8,
//     16×, elevations 10–90°, `azimuths` azimuths, uniform ±0.5 px; the camera looks at the
//     origin, which is P_0 (ReferencePointRule::ClosestToOpticalAxis); tolerance 1e-10.
//  D  coplanar ambiguity (fig. 4.19): 4 coplanar points, probability that both poses are
//     acceptable (every residual below the noise amplitude), ±0.5 and ±1 px; P_0 = the
//     corner on the optical axis, as in the thesis, so that weak perspective and
//     paraperspective coincide; tolerance 1e-10.
//  T3 Tab. 4.2–4.3 analogue: 4 coplanar points (10 cm square) at 6×, elevations 30°, 60°,
//     80°, the camera aimed at the square's centre (P_0 off axis, nearest-centroid rule),
//     uniform ±0.5 px; residuals and iterations (converged branches, best branch, all run).
//
// The thesis states no ε tolerance. `thesisTolerance` is taken as the decade at which the
// T1 paraperspective counts come closest to Tab. 4.1 (the summary shows the sweep and the
// best-fitting decade of the run, so the assumption is measured, not hidden).

#include "base/Progress.h"
#include "base/Status.h"
#include "pose/PoseStudyNumbers.h"

#include <cstdint>
#include <string>

namespace hew::pose {

struct PoseStudyOptions {
  int rotations = 1000;  // per distance (A, B) and per point count (T1)
  int azimuths = 120;    // per elevation (C, D, T3)
  std::uint32_t seed = 1995;
  // The ε tolerance taken as the thesis' (B, T1, T3 report it next to the library default).
  double thesisTolerance = 1e-5;
  bool check(std::string* why) const;
  static PoseStudyOptions quick();  // seconds: 20 rotations, 12 azimuths
};

struct PoseStudyTables {
  std::string accuracyCsv;      // A
  std::string convergenceCsv;   // B
  std::string coplanarCsv;      // C
  std::string ambiguityCsv;     // D
  std::string iterationsCsv;    // T1, T3
  std::string summaryMarkdown;  // the claims of the thesis against the numbers
  PoseStudyNumbers numbers;     // everything above is a pure function of these
};

Expected<PoseStudyTables> runPoseStudy(const PoseStudyOptions& options, ProgressSink& progress,
                                       const StopToken& stop);

}  // namespace hew::pose
