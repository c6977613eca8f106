#include "servo/GoalPattern.h"

#include <Eigen/LU>
#include <Eigen/SVD>

#include <cmath>

namespace hew::servo {

Expected<std::vector<Eigen::Vector2d>> goalByTeaching(FeatureSensor& sensor) {
  auto s = sensor.measure();
  if (!s) return Status(s.status().code(), "goal by teaching: " + s.status().message());
  return s;
}

Expected<std::vector<Eigen::Vector2d>> goalFromModel(
    const pose::PinholeIntrinsics& intrinsics, const geometry::Rigid3& goalCameraFromGripper,
    const std::vector<Eigen::Vector3d>& pointsInGripper) {
  std::vector<Eigen::Vector2d> goal;
  for (const auto& p : pointsInGripper) {
    const Eigen::Vector3d q = goalCameraFromGripper * p;
    if (!(q.z() > 0))
      return Status::invalidInput(
          "goal from a model: a gripper point is behind the camera at the goal pose");
    goal.push_back(pose::projectToPixel(intrinsics, q));
  }
  return goal;
}

namespace {

// Rows expressing w ∝ a for 4-vectors: w_k a_l − w_l a_k = 0, w = P A (16 unknowns, row-major P).
void appendProportionality(const Eigen::Vector4d& objectPoint, const Eigen::Vector4d& basisPoint,
                           std::vector<Eigen::Matrix<double, 1, 16>>& rows) {
  for (int k = 0; k < 4; ++k)
    for (int l = k + 1; l < 4; ++l) {
      Eigen::Matrix<double, 1, 16> r = Eigen::Matrix<double, 1, 16>::Zero();
      r.segment<4>(Eigen::Index{4} * k) = basisPoint(l) * objectPoint.transpose();
      r.segment<4>(Eigen::Index{4} * l) -= basisPoint(k) * objectPoint.transpose();
      rows.push_back(r);
    }
}

}  // namespace

Expected<Eigen::Matrix4d> projectiveBasis(const std::vector<Eigen::Vector3d>& pointsInObject) {
  if (pointsInObject.size() < 5)
    return Status::invalidInput("projective basis: 5 object points are needed (eq. 5.35)");
  // No 4 of the 5 coplanar: every 4-subset spans a tetrahedron of nonzero volume.
  double scale = 0;
  for (int i = 1; i < 5; ++i)
    scale = std::max(scale, (pointsInObject[i] - pointsInObject[0]).norm());
  for (int skip = 0; skip < 5; ++skip) {
    Eigen::Matrix4d m;
    for (int i = 0, c = 0; i < 5; ++i)
      if (i != skip) m.col(c++) << pointsInObject[i], 1.0;
    if (std::abs(m.determinant()) < 1e-6 * scale * scale * scale)
      return Status::degenerate(
          "projective basis: 4 of the first 5 object points are coplanar; "
          "choose 5 points with no 4 in one plane");
  }
  const Eigen::Vector4d canonical[5] = {
      {0, 0, 0, 1}, {1, 0, 0, 1}, {0, 1, 0, 1}, {0, 0, 1, 1}, {1, 1, 1, 1}};
  std::vector<Eigen::Matrix<double, 1, 16>> rows;
  for (int i = 0; i < 5; ++i) {
    Eigen::Vector4d a;
    a << pointsInObject[i], 1.0;
    appendProportionality(a, canonical[i], rows);
  }
  Eigen::Matrix<double, Eigen::Dynamic, 16> a(rows.size(), 16);
  for (size_t i = 0; i < rows.size(); ++i) a.row(i) = rows[i];
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(a, Eigen::ComputeFullV);
  Eigen::Matrix<double, 16, 1> p = svd.matrixV().col(15);
  // The 16th constraint of §5.6: Σ p_ij = 1 (falls back to unit norm when the sum is ~0).
  const double sum = p.sum();
  if (std::abs(sum) > 1e-9) p /= sum;
  Eigen::Matrix4d basis;
  for (int r = 0; r < 4; ++r) basis.row(r) = p.segment<4>(Eigen::Index{4} * r).transpose();
  return basis;
}

Expected<Eigen::Matrix<double, 3, 4>> projectionFromProjectiveBasis(
    const std::vector<Eigen::Vector4d>& projectivePoints,
    const std::vector<Eigen::Vector2d>& pixels) {
  const size_t n = projectivePoints.size();
  if (n < 6 || pixels.size() != n)
    return Status::invalidInput(
        "projection M: at least 6 object points with their images (eq. 5.36)");
  // Hartley normalisation of the pixels: centroid at 0, mean distance √2.
  Eigen::Vector2d c = Eigen::Vector2d::Zero();
  for (const auto& p : pixels) c += p;
  c /= static_cast<double>(n);
  double d = 0;
  for (const auto& p : pixels) d += (p - c).norm();
  const double s = std::sqrt(2.0) * static_cast<double>(n) / std::max(d, 1e-12);
  Eigen::Matrix3d t;
  t << s, 0, -s * c.x(), 0, s, -s * c.y(), 0, 0, 1;
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(2 * n, 12);
  for (size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d q = s * (pixels[i] - c);
    const Eigen::RowVector4d x = projectivePoints[i].normalized().transpose();
    a.block<1, 4>(2 * i, 0) = x;
    a.block<1, 4>(2 * i, 8) = -q.x() * x;
    a.block<1, 4>(2 * i + 1, 4) = x;
    a.block<1, 4>(2 * i + 1, 8) = -q.y() * x;
  }
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(a, Eigen::ComputeFullV);
  const auto& sv = svd.singularValues();
  if (!(sv(10) > 1e-9 * sv(0)))
    return Status::degenerate(
        "projection M: the object points do not determine M (coplanar or too few)");
  Eigen::Matrix<double, 3, 4> m;
  for (int r = 0; r < 3; ++r)
    m.row(r) = svd.matrixV().col(11).segment<4>(Eigen::Index{4} * r).transpose();
  m = t.inverse() * m;
  return Eigen::Matrix<double, 3, 4>(m / m.norm());
}

Expected<AlignmentResult> goalByAlignment(const AlignmentInput& in) {
  if (in.pointsInObject.size() < 6 || in.objectPixels.size() != in.pointsInObject.size())
    return Status::invalidInput(
        "alignment: at least 6 object points with one image point each (§5.6)");
  if (in.pointsInGripper.empty()) return Status::invalidInput("alignment: no gripper points");
  auto basis = projectiveBasis(in.pointsInObject);  // offline
  if (!basis) return basis.status();
  AlignmentResult r;
  r.basisFromObject = *basis;
  std::vector<Eigen::Vector4d> ap;
  for (const auto& a : in.pointsInObject) ap.push_back(*basis * a.homogeneous());  // eq. 5.35
  auto m = projectionFromProjectiveBasis(ap, in.objectPixels);                     // online
  if (!m) return m.status();
  r.projection = *m;
  for (size_t i = 0; i < ap.size(); ++i) {
    const Eigen::Vector3d a = *m * ap[i];
    r.objectResidualMaxPx =
        std::max(r.objectResidualMaxPx, (a.hnormalized() - in.objectPixels[i]).norm());
  }
  const Eigen::Matrix4d pd = *basis * in.objectFromGripperAtGoal.matrix();
  for (const auto& b : in.pointsInGripper) {
    const Eigen::Vector3d bj = *m * (pd * b.homogeneous());  // eq. 5.37
    if (!(std::abs(bj.z()) > 1e-12))
      return Status::degenerate("alignment: a gripper point projects to infinity");
    r.goalPx.push_back(bj.hnormalized());
  }
  return r;
}

}  // namespace hew::servo
