#pragma once
// The uniqueness condition of eq. 3.6 (thesis §3.4.1, eq. 3.7–3.12). Y₁ is unique (up to
// scale) when no U ≠ I commutes with every motion B_1i. Sufficient: (i) two motions with
// different rotation axes, and (ii) one motion whose translation is not orthogonal to its
// axis (screw pitch t·n ≠ 0). Not necessary, although §3.5 says so (thesis erratum E4,
// docs/thesis-errata.md). Both are judged on what the data determine: the axes weighted
// by how much each motion rotates, and the largest pitch among the motions and their
// compositions B_ij = B_1j B_1i⁻¹ (in the same group, so the argument of §3.4.1 holds).

#include "base/Status.h"
#include "geometry/Rigid3.h"

#include <string>
#include <vector>

namespace hew::selfcalib {

struct UniquenessOptions {
  double minAxisSpreadDeg = 5.0;  // (i): the weighted axes must span more than this
  double minRotationDeg = 2.0;    // a motion rotating less than this has no usable axis
  double minPitchM = 0.002;       // (ii): the largest |t·n| must reach this

  bool check(std::string* why) const;
};

struct UniquenessReport {
  double axisSpreadDeg =
      0.0;  // 2 atan √(σ₂/σ₁) of Σ w n nᵀ, w = (2 sin θ/2)²: two equal motions → their angle
  double largestPitchM = 0.0;  // max |t·n| over B_1i and B_ij
  double largestRotationDeg = 0.0;
  Eigen::Vector3d dominantAxis = Eigen::Vector3d::UnitZ();  // gripper frame
  Eigen::Vector3d missingAxis = Eigen::Vector3d::UnitX();   // the direction least rotated about
  bool axesDiffer = false, pitchNonZero = false;
};

UniquenessReport analyseMotions(const std::vector<geometry::Rigid3>& gripperMotions,
                                const UniquenessOptions& options);

// Ok, or Degenerate with a message that names the motion to add. `gripperMotions` are B_1i
// (the identity B_11 may be included).
Status checkUniqueness(const std::vector<geometry::Rigid3>& gripperMotions,
                       const UniquenessOptions& options, UniquenessReport* report = nullptr);

}  // namespace hew::selfcalib
