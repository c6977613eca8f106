#pragma once
// The honesty of a reported 1σ: how often the true error lies inside it, per axis.

#include "geometry/Rotation.h"
#include "handeye/HandEyeTypes.h"

#include <cmath>

namespace hew::study::detail {

// Counts the 6 components (3 rotation, 3 translation) of the error of `estimate` against
// `truth`, in the tangent space the uncertainty is reported in (R = Exp(ω) R̂, t = t̂ + δt),
// that lie within their 1σ. Nothing when no uncertainty was reported.
inline void addCoverage(const handeye::Uncertainty& u, const geometry::Rigid3& estimate,
                        const geometry::Rigid3& truth, int* hits, int* total) {
  if (!u.available) return;
  const Eigen::Vector3d w =
      geometry::rotationVectorFromRotation(truth.rotation() * estimate.rotation().transpose());
  const Eigen::Vector3d dt = truth.translation() - estimate.translation();
  for (int k = 0; k < 6; ++k) {
    const double e = k < 3 ? w(k) : dt(k - 3);
    *hits += std::abs(e) <= std::sqrt(u.covariance(k, k)) ? 1 : 0;
    ++*total;
  }
}

}  // namespace hew::study::detail
