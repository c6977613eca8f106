#pragma once
// Options and results of the camera/object pose methods of thesis chapter 4.
// A pose is always cameraFromObject: X_camera = R X_object + t (thesis section 4.3, T).

#include "geometry/Rigid3.h"

#include <string>
#include <vector>

namespace hew::pose {

// Which model point is P_0, the origin of the vectors P_i (section 4.3).
enum class ReferencePointRule {
  ClosestToImageCentroid,  // section 4.9: the image point nearest the centroid of the image points
  First,                   // the first correspondence (DeMenthon's original choice)
  // The image point nearest the principal point: the model point on (or nearest to) the
  // optical axis. With P_0 on the axis x0 = y0 = 0 and the weak-perspective and
  // paraperspective iterations coincide (section 4.10.2, fig. 4.19).
  ClosestToOpticalAxis,
};

struct PoseOptions {
  // Stop when max_i |ε_i(k) − ε_i(k−1)| < epsilonTolerance (sections 4.4.2, 4.5.2 step 4).
  double epsilonTolerance = 1e-10;
  int maxIterations = 100;
  // Section 4.7: replace (i, j, k) by the nearest rotation (quaternion method) at every
  // iteration. Off: the rows are orthogonalised once, on the converged pose.
  bool orthogonalizeEachIteration = false;
  // With orthogonalizeEachIteration off: false returns the thesis' raw rows (i, j and k = i × j
  // or eq. 4.33's k; for a non-coplanar model not orthogonal: the plain curve of fig. 4.12a)
  // in cameraFromObject.rotation(), which is then NOT a rotation (for the section 4.7 study
  // only; method "...-raw-rows"). Honoured by the weak-perspective and paraperspective point
  // methods; the refined and nonlinear methods and the line methods always orthogonalise.
  bool orthogonalizeAtConvergence = true;
  ReferencePointRule reference = ReferencePointRule::ClosestToImageCentroid;
  // The model is treated as coplanar (section 4.5.3) when the smallest singular value of P
  // divided by the largest is below this.
  double planarityThreshold = 1e-3;
  // Below this ratio of the two largest singular values the points are collinear: no pose.
  double collinearityThreshold = 1e-6;
  // Coplanar: both poses are "acceptable" (ambiguous) when every residual of each is below
  // this, in pixels (section 4.10.2's definition with the noise amplitude).
  double ambiguityThresholdPx = 1.0;
  // Coplanar (fig. 4.8): a branch whose max |Δε_i| fails to shrink by 1 % from one iteration
  // to the next for this many consecutive iterations is abandoned as diverging (the thesis:
  // "soit on retrouve l'une des deux poses, soit le processus itératif diverge"). It catches
  // the two-cycle in which a bad branch alternates between the two roots of eq. (4.36)
  // forever. 0: only the growth rule (8 consecutive growing changes, or a change > 1e3).
  int coplanarStallIterations = 10;
  // A pose whose RMS reprojection error exceeds this (pixels) is refused as Degenerate: the
  // image points do not fit the model (wrong ids, points behind the camera, wrong
  // intrinsics). 0 disables the check.
  double maxReprojectionRmsPx = 50.0;
  // Nonlinear refinement (section 4.6).
  int nonlinearMaxIterations = 200;
  // true: the thesis' algebraic residuals of eq. (4.40)–(4.41); false: reprojection error.
  bool nonlinearAlgebraicCost = false;

  bool check(std::string* why) const;
};

struct PoseSolution {
  geometry::Rigid3 cameraFromObject;
  double reprojectionRmsPx = 0.0;
  double reprojectionMaxPx = 0.0;
  int iterations = 0;  // of this branch (fig. 4.8)
};

struct PoseResult {
  geometry::Rigid3 cameraFromObject;  // the best pose
  // Linear point methods: iterations of the branches that converged (coplanar: N_a + N_b − 1
  // when both do, section 4.5.3; a branch abandoned as diverging or out of iterations is not
  // counted). Line methods: N_a + N_b − 1 over both branches. Nonlinear: solver iterations.
  int iterations = 0;
  // Every iteration run, abandoned coplanar branches included (the work done); equal to
  // `iterations` for non-coplanar models and for the nonlinear and OpenCV methods.
  int iterationsRun = 0;
  bool converged = false;
  double reprojectionRmsPx = 0.0;
  double reprojectionMaxPx = 0.0;
  // Coplanar model: the poses of both branches of fig. 4.8, best first (one when the other
  // branch diverged, put points behind the camera or fell onto the same pose).
  std::vector<PoseSolution> solutions;
  bool coplanar = false;
  bool ambiguous = false;   // coplanar and both solutions acceptable
  int referencePoint = -1;  // index of P_0 among the correspondences
  std::string method;       // "paraperspective", "weak-perspective", "nonlinear", "opencv-sqpnp"…
};

}  // namespace hew::pose
