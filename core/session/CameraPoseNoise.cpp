#include "session/CameraPoseNoise.h"

#include "geometry/Rotation.h"

#include <Eigen/Cholesky>

#include <cmath>

namespace hew::session {

namespace {

// Σ J_kᵀ J_k of the corners of one image (pinhole Jacobian; distortion changes it little).
handeye::Matrix6d information(const targets::TargetDetection& d, const geometry::Rigid3& pose,
                              const camera::CameraIntrinsics& k) {
  handeye::Matrix6d info = handeye::Matrix6d::Zero();
  for (const auto& p : d.objectPoints) {
    const Eigen::Vector3d rp = pose.rotation() * p;
    const Eigen::Vector3d x = rp + pose.translation();
    if (!(x.z() > 1e-9)) continue;
    Eigen::Matrix<double, 2, 3> proj;
    proj << k.fx / x.z(), k.skew / x.z(), -(k.fx * x.x() + k.skew * x.y()) / (x.z() * x.z()), 0.0,
        k.fy / x.z(), -k.fy * x.y() / (x.z() * x.z());
    Eigen::Matrix<double, 2, 6> j;
    j.leftCols<3>() = -proj * geometry::skew(rp);  // Exp(φ) R p ≈ R p − [R p]× φ
    j.rightCols<3>() = proj;
    info.noalias() += j.transpose() * j;
  }
  return info;
}

}  // namespace

std::optional<CameraPoseNoise> cameraPoseNoise(const Session& s) {
  if (!s.camera) return std::nullopt;
  CameraPoseNoise out;
  double sum2 = 0.0, dof = 0.0;
  for (const auto& x : s.samples) {
    if (x.state != SampleState::Detected || !x.pose) continue;
    if (x.pose->source != "estimated" || !x.detection || !x.detection->found ||
        x.detection->objectPoints.size() < 4 || x.pose->residualsPx.empty())
      return std::nullopt;
    const handeye::Matrix6d info =
        information(*x.detection, x.pose->cameraFromTarget, s.camera->intrinsics);
    const Eigen::LDLT<handeye::Matrix6d> ldlt(info);
    handeye::Matrix6d cov = ldlt.solve(handeye::Matrix6d::Identity());
    if (ldlt.info() != Eigen::Success || !cov.allFinite()) return std::nullopt;
    out.covarianceAtOnePx.push_back(0.5 * (cov + cov.transpose()));
    for (const auto& r : x.pose->residualsPx) sum2 += r.squaredNorm();
    dof += 2.0 * static_cast<double>(x.pose->residualsPx.size()) - 6.0;
    out.points += x.pose->residualsPx.size();
  }
  if (out.covarianceAtOnePx.empty() || !(dof > 0.0)) return std::nullopt;
  out.cornerSigmaPx = std::max(1e-3, std::sqrt(sum2 / dof));
  return out;
}

}  // namespace hew::session
