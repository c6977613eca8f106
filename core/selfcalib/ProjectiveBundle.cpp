#include "selfcalib/ProjectiveBundle.h"

#include <Eigen/SVD>
#include <ceres/ceres.h>

#include <cmath>
#include <cstddef>

namespace hew::selfcalib {

namespace {

struct ProjectiveResidual {
  Eigen::Vector2d q;  // normalised coordinates
  template <typename T>
  bool operator()(const T* n, const T* s, T* r) const {
    T h[3];
    for (std::ptrdiff_t k = 0; k < 3; ++k)
      h[k] = n[4 * k] * s[0] + n[4 * k + 1] * s[1] + n[4 * k + 2] * s[2] + n[4 * k + 3] * s[3];
    r[0] = h[0] / h[2] - T(q.x());
    r[1] = h[1] / h[2] - T(q.y());
    return true;
  }
};

Eigen::Vector2d apply(const Eigen::Matrix3d& t, const Eigen::Vector2d& p) {
  return (t * p.homogeneous()).hnormalized();
}

// Linear triangulation of one track from the cameras (normalised coordinates).
Eigen::Vector4d triangulate(const std::vector<Matrix34>& cameras, const Track& t,
                            const Eigen::Matrix3d& norm) {
  Eigen::MatrixXd a(2 * t.images.size(), 4);
  for (size_t o = 0; o < t.images.size(); ++o) {
    const Matrix34& n = cameras[static_cast<size_t>(t.images[o])];
    const Eigen::Vector2d q = apply(norm, t.pixels[o]);
    a.row(2 * o) = q.x() * n.row(2) - n.row(0);
    a.row(2 * o + 1) = q.y() * n.row(2) - n.row(1);
  }
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(a, Eigen::ComputeFullV);
  return svd.matrixV().col(3);
}

// Rank-4 factorisation of the rescaled measurement matrix, depths re-estimated (Sturm–Triggs).
void sturmTriggs(const std::vector<std::vector<Eigen::Vector2d>>& q, int iterations,
                 std::vector<Matrix34>* cameras, std::vector<Eigen::Vector4d>* points) {
  const int n = static_cast<int>(q.size()), k = static_cast<int>(q.front().size());
  Eigen::MatrixXd depth = Eigen::MatrixXd::Ones(n, k);
  Eigen::MatrixXd p4, s4;
  for (int it = 0; it < iterations; ++it) {
    // Balance the depths: unit row norms and unit column norms (a few alternations).
    for (int pass = 0; pass < 3; ++pass) {
      for (int j = 0; j < k; ++j)
        depth.col(j) /= depth.col(j).norm() / std::sqrt(static_cast<double>(n));
      for (int i = 0; i < n; ++i)
        depth.row(i) /= depth.row(i).norm() / std::sqrt(static_cast<double>(k));
    }
    Eigen::MatrixXd w(3 * n, k);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < k; ++j)
        w.block<3, 1>(Eigen::Index{3} * i, j) =
            depth(i, j) * q[static_cast<size_t>(i)][static_cast<size_t>(j)].homogeneous();
    Eigen::BDCSVD<Eigen::MatrixXd> svd(w, Eigen::ComputeThinU | Eigen::ComputeThinV);
    p4 = svd.matrixU().leftCols(4) * svd.singularValues().head(4).asDiagonal();
    s4 = svd.matrixV().leftCols(4).transpose();
    const Eigen::MatrixXd fit = p4 * s4;
    for (int i = 0; i < n; ++i) depth.row(i) = fit.row(3 * i + 2);
  }
  cameras->clear();
  points->clear();
  for (int i = 0; i < n; ++i) cameras->push_back(p4.middleRows(Eigen::Index{3} * i, 3));
  for (int j = 0; j < k; ++j) points->push_back(s4.col(j));
}

}  // namespace

bool ProjectiveOptions::check(std::string* why) const {
  if (factorisationIterations < 1 || bundleIterations < 0 || minCompleteTracks < 6 ||
      huberPx < 0.0) {
    if (why)
      *why =
          "projective options: factorisationIterations >= 1, bundleIterations >= 0, "
          "minCompleteTracks >= 6";
    return false;
  }
  return true;
}

Eigen::Matrix3d hartleyNormalisation(const TrackSet& tracks) {
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  int count = 0;
  for (const auto& t : tracks.tracks)
    for (const auto& p : t.pixels) mean += p, ++count;
  if (count == 0) return Eigen::Matrix3d::Identity();
  mean /= count;
  double dist = 0.0;
  for (const auto& t : tracks.tracks)
    for (const auto& p : t.pixels) dist += (p - mean).norm();
  const double s = dist > 0 ? std::sqrt(2.0) * count / dist : 1.0;
  Eigen::Matrix3d m;
  m << s, 0, -s * mean.x(), 0, s, -s * mean.y(), 0, 0, 1;
  return m;
}

double projectiveRmsPx(const TrackSet& tracks, const ProjectiveReconstruction& r) {
  double sum = 0.0;
  int count = 0;
  for (size_t j = 0; j < tracks.tracks.size(); ++j)
    for (size_t o = 0; o < tracks.tracks[j].images.size(); ++o) {
      const Eigen::Vector3d h =
          r.cameras[static_cast<size_t>(tracks.tracks[j].images[o])] * r.points[j];
      sum += (h.head<2>() / h.z() - tracks.tracks[j].pixels[o]).squaredNorm();
      ++count;
    }
  return count ? std::sqrt(sum / count) : 0.0;
}

