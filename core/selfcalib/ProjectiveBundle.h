#pragma once
// Projective reconstruction (thesis §3.2.2): p_ij ≅ N_i S_j from the tracks alone.
// - Initialisation: Sturm–Triggs factorisation of the rescaled measurement matrix over the
//   tracks seen in every image (projective depths re-estimated from the rank-4 fit), in
//   Hartley-normalised coordinates; other tracks triangulated linearly from the N_i.
// - Projective bundle adjustment of eq. 3.3 (Ceres, Levenberg–Marquardt): each N_i on the
//   unit sphere of ℝ¹², each S_j on the unit sphere of ℝ⁴. Gauge: N₁ held fixed (11 of the
//   15 degrees of freedom of ℙ³'s collineations, reachable from any solution); the other 4
//   (H = aI + c vᵀ, c the centre of N₁) are left to LM's damping [the 5-point basis
//   would fix them too; fixing a point as well would not be a pure gauge choice].

#include "base/Progress.h"
#include "base/Status.h"
#include "selfcalib/SelfCalibTypes.h"

#include <string>

namespace hew::selfcalib {

struct ProjectiveOptions {
  int factorisationIterations = 50;
  int bundleIterations = 200;
  int minCompleteTracks = 8;  // tracks seen in every image, for the factorisation
  double huberPx = 0.0;       // > 0: Huber loss in the bundle

  bool check(std::string* why) const;
};

// Hartley normalisation of all observed pixels: centroid to 0, mean distance √2.
Eigen::Matrix3d hartleyNormalisation(const TrackSet& tracks);

// Reprojection RMS (px) of the tracks by (N_i, S_j).
double projectiveRmsPx(const TrackSet& tracks, const ProjectiveReconstruction& r);

Expected<ProjectiveReconstruction> factoriseProjective(const TrackSet& tracks,
                                                       const ProjectiveOptions& options);
Expected<ProjectiveReconstruction> projectiveBundle(const TrackSet& tracks,
                                                    const ProjectiveReconstruction& start,
                                                    const ProjectiveOptions& options);
Expected<ProjectiveReconstruction> reconstructProjective(const TrackSet& tracks,
                                                         const ProjectiveOptions& options,
                                                         ProgressSink& progress,
                                                         const StopToken& stop);

}  // namespace hew::selfcalib
