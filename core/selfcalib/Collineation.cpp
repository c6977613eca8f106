#include "selfcalib/Collineation.h"

#include <Eigen/SVD>
#include <ceres/ceres.h>

#include <cmath>

namespace hew::selfcalib {

namespace {

// Eq. 3.6 for one motion, scale-free: V/‖V‖ − sgn(⟨V, T⟩) T/‖T‖, 12 residuals.
struct Eq36Residual {
  Matrix34 n1, ni;
  Eigen::Matrix4d b;

  template <typename T>
  bool operator()(const T* y, T* residual) const {
    Eigen::Map<const Eigen::Matrix<T, 4, 4, Eigen::RowMajor>> Y(y);
    const Eigen::Matrix<T, 3, 4> v = n1.cast<T>() * Y * b.cast<T>();
    const Eigen::Matrix<T, 3, 4> t = ni.cast<T>() * Y;
    T dot = (v.array() * t.array()).sum();
    const T sign = dot < T(0) ? T(-1) : T(1);
    const Eigen::Matrix<T, 3, 4> r = v / v.norm() - sign * t / t.norm();
    for (int k = 0; k < 3; ++k)
      for (int l = 0; l < 4; ++l) residual[4 * k + l] = r(k, l);
    return true;
  }
};

std::vector<Matrix34> normalised(const std::vector<Matrix34>& cameras, const Eigen::Matrix3d& t) {
  std::vector<Matrix34> out;
  for (const auto& n : cameras) {
    Matrix34 m = t * n;
    out.push_back(m / m.norm());
  }
  return out;
}

Status checkInputs(const std::vector<Matrix34>& cameras,
                   const std::vector<geometry::Rigid3>& motions) {
  if (cameras.size() != motions.size())
    return Status::invalidInput("eq. 3.6 needs one robot motion per projective camera");
  if (cameras.size() < 3)
    return Status::degenerate("eq. 3.6 needs at least 3 robot positions (thesis §3.3)");
  for (const auto& n : cameras)
    if (!n.allFinite()) return Status::invalidInput("a projective camera N_i is not finite");
  return Status::ok();
}

}  // namespace

bool CollineationOptions::check(std::string* why) const {
  if (maxIterations < 0 || !(functionTolerance > 0.0) || !pixelNormalisation.allFinite() ||
      std::abs(pixelNormalisation.determinant()) < 1e-300) {
    if (why)
      *why =
          "collineation options: maxIterations >= 0, functionTolerance > 0, invertible "
          "normalisation";
    return false;
  }
  return true;
}

Expected<Eigen::Matrix4d> linearCollineation(const std::vector<Matrix34>& cameras,
                                             const std::vector<geometry::Rigid3>& motions,
                                             const Matrix34& mApprox,
                                             const CollineationOptions& o) {
  if (Status st = checkInputs(cameras, motions); !st) return st;
  const std::vector<Matrix34> n = normalised(cameras, o.pixelNormalisation);
  const int count = static_cast<int>(n.size());
  // Unknowns x = [vec(Y₁) row-major (16); μ_1..μ_n]; rows: N_i Y₁ − μ_i M̃ B_1i = 0 (§3.4.2).
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(Eigen::Index{12} * count, 16 + count);
  for (int i = 0; i < count; ++i) {
    Matrix34 target = o.pixelNormalisation * mApprox * motions[static_cast<size_t>(i)].matrix();
    target /= target.norm();
    for (int k = 0; k < 3; ++k)
      for (int l = 0; l < 4; ++l) {
        const int row = 12 * i + 4 * k + l;
        for (int m = 0; m < 4; ++m)
          a(row, 4 * m + l) = n[static_cast<size_t>(i)](k, m);  // (N Y)_kl = Σ_m N_km Y_ml
        a(row, 16 + i) = -target(k, l);
      }
  }
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(a, Eigen::ComputeFullV);
  const Eigen::VectorXd x = svd.matrixV().col(16 + count - 1);
  Eigen::Matrix4d y;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) y(r, c) = x(4 * r + c);
  if (!y.allFinite() || y.norm() < 1e-12)
    return Status::degenerate("the linear step of eq. 3.6 has no solution");
  return Eigen::Matrix4d(y / y.norm());
}

double collineationResidual(const std::vector<Matrix34>& cameras,
                            const std::vector<geometry::Rigid3>& motions, const Eigen::Matrix4d& y,
                            const Eigen::Matrix3d& normalisation) {
  const std::vector<Matrix34> n = normalised(cameras, normalisation);
  Eigen::Matrix<double, 4, 4, Eigen::RowMajor> yr = y;
  double sum = 0.0;
  int count = 0;
  for (size_t i = 1; i < n.size(); ++i) {
    Eq36Residual f{n[0], n[i], motions[i].matrix()};
    double r[12];
    f(yr.data(), r);
    for (double v : r) sum += v * v;
    count += 12;
  }
  return count ? std::sqrt(sum / count) : 0.0;
}

Expected<CollineationResult> solveCollineation(const std::vector<Matrix34>& cameras,
                                               const std::vector<geometry::Rigid3>& motions,
                                               const Matrix34& mApprox,
                                               const CollineationOptions& o) {
  if (std::string why; !o.check(&why)) return Status::invalidInput(why);
  auto linear = linearCollineation(cameras, motions, mApprox, o);
  if (!linear) return linear.status();
  CollineationResult out;
  out.linearEstimate = *linear;
  out.linearResidual = collineationResidual(cameras, motions, *linear, o.pixelNormalisation);
  const std::vector<Matrix34> n = normalised(cameras, o.pixelNormalisation);
  Eigen::Matrix<double, 4, 4, Eigen::RowMajor> y = *linear;
  ceres::Problem problem;
  for (size_t i = 1; i < n.size(); ++i)
    problem.AddResidualBlock(new ceres::AutoDiffCostFunction<Eq36Residual, 12, 16>(
                                 new Eq36Residual{n[0], n[i], motions[i].matrix()}),
                             nullptr, y.data());
  problem.SetManifold(y.data(), new ceres::SphereManifold<16>());  // Y₁ is defined up to scale
  ceres::Solver::Options so;
  so.linear_solver_type = ceres::DENSE_QR;
  so.max_num_iterations = o.maxIterations;
  so.function_tolerance = o.functionTolerance;
  so.gradient_tolerance = 1e-16;
  so.parameter_tolerance = 1e-16;
  ceres::Solver::Summary summary;
  ceres::Solve(so, &problem, &summary);
  if (!y.allFinite()) return Status::notConverged("the nonlinear step of eq. 3.6 diverged");
  out.projectiveFromGripper1 = Eigen::Matrix4d(y) / y.norm();
  out.finalResidual =
      collineationResidual(cameras, motions, out.projectiveFromGripper1, o.pixelNormalisation);
  out.iterations = static_cast<int>(summary.iterations.size());
  return out;
}

}  // namespace hew::selfcalib
