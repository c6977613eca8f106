#pragma once
// Data types of hand-eye self-calibration without a target (thesis chapter 3).
// Conventions (thesis chapter 2 carried over): B_i = base_from_gripper of position i;
// the motion from position 1 to i is B_1i = B_i⁻¹ B_1 = gripper_i_from_gripper_1;
// X = camera_from_gripper (constant); M = C X (eq. 3.4) maps gripper coordinates to pixels.

#include "geometry/Rigid3.h"

#include <Eigen/Core>

#include <vector>

namespace hew::selfcalib {

using Matrix34 = Eigen::Matrix<double, 3, 4>;

// One anonymous scene point seen in several images: (image index, pixel) pairs.
struct Track {
  std::vector<int> images;
  std::vector<Eigen::Vector2d> pixels;
};

// All observations: tracks over `imageCount` images (index 0 is position 1 of the thesis).
struct TrackSet {
  int imageCount = 0;
  std::vector<Track> tracks;
};

// A projective reconstruction (eq. 3.3): p_ij ≅ N_i S_j, in pixel coordinates.
struct ProjectiveReconstruction {
  std::vector<Matrix34> cameras;        // N_i, projective scene → image i
  std::vector<Eigen::Vector4d> points;  // S_j ∈ ℙ³, one per track
  double rmsPx = 0.0;                   // reprojection RMS over all observations
};

// The five intrinsics of eq. 3.2, C = [α_u, s, u_c; 0, α_v, v_c; 0, 0, 1] with s = −α_u cot θ.
// alphaV is C₂₂ itself and θ is never used: eq. 3.2 prints C₂₂ = α_v sin θ, where the skewed
// pixel axes give α_v / sin θ (thesis erratum E3, docs/thesis-errata.md).
// α_u < 0 for a left-handed image frame (thesis Tab. 3.1); α_v > 0 by convention.
struct Intrinsics5 {
  double alphaU = 0.0, alphaV = 0.0, skew = 0.0, uc = 0.0, vc = 0.0;

  Eigen::Matrix3d matrix() const;
  static Intrinsics5 fromMatrix(const Eigen::Matrix3d& c);  // c normalised so that c(2,2) = 1
  Eigen::Matrix<double, 5, 1> vector() const {
    return (Eigen::Matrix<double, 5, 1>() << alphaU, alphaV, skew, uc, vc).finished();
  }
};

// The gripper motions B_1i, i = 1..n (B_11 = I), from the recorded base_from_gripper.
std::vector<geometry::Rigid3> gripperMotionsFromFirst(
    const std::vector<geometry::Rigid3>& baseFromGripper);

}  // namespace hew::selfcalib
