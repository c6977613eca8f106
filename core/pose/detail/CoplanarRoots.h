#pragma once
// Section 4.5.3: the two (λ, μ) with I = I₀ + λu, J = J₀ + μu that satisfy the constraints of
// the projection. Paraperspective: ‖I_p‖²(1 + y0²) = ‖J_p‖²(1 + x0²) and
// (1 + x0²) I_p·J_p = x0 y0 ‖I_p‖², which give the biquadratic A λ⁴ + B λ² + C = 0 of
// eq. (4.36). The first replaces the printed (1 + y0²) I_p·J_p = x0 y0 ‖J_p‖², which is empty
// when x0 y0 = 0 (thesis erratum E5, docs/thesis-errata.md). Weak perspective ([ODD93]):
// ‖I‖ = ‖J‖, I·J = 0, the same with x0 = y0 = 0.
// A < 0 and C ≥ 0, so t = λ² has exactly one non-negative root: two opposite λ, two poses.

#include <Eigen/Core>

namespace hew::pose::detail {

struct PlaneRoots {
  double lambda[2];
  double mu[2];
};

PlaneRoots coplanarRoots(double x0, double y0, const Eigen::Vector3d& i0,
                         const Eigen::Vector3d& j0);

}  // namespace hew::pose::detail
