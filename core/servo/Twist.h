#pragma once
// The gripper twist of thesis §5.4, T_O = (V_O, Ω_O): translation velocity of the gripper
// origin and angular velocity, both expressed in the gripper frame; the camera is fixed.
// Θ (eq. 5.7–5.8) carries it to the camera frame, and §5.7 applies it as an incremental
// displacement over one sampling period.

#include "geometry/Rigid3.h"

#include <Eigen/Core>

namespace hew::servo {

// (V_O [m/s]; Ω_O [rad/s]), gripper frame.
using Twist = Eigen::Matrix<double, 6, 1>;
using Matrix6d = Eigen::Matrix<double, 6, 6>;

// Θ of eq. 5.8: (V_C, Ω_C) = Θ T_O with Θ = [R, −R S(−Rᵀt); 0, R] = [R, S(t) R; 0, R],
// (R, t) = camera_from_gripper. V_C is the velocity (camera frame) of the point of the
// moving gripper that coincides with the camera origin, so V_Bj = V_C + Ω_C × CB_j.
Matrix6d twistToCamera(const geometry::Rigid3& cameraFromGripper);

// §5.7: L_{k+1} = L_k [R_d, V_O t_e; 0ᵀ, 1] with L = camera_from_gripper and
// R_d = Rodrigues(Ω_O/‖Ω_O‖, ‖Ω_O‖ t_e).
geometry::Rigid3 moveByTwist(const geometry::Rigid3& cameraFromGripper, const Twist& twistInGripper,
                             double periodS);

}  // namespace hew::servo
