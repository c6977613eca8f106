#pragma once
// Interaction matrices (image Jacobians) of thesis §5.4 in the object-motion form: the
// camera is fixed, the gripper moves with the twist T_O (servo/Twist.h), and ṡ = J T_O.
// Every matrix is the camera-frame rows of eq. 5.12 / 5.18 / 5.26–5.27 composed with Θ of
// eq. 5.8 built from camera_from_gripper. The opposite sign of the usual camera-motion form.
// Lens distortion is not modelled (the thesis' pinhole eq. 5.9–5.10).

#include "geometry/Rigid3.h"
#include "pose/PinholeIntrinsics.h"
#include "servo/Twist.h"

#include <Eigen/Core>

#include <vector>

namespace hew::servo {

using Matrix26d = Eigen::Matrix<double, 2, 6>;
using Matrix46d = Eigen::Matrix<double, 4, 6>;

// Eq. 5.12 without Θ: pixel rates of a point at pointInCamera under the camera-frame
// object twist (V_C, Ω_C).
Matrix26d pointRowsInCamera(const Eigen::Vector3d& pointInCamera, double alphaU, double alphaV);

// Eq. 5.14: J(B_j), pixels (u, v) of a gripper point against T_O.
Matrix26d pointJacobianPixel(const geometry::Rigid3& cameraFromGripper,
                             const Eigen::Vector3d& pointInGripper,
                             const pose::PinholeIntrinsics& intrinsics);
// Eq. 5.18: J_N(B_j), normalised coordinates (X, Y) = (x/z, y/z) against T_O.
Matrix26d pointJacobianNormalised(const geometry::Rigid3& cameraFromGripper,
                                  const Eigen::Vector3d& pointInGripper);
// The n points stacked (2n × 6), in the order of s = (u_1 v_1 … u_n v_n) (§5.4.1).
Eigen::MatrixXd pointsJacobianPixel(const geometry::Rigid3& cameraFromGripper,
                                    const std::vector<Eigen::Vector3d>& pointsInGripper,
                                    const pose::PinholeIntrinsics& intrinsics);
Eigen::MatrixXd pointsJacobianNormalised(const geometry::Rigid3& cameraFromGripper,
                                         const std::vector<Eigen::Vector3d>& pointsInGripper);

// Segments (§5.4.2). (u_g, v_g, l, α): midpoint, length and α = arctan(Δu/Δv) with
// Δu = u_1 − u_2, Δv = v_1 − v_2 (computed with atan2(Δu, Δv)); the thesis prints
// arctan(u_1 − u_2)/(v_1 − v_2) (thesis erratum E7, docs/thesis-errata.md).
Eigen::Vector4d segmentFeatures(const Eigen::Vector2d& b1Px, const Eigen::Vector2d& b2Px);
// [J_u1; J_v1; J_u2; J_v2] from eq. 5.14.
Matrix46d segmentEndpointJacobian(const geometry::Rigid3& cameraFromGripper,
                                  const Eigen::Vector3d& b1InGripper,
                                  const Eigen::Vector3d& b2InGripper,
                                  const pose::PinholeIntrinsics& intrinsics);
// [J_ug; J_vg; J_l; J_α] = chain-rule matrix of §5.4.2 × the endpoint rows.
Matrix46d segmentJacobian(const geometry::Rigid3& cameraFromGripper,
                          const Eigen::Vector3d& b1InGripper, const Eigen::Vector3d& b2InGripper,
                          const pose::PinholeIntrinsics& intrinsics);

// A 3D line fixed on the gripper (§5.4.3): a point and a direction, gripper frame. Its
// direction orients the image line, which fixes the sign of ρ.
struct GripperLine {
  Eigen::Vector3d pointInGripper = Eigen::Vector3d::Zero();
  Eigen::Vector3d directionInGripper = Eigen::Vector3d::UnitX();
};

// (θ, ρ) of the image line X cos θ + Y sin θ − ρ = 0 in normalised coordinates (eq. 5.21):
// A, B, C from the normal of the interpretation plane, θ = atan2(B, A), ρ = −C/√(A² + B²).
// The printed θ = arctan(B/A) fails for A < 0 (thesis erratum E8, docs/thesis-errata.md).
Eigen::Vector2d lineFeatures(const geometry::Rigid3& cameraFromGripper, const GripperLine& line);
// Eq. 5.26–5.27: J(δ), rows (θ, ρ) against T_O; λ_θ, λ_ρ from a plane through the line
// that misses the camera centre (d_i ≠ 0, eq. 5.23).
Matrix26d lineJacobian(const geometry::Rigid3& cameraFromGripper, const GripperLine& line);

}  // namespace hew::servo
