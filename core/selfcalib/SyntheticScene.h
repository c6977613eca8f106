#pragma once
// The synthetic reproduction of thesis Tab. 3.1 (notes "Proposed synthetic reproduction"):
// a 512×512 camera with α_u = −2080, α_v = 1415, skew 0, (u_c, v_c) = (260, 222); X like the
// thesis' offline matrix; a grid of 23 black squares (92 corners, 200 × 300 mm) at 5 depths
// 12.5 mm apart (460 points) about 1 m away; robot positions looking at the grid.

#include "geometry/Rigid3.h"
#include "selfcalib/SelfCalibTypes.h"

#include <random>
#include <vector>

namespace hew::selfcalib {

enum class SceneMotions {
  General,       // tilts, rolls about the optical axis and distances varied: (i) and (ii) hold
  ParallelAxes,  // planar/SCARA: rotations about the vertical only, horizontal translations
  Spherical      // rotations about the grid centre only: every screw pitch is 0
};

struct SceneOptions {
  int positions = 7;
  double noisePx = 0.0;  // σ of the Gaussian pixel noise
  unsigned seed = 1995;
  SceneMotions motions = SceneMotions::General;
  bool planar = false;  // one depth only (92 coplanar points): no projective reconstruction exists
};

struct SyntheticScene {
  int width = 512, height = 512;
  Intrinsics5 intrinsics;              // truth
  geometry::Rigid3 cameraFromGripper;  // truth X
  std::vector<geometry::Rigid3> baseFromGripper;
  std::vector<geometry::Rigid3> gripperMotions;   // B_1i
  std::vector<Eigen::Vector3d> pointsInGripper1;  // truth, one per track
  TrackSet tracks;                                // noisy pixels, points outside the image dropped
};

Intrinsics5 tab31Intrinsics();              // the truth above
Intrinsics5 tab31Initialisation();          // Tab. 3.1's: −1700, 1000, 0, 256, 256
geometry::Rigid3 tab31CameraFromGripper();  // the thesis' offline X (rotation re-orthogonalised)

SyntheticScene makeScene(const SceneOptions& options);

// Exact projective reconstruction N_i = M_i H, S_j = H⁻¹ P_j for a random H (notes, case a).
ProjectiveReconstruction exactProjective(const SyntheticScene& scene, unsigned seed);

// X̃ off the truth by `angleDeg` about a random axis and `translationM` in a random direction.
geometry::Rigid3 perturb(const geometry::Rigid3& x, double angleDeg, double translationM,
                         std::mt19937& rng);

}  // namespace hew::selfcalib
