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
};

struct PoseOptions {
  // Stop when max_i |ε_i(k) − ε_i(k−1)| < epsilonTolerance (sections 4.4.2, 4.5.2 step 4).
  double epsilonTolerance = 1e-10;
  int maxIterations = 100;
  // Section 4.7: replace (i, j, k) by the nearest rotation (quaternion method) at every
  // iteration. Off: the rows are orthogonalised once, on the converged pose.
  bool orthogonalizeEachIteration = false;
  ReferencePointRule reference = ReferencePointRule::ClosestToImageCentroid;
  // The model is treated as coplanar (section 4.5.3) when the smallest singular value of P
  // divided by the largest is below this.
  double planarityThreshold = 1e-3;
  // Below this ratio of the two largest singular values the points are collinear: no pose.
  double collinearityThreshold = 1e-6;
  // Coplanar: both poses are "acceptable" (ambiguous) when every residual of each is below
  // this, in pixels (section 4.10.2's definition with the noise amplitude).
  double ambiguityThresholdPx = 1.0;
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
  int iterations = 0;                 // coplanar: N_a + N_b − 1 (section 4.5.3)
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
