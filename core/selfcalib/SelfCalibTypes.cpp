#include "selfcalib/SelfCalibTypes.h"

namespace hew::selfcalib {

Eigen::Matrix3d Intrinsics5::matrix() const {
  Eigen::Matrix3d c;
  c << alphaU, skew, uc, 0.0, alphaV, vc, 0.0, 0.0, 1.0;
  return c;
}

Intrinsics5 Intrinsics5::fromMatrix(const Eigen::Matrix3d& c) {
  const Eigen::Matrix3d n = c / c(2, 2);
  return {n(0, 0), n(1, 1), n(0, 1), n(0, 2), n(1, 2)};
}

std::vector<geometry::Rigid3> gripperMotionsFromFirst(
    const std::vector<geometry::Rigid3>& baseFromGripper) {
  std::vector<geometry::Rigid3> out;
  out.reserve(baseFromGripper.size());
  for (const auto& b : baseFromGripper)
    out.push_back(b.inverse() * baseFromGripper.front());  // B_1i = B_i⁻¹ B_1
  return out;
}

}  // namespace hew::selfcalib
