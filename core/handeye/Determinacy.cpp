#include "handeye/detail/Determinacy.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <vector>

namespace hew::handeye::detail {

namespace {

constexpr double kPi = 3.14159265358979323846;

// 1.4826 · median |θ_A − θ_B| over the motions whose angle is neither near 0 (the angle of a
// noisy small rotation is biased up) nor near π (it folds back); all motions when none is.
double robustAngleNoise(const RotationTranslationProblem& pr) {
  std::vector<double> mismatch, all;
  mismatch.reserve(pr.size());
  for (size_t i = 0; i < pr.size(); ++i) {
    const double d = std::abs(pr.angleK[i] - pr.angleV[i]);
    all.push_back(d);
    const double lo = std::min(pr.angleK[i], pr.angleV[i]);
    const double hi = std::max(pr.angleK[i], pr.angleV[i]);
    if (lo > 1.0 * kPi / 180.0 && hi < 170.0 * kPi / 180.0) mismatch.push_back(d);
  }
  std::vector<double>& use = mismatch.empty() ? all : mismatch;
  if (use.empty()) return 0.0;
  const auto mid = use.begin() + static_cast<std::ptrdiff_t>(use.size() / 2);
  std::nth_element(use.begin(), mid, use.end());
  return 1.4826 * *mid;
}

Eigen::Matrix3d weightedScatter(const std::vector<Eigen::Vector3d>& axes,
                                const RotationTranslationProblem& pr) {
  Eigen::Matrix3d s = Eigen::Matrix3d::Zero();
  for (size_t i = 0; i < pr.size(); ++i) {
    const double w = 2.0 * std::sin(0.25 * (pr.angleK[i] + pr.angleV[i]));  // 2 sin(θ̄/2)
    s += (w * w) * axes[i] * axes[i].transpose();
  }
  return s;
}

}  // namespace

RotationDeterminacy rotationDeterminacy(const RotationTranslationProblem& pr, size_t sampleCount,
                                        double noiseFloorRad) {
  RotationDeterminacy d;
  const size_t m = pr.size();
  if (m == 0) return d;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(weightedScatter(pr.v, pr));
  const Eigen::Vector3d lambda = es.eigenvalues().cwiseMax(0.0);  // ascending
  const double l1 = lambda(2), l2 = lambda(1), l3 = lambda(0);
  for (int k = 0; k < 3; ++k)
    d.weightedAxisSingularValues(k) = std::sqrt(lambda(2 - k) / static_cast<double>(m));
  if (l1 > 0.0) d.weightedAxisSpreadRad = 2.0 * std::atan(std::sqrt(l2 / l1));
  d.commonAxisGripper = es.eigenvectors().col(2);
  Eigen::Index largest = 0;  // a readable sign: the largest component positive
  d.commonAxisGripper.cwiseAbs().maxCoeff(&largest);
  if (d.commonAxisGripper(largest) < 0.0) d.commonAxisGripper = -d.commonAxisGripper;

  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> ea(weightedScatter(pr.vPrime, pr));
  d.commonAxisCamera = ea.eigenvectors().col(2);
  double agree = 0.0;  // the sign that maps the gripper's common axis onto the camera's
  for (size_t i = 0; i < m; ++i)
    agree += pr.weight.empty() ? 0.0
                               : pr.weight[i] * pr.v[i].dot(d.commonAxisGripper) *
                                     pr.vPrime[i].dot(d.commonAxisCamera);
  if (agree < 0.0) d.commonAxisCamera = -d.commonAxisCamera;

  const double estimated = robustAngleNoise(pr);
  d.noiseAtFloor = !(estimated >= noiseFloorRad);
  d.rotationNoiseRad = d.noiseAtFloor ? noiseFloorRad : estimated;
  const double sigma2 = d.rotationNoiseRad * d.rotationNoiseRad;
  const double independent =
      static_cast<double>(std::max<size_t>(sampleCount, 2) - 1) / static_cast<double>(m);
  const double information = std::min(independent, 1.0) * (l2 + l3);
  d.leastDeterminedSigmaRad =
      information > 0.0 && sigma2 > 0.0 ? std::sqrt(sigma2 / information) : kPi;
  d.axisConditioning = l2 + l3 > 0.0 ? std::sqrt((l1 + l2) / (l2 + l3)) : 1e300;
  d.spreadOverNoise =
      sigma2 > 0.0 ? std::sqrt((l2 + l3) / (2.0 * static_cast<double>(m) * sigma2)) : 1e300;
  return d;
}

}  // namespace hew::handeye::detail
