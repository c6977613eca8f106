#include "selfcalib/Uniqueness.h"

#include "geometry/Rotation.h"

#include <Eigen/Eigenvalues>

#include <cmath>
#include <sstream>

namespace hew::selfcalib {

namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

std::string vec(const Eigen::Vector3d& v) {
  std::ostringstream s;
  s.precision(2);
  s << std::fixed << "(" << v.x() << ", " << v.y() << ", " << v.z() << ")";
  return s.str();
}

}  // namespace

bool UniquenessOptions::check(std::string* why) const {
  if (!(minAxisSpreadDeg >= 0.0 && minAxisSpreadDeg < 90.0)) {
    if (why) *why = "minAxisSpreadDeg must be in [0, 90)";
    return false;
  }
  if (!(minRotationDeg >= 0.0) || !(minPitchM >= 0.0)) {
    if (why) *why = "minRotationDeg and minPitchM must be non-negative";
    return false;
  }
  return true;
}

UniquenessReport analyseMotions(const std::vector<geometry::Rigid3>& motions,
                                const UniquenessOptions& o) {
  UniquenessReport r;
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  for (const auto& m : motions) {
    const geometry::AxisAngle aa = geometry::axisAngleFromRotation(m.rotation());
    r.largestRotationDeg = std::max(r.largestRotationDeg, aa.angle / kDeg);
    if (aa.angle < o.minRotationDeg * kDeg) continue;
    // ‖R − I‖ grows as 2 sin(θ/2): a motion constrains U (eq. 3.9) in proportion to it.
    const double w = std::pow(2.0 * std::sin(aa.angle / 2.0), 2);
    scatter += w * aa.axis * aa.axis.transpose();
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(scatter);  // ascending eigenvalues
  const Eigen::Vector3d ev = eig.eigenvalues();
  if (ev(2) > 0.0)
    r.axisSpreadDeg = 2.0 * std::atan(std::sqrt(std::max(ev(1), 0.0) / ev(2))) / kDeg;
  r.dominantAxis = eig.eigenvectors().col(2);
  r.missingAxis = eig.eigenvectors().col(0);
  r.axesDiffer = r.axisSpreadDeg >= o.minAxisSpreadDeg && ev(2) > 0.0;
  // (ii) over B_1i and every composition B_ij = B_1j B_1i⁻¹ (eq. 3.12 holds for any element).
  for (size_t i = 0; i < motions.size(); ++i)
    for (size_t j = i; j < motions.size(); ++j) {
      const geometry::Rigid3 m = (i == j) ? motions[i] : motions[j] * motions[i].inverse();
      const geometry::AxisAngle aa = geometry::axisAngleFromRotation(m.rotation());
      if (aa.angle < o.minRotationDeg * kDeg) continue;
      r.largestPitchM = std::max(r.largestPitchM, std::abs(m.translation().dot(aa.axis)));
    }
  r.pitchNonZero = r.largestPitchM >= o.minPitchM;
  return r;
}

Status checkUniqueness(const std::vector<geometry::Rigid3>& motions, const UniquenessOptions& o,
                       UniquenessReport* out) {
  const UniquenessReport r = analyseMotions(motions, o);
  if (out) *out = r;
  std::ostringstream s;
  s.precision(3);
  if (r.largestRotationDeg < o.minRotationDeg) {
    s << "uniqueness (thesis §3.4.1): no motion rotates the gripper more than "
      << r.largestRotationDeg
      << " deg: add at least two motions that rotate the gripper by 10 deg or more about different "
         "axes";
    return Status::degenerate(s.str());
  }
  if (!r.axesDiffer) {
    s << "uniqueness (thesis §3.4.1, condition i): the rotation axes of all motions are within "
      << r.axisSpreadDeg << " deg of each other (about " << vec(r.dominantAxis)
      << " in the gripper frame; parallel axes, planar or SCARA motions): add a motion that "
         "rotates the gripper about "
      << vec(r.missingAxis) << " by 10 deg or more";
    return Status::degenerate(s.str());
  }
  if (!r.pitchNonZero) {
    s << "uniqueness (thesis §3.4.1, condition ii): every motion's translation is orthogonal to "
         "its rotation axis "
         "(largest screw pitch |t·n| = "
      << r.largestPitchM * 1000.0 << " mm < " << o.minPitchM * 1000.0
      << " mm: planar motions, or rotations about one fixed point): add a motion that rotates "
         "about "
      << vec(r.dominantAxis) << " while translating the gripper along that axis by 5 cm or more";
    return Status::degenerate(s.str());
  }
  return Status::ok();
}

}  // namespace hew::selfcalib
