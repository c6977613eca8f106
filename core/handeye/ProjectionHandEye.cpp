#include "handeye/ProjectionHandEye.h"

#include "geometry/Rotation.h"

#include <Eigen/LU>

#include <cmath>

namespace hew::handeye {

Expected<Eigen::Matrix<double, 3, 4>> normalizeProjection(const Eigen::Matrix<double, 3, 4>& m) {
  if (!m.allFinite())
    return Status::invalidInput("the projection matrix contains NaN or infinite values");
  // Any scale (1e300·M, 1e-300·M): divide by the largest entry first, so that the norm below
  // neither overflows nor underflows.
  const double largest = m.cwiseAbs().maxCoeff();
  if (!(largest > 0)) return Status::invalidInput("the projection matrix is zero");
  const Eigen::Matrix<double, 3, 4> scaled = m / largest;
  const double norm = scaled.block<1, 3>(2, 0).norm();
  if (!(norm > 1e-12)) return Status::invalidInput("the projection matrix has (m31, m32, m33) = 0");
  Eigen::Matrix<double, 3, 4> out = scaled / norm;
  if (out(2, 3) < 0.0) out = -out;
  if (std::abs(out.block<3, 3>(0, 0).determinant()) < 1e-12)
    return Status::invalidInput("the 3x3 part of the projection matrix is singular");
  return out;
}

Expected<ProjectionHandEyeReport> solveProjectionHandEye(
    const std::vector<ProjectionSample>& samples, const HandEyeOptions& options) {
  if (options.setup != Setup::EyeInHand)
    return Status::invalidInput(
        "projection matrices (MY = M'YB) are supported for the eye-in-hand setup only");
  if (samples.empty()) return Status::invalidInput("no samples");
  std::vector<Eigen::Matrix<double, 3, 4>> m;
  for (const auto& s : samples) {
    auto n = normalizeProjection(s.projection);
    if (!n) return Status::invalidInput("sample " + s.id + ": " + n.status().message());
    m.push_back(*n);
  }
  ProjectionHandEyeReport out;
  out.firstSampleId = samples.front().id;
  const Eigen::Matrix3d n1Inverse = m.front().block<3, 3>(0, 0).inverse();
  std::vector<PoseSample> pseudo;
  for (size_t i = 0; i < samples.size(); ++i) {
    // T_i = A_1⁻¹ A_i: rotation N_1⁻¹N_i (a rotation up to noise, eq. 2.28 property 1).
    const Eigen::Matrix3d n = n1Inverse * m[i].block<3, 3>(0, 0);
    out.maxRotationDefect =
        std::max(out.maxRotationDefect, (n.transpose() * n - Eigen::Matrix3d::Identity()).norm());
    const Eigen::Vector3d tn = n1Inverse * (m[i].col(3) - m.front().col(3));
    pseudo.push_back(
        {samples[i].id, samples[i].baseFromGripper, Rigid3(geometry::projectToRotation(n), tn)});
  }
  auto report = solveHandEye(pseudo, options);
  if (!report) return report.status();
  if (out.maxRotationDefect > 0.05)
    report->diagnostics.warnings.push_back(
        "N1^-1 Ni deviates from a rotation by up to " + std::to_string(out.maxRotationDefect) +
        ": the projection matrices do not share one camera's intrinsics (zoom or focus changed?)");
  out.handEye = std::move(*report);
  for (const auto& r : out.handEye.results)
    out.targetFromGripper.push_back(r.handEye.inverse());  // X of AX = XB
  return out;
}

Line3 lineOfSightInGripper(const Eigen::Matrix<double, 3, 4>& m1, const Rigid3& targetFromGripper,
                           double u, double v) {
  // Eq. (2.14)–(2.15): the points of the calibration frame projecting to (u, v) satisfy
  // N x + n ∝ (u, v, 1): x = −N⁻¹n + s N⁻¹(u, v, 1).
  const Eigen::Matrix3d nInv = m1.block<3, 3>(0, 0).inverse();
  const Eigen::Vector3d centreInTarget = -nInv * m1.col(3);
  Eigen::Vector3d directionInTarget = nInv * Eigen::Vector3d(u, v, 1.0);
  directionInTarget.normalize();
  const Rigid3 gripperFromTarget = targetFromGripper.inverse();
  Line3 line;
  line.point = gripperFromTarget * centreInTarget;
  line.direction = gripperFromTarget.rotation() * directionInTarget;
  return line;
}

}  // namespace hew::handeye
