#pragma once
// The performance study of thesis section 4.10, run on synthetic images, with OpenCV's
// solvePnP (ITERATIVE, EPNP, SQPNP, IPPE for planar models) on the same images.
//  A  accuracy (fig. 4.12–4.14): tetrahedron and cube of 10 cm, 13 distances 2–26× the size
//     on the optical axis, `rotations` random Euler rotations each, focal 800 px,
//     image noise Gaussian σ = 1 px or uniform ±0.5 / ±1 px, (u_c, v_c) ±15 %, (α_u, α_v) ±10 %.
//  B  convergence (fig. 4.15–4.16): tetrahedron at 23°, 30°, 35° off the optical axis;
//     iterations and convergence percentage of both linear iterations.
//  C  coplanar accuracy (fig. 4.18): 8 coplanar points in a 10 cm square, distances 4, 8,
//     16×, elevations 10–90°, `azimuths` azimuths, uniform ±0.5 px.
//  D  coplanar ambiguity (fig. 4.19): 4 coplanar points, probability that both poses are
//     acceptable (every residual below the noise amplitude), ±0.5 and ±1 px.

#include "base/Progress.h"
#include "base/Status.h"

#include <cstdint>
#include <string>

namespace hew::pose {

struct PoseStudyOptions {
  int rotations = 1000;  // per distance (A, B)
  int azimuths = 120;    // per elevation (C, D)
  std::uint32_t seed = 1995;
  // ε tolerance of the convergence study B (iterations comparable to fig. 4.15).
  double convergenceTolerance = 1e-6;
  bool check(std::string* why) const;
  static PoseStudyOptions quick();  // seconds: 20 rotations, 12 azimuths
};

struct PoseStudyTables {
  std::string accuracyCsv;      // A
  std::string convergenceCsv;   // B
  std::string coplanarCsv;      // C
  std::string ambiguityCsv;     // D
  std::string summaryMarkdown;  // the claims of the thesis against the numbers
};

Expected<PoseStudyTables> runPoseStudy(const PoseStudyOptions& options, ProgressSink& progress,
                                       const StopToken& stop);

}  // namespace hew::pose