Expected<ProjectiveReconstruction> factoriseProjective(const TrackSet& tracks,
                                                       const ProjectiveOptions& o) {
  const Eigen::Matrix3d norm = hartleyNormalisation(tracks);
  std::vector<std::vector<Eigen::Vector2d>> q(static_cast<size_t>(tracks.imageCount));
  for (const auto& t : tracks.tracks) {
    if (static_cast<int>(t.images.size()) != tracks.imageCount) continue;
    for (size_t oi = 0; oi < t.images.size(); ++oi)
      q[static_cast<size_t>(t.images[oi])].push_back(apply(norm, t.pixels[oi]));
  }
  if (q.empty() || static_cast<int>(q.front().size()) < o.minCompleteTracks)
    return Status::degenerate("the projective factorisation needs at least " +
                              std::to_string(o.minCompleteTracks) +
                              " points seen in every image (found " +
                              std::to_string(q.empty() ? 0 : q.front().size()) + ")");
  ProjectiveReconstruction r;
  std::vector<Eigen::Vector4d> complete;
  sturmTriggs(q, o.factorisationIterations, &r.cameras, &complete);
  for (const auto& t : tracks.tracks) r.points.push_back(triangulate(r.cameras, t, norm));
  const Eigen::Matrix3d denorm = norm.inverse();
  for (auto& n : r.cameras) n = denorm * n;
  r.rmsPx = projectiveRmsPx(tracks, r);
  return r;
}

Expected<ProjectiveReconstruction> projectiveBundle(const TrackSet& tracks,
                                                    const ProjectiveReconstruction& start,
                                                    const ProjectiveOptions& o) {
  const Eigen::Matrix3d norm = hartleyNormalisation(tracks);
  std::vector<Eigen::Matrix<double, 3, 4, Eigen::RowMajor>> cams;
  for (const auto& n : start.cameras) {
    Eigen::Matrix<double, 3, 4, Eigen::RowMajor> m = norm * n;
    cams.push_back(m / m.norm());
  }
  std::vector<Eigen::Vector4d> pts;
  for (const auto& s : start.points) pts.push_back(s.normalized());
  ceres::Problem problem;
  for (size_t j = 0; j < tracks.tracks.size(); ++j)
    for (size_t oi = 0; oi < tracks.tracks[j].images.size(); ++oi) {
      const auto i = static_cast<size_t>(tracks.tracks[j].images[oi]);
      problem.AddResidualBlock(
          new ceres::AutoDiffCostFunction<ProjectiveResidual, 2, 12, 4>(
              new ProjectiveResidual{apply(norm, tracks.tracks[j].pixels[oi])}),
          o.huberPx > 0 ? new ceres::HuberLoss(o.huberPx * norm(0, 0)) : nullptr, cams[i].data(),
          pts[j].data());
    }
  for (size_t i = 0; i < cams.size(); ++i) {
    if (!problem.HasParameterBlock(cams[i].data())) continue;
    problem.SetManifold(cams[i].data(), new ceres::SphereManifold<12>());
    if (i == 0) problem.SetParameterBlockConstant(cams[i].data());  // gauge
  }
  for (auto& p : pts) problem.SetManifold(p.data(), new ceres::SphereManifold<4>());
  ceres::Solver::Options so;
  so.linear_solver_type = ceres::SPARSE_SCHUR;
  so.max_num_iterations = o.bundleIterations;
  so.function_tolerance = 1e-14;
  so.gradient_tolerance = 1e-16;
  so.parameter_tolerance = 1e-14;
  ceres::Solver::Summary summary;
  ceres::Solve(so, &problem, &summary);
  if (!summary.IsSolutionUsable())
    return Status::notConverged("projective bundle adjustment failed: " + summary.message);
  ProjectiveReconstruction r;
  const Eigen::Matrix3d denorm = norm.inverse();
  for (const auto& n : cams) r.cameras.push_back(denorm * Matrix34(n));
  r.points = pts;
  r.rmsPx = projectiveRmsPx(tracks, r);
  return r;
}

Expected<ProjectiveReconstruction> reconstructProjective(const TrackSet& tracks,
                                                         const ProjectiveOptions& o,
                                                         ProgressSink& progress,
                                                         const StopToken& stop) {
  if (std::string why; !o.check(&why)) return Status::invalidInput(why);
  if (2 * static_cast<long>(tracks.tracks.size()) * tracks.imageCount <
      11L * tracks.imageCount + 3L * static_cast<long>(tracks.tracks.size()))
    return Status::degenerate(
        "too few observations for a projective reconstruction: 2kn < 11n + 3k (§3.2.2)");
  progress.report(0.0, "projective factorisation");
  auto init = factoriseProjective(tracks, o);
  if (!init) return init.status();
  if (stop.stopRequested()) return Status::cancelled("stopped after the projective factorisation");
  progress.report(0.5, "projective bundle adjustment");
  return projectiveBundle(tracks, *init, o);
}

}  // namespace hew::selfcalib
