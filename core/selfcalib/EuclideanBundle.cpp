#include "selfcalib/EuclideanBundle.h"

#include "geometry/Rotation.h"

#include <Eigen/Geometry>
#include <ceres/ceres.h>
#include <ceres/rotation.h>

#include <array>
#include <cmath>

namespace hew::selfcalib {

namespace {

// Blocks: intrinsics [α_u, α_v, s, u_c, v_c], quaternion (x, y, z, w), translation, point,
// robot correction Δ_i = [ω (rotation vector), τ]. Residuals in units of σ_px.
struct Reprojection {
  Eigen::Vector2d pixel;
  Eigen::Matrix3d rB;
  Eigen::Vector3d tB;
  double sigma;

  template <typename T>
  bool operator()(const T* k, const T* q, const T* t, const T* p, const T* d, T* r) const {
    const Eigen::Matrix<T, 3, 1> pg =
        rB.cast<T>() * Eigen::Map<const Eigen::Matrix<T, 3, 1>>(p) + tB.cast<T>();
    // Δ⁻¹ p = R_ωᵀ (p − τ)
    const T minusOmega[3] = {-d[0], -d[1], -d[2]};
    const T shifted[3] = {pg(0) - d[3], pg(1) - d[4], pg(2) - d[5]};
    T corrected[3];
    ceres::AngleAxisRotatePoint(minusOmega, shifted, corrected);
    const Eigen::Quaternion<T> quat(q[3], q[0], q[1], q[2]);
    const Eigen::Matrix<T, 3, 1> pc = quat * Eigen::Map<const Eigen::Matrix<T, 3, 1>>(corrected) +
                                      Eigen::Map<const Eigen::Matrix<T, 3, 1>>(t);
    const T x = pc(0) / pc(2), y = pc(1) / pc(2);
    r[0] = (k[0] * x + k[2] * y + k[3] - T(pixel.x())) / sigma;  // eq. 3.2
    r[1] = (k[1] * y + k[4] - T(pixel.y())) / sigma;
    return true;
  }
};

struct RobotPrior {
  double sigmaRot, sigmaTrans;
  template <typename T>
  bool operator()(const T* d, T* r) const {
    for (int k = 0; k < 3; ++k) r[k] = d[k] / sigmaRot;
    for (int k = 3; k < 6; ++k) r[k] = d[k] / sigmaTrans;
    return true;
  }
};

}  // namespace

bool BundleOptions::check(std::string* why) const {
  if (maxIterations < 0 || huberPx < 0.0 || !(pixelSigma > 0.0) || robotRotationSigmaDeg < 0.0 ||
      robotTranslationSigmaM < 0.0 ||
      ((robotRotationSigmaDeg > 0.0) != (robotTranslationSigmaM > 0.0))) {
    if (why)
      *why =
          "bundle options: maxIterations >= 0, huberPx >= 0, pixelSigma > 0, both robot sigmas 0 "
          "or both > 0";
    return false;
  }
  return true;
}

Eigen::Vector2d projectGripperPoint(const Intrinsics5& c, const geometry::Rigid3& x,
                                    const geometry::Rigid3& b, const Eigen::Vector3d& p) {
  const Eigen::Vector3d h = c.matrix() * (x * (b * p));
  return h.head<2>() / h.z();
}

std::vector<double> perImageRms(const TrackSet& tracks,
                                const std::vector<geometry::Rigid3>& motions, const Intrinsics5& c,
                                const geometry::Rigid3& x,
                                const std::vector<Eigen::Vector3d>& points, double* overall) {
  std::vector<double> sum(static_cast<size_t>(tracks.imageCount), 0.0);
  std::vector<int> count(sum.size(), 0);
  for (size_t j = 0; j < tracks.tracks.size(); ++j) {
    const Track& t = tracks.tracks[j];
    for (size_t o = 0; o < t.images.size(); ++o) {
      const auto i = static_cast<size_t>(t.images[o]);
      sum[i] += (projectGripperPoint(c, x, motions[i], points[j]) - t.pixels[o]).squaredNorm();
      ++count[i];
    }
  }
  double total = 0.0;
  int n = 0;
  std::vector<double> out;
  for (size_t i = 0; i < sum.size(); ++i) {
    total += sum[i];
    n += count[i];
    out.push_back(count[i] ? std::sqrt(sum[i] / count[i]) : 0.0);
  }
  if (overall) *overall = n ? std::sqrt(total / n) : 0.0;
  return out;
}

Expected<BundleResult> euclideanBundle(const TrackSet& tracks,
                                       const std::vector<geometry::Rigid3>& motions,
                                       const Intrinsics5& c0, const geometry::Rigid3& x0,
                                       const std::vector<Eigen::Vector3d>& points0,
                                       const BundleOptions& o) {
  if (std::string why; !o.check(&why)) return Status::invalidInput(why);
  if (points0.size() != tracks.tracks.size() ||
      motions.size() != static_cast<size_t>(tracks.imageCount))
    return Status::invalidInput("bundle: one point per track and one motion per image are needed");
  BundleResult out;
  perImageRms(tracks, motions, c0, x0, points0, &out.rmsBeforePx);
  double k[5] = {c0.alphaU, c0.alphaV, c0.skew, c0.uc, c0.vc};
  const Eigen::Quaterniond q0(x0.rotation());
  double q[4] = {q0.x(), q0.y(), q0.z(), q0.w()};
  Eigen::Vector3d t = x0.translation();
  std::vector<Eigen::Vector3d> points = points0;
  std::vector<std::array<double, 6>> corrections(motions.size(),
                                                 std::array<double, 6>{0, 0, 0, 0, 0, 0});
  const bool robotNoise = o.robotRotationSigmaDeg > 0.0;
  ceres::Problem problem;
  int observations = 0;
  for (size_t j = 0; j < tracks.tracks.size(); ++j) {
    const Track& tr = tracks.tracks[j];
    for (size_t oi = 0; oi < tr.images.size(); ++oi) {
      const geometry::Rigid3& b = motions[static_cast<size_t>(tr.images[oi])];
      auto* cost = new ceres::AutoDiffCostFunction<Reprojection, 2, 5, 4, 3, 3, 6>(
          new Reprojection{tr.pixels[oi], b.rotation(), b.translation(), o.pixelSigma});
      problem.AddResidualBlock(
          cost, o.huberPx > 0 ? new ceres::HuberLoss(o.huberPx / o.pixelSigma) : nullptr, k, q,
          t.data(), points[j].data(), corrections[static_cast<size_t>(tr.images[oi])].data());
      ++observations;
    }
  }
  problem.SetManifold(q, new ceres::EigenQuaternionManifold());
  for (size_t i = 0; i < corrections.size(); ++i) {
    if (!problem.HasParameterBlock(corrections[i].data())) continue;
    if (!robotNoise || i == 0) {
      problem.SetParameterBlockConstant(corrections[i].data());  // Δ_1 = I: absorbed by the points
      continue;
    }
    problem.AddResidualBlock(
        new ceres::AutoDiffCostFunction<RobotPrior, 6, 6>(new RobotPrior{
            o.robotRotationSigmaDeg * 3.14159265358979323846 / 180.0, o.robotTranslationSigmaM}),
        nullptr, corrections[i].data());
  }
  if (!o.refineSkew) problem.SetManifold(k, new ceres::SubsetManifold(5, {2}));
  ceres::Solver::Options so;
  so.linear_solver_type = ceres::SPARSE_SCHUR;
  so.max_num_iterations = o.maxIterations;
  so.function_tolerance = 1e-12;
  so.gradient_tolerance = 1e-14;
  so.parameter_tolerance = 1e-12;
  ceres::Solver::Summary summary;
  ceres::Solve(so, &problem, &summary);
  if (!summary.IsSolutionUsable())
    return Status::notConverged("the Euclidean bundle failed: " + summary.message);
  out.intrinsics = {k[0], k[1], k[2], k[3], k[4]};
  out.cameraFromGripper = geometry::Rigid3(
      Eigen::Quaterniond(q[3], q[0], q[1], q[2]).normalized().toRotationMatrix(), t);
  out.pointsInGripper = points;
  std::vector<geometry::Rigid3> corrected;
  for (size_t i = 0; i < motions.size(); ++i) {
    const auto& d = corrections[i];
    const geometry::Rigid3 delta(geometry::rotationFromRotationVector({d[0], d[1], d[2]}),
                                 {d[3], d[4], d[5]});
    out.robotCorrections.push_back(delta);
    corrected.push_back(delta.inverse() * motions[i]);
  }
  out.perImageRmsPx = perImageRms(tracks, corrected, out.intrinsics, out.cameraFromGripper, points,
                                  &out.rmsAfterPx);
  out.iterations = static_cast<int>(summary.iterations.size());
  if (o.computeCovariance) {
    ceres::Covariance::Options co;
    co.algorithm_type = ceres::SPARSE_QR;
    ceres::Covariance cov(co);
    const std::vector<const double*> blocks = {k, q, t.data()};
    if (cov.Compute(blocks, &problem)) {
      const int kT = o.refineSkew ? 5 : 4;
      Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> m(kT + 6, kT + 6);
      if (cov.GetCovarianceMatrixInTangentSpace(blocks, m.data())) {
        // Tangent → (α_u, α_v, s, u_c, v_c, rotation rad, translation m). EigenQuaternionManifold:
        // q ⊞ δ = [cos|δ|, sin|δ| δ/|δ|] ⊗ q, a rotation of 2|δ|.
        Eigen::MatrixXd j = Eigen::MatrixXd::Zero(11, kT + 6);
        for (int a = 0, b = 0; a < 5; ++a)
          if (o.refineSkew || a != 2) j(a, b++) = 1.0;
        j.block<3, 3>(5, kT) = 2.0 * Eigen::Matrix3d::Identity();
        j.block<3, 3>(8, kT + 3) = Eigen::Matrix3d::Identity();
        const int dof = 2 * observations - summary.num_effective_parameters;
        // Residuals are in σ_px units: scale by the measured variance of unit weight.
        const double sigma2 = dof > 0 ? 2.0 * summary.final_cost / dof : 0.0;
        out.covariance = sigma2 * j * m * j.transpose();
        out.covarianceOk = true;
      }
    }
  }
  return out;
}

}  // namespace hew::selfcalib
