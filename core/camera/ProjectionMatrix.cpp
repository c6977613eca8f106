#include "camera/ProjectionMatrix.h"

#include "geometry/Rotation.h"

#include <Eigen/Dense>

#include <cmath>

namespace hew::camera {

namespace {

constexpr double kCoplanarThreshold = 1e-3;

Status checkInput(const std::vector<Eigen::Vector3d>& points,
                  const std::vector<Eigen::Vector2d>& pixels) {
  if (points.size() != pixels.size())
    return Status::invalidInput("as many 3D points as pixels are needed");
  if (points.size() < 6)
    return Status::degenerate("a projection matrix needs at least 6 points (got " +
                              std::to_string(points.size()) + ")");
  for (size_t k = 0; k < points.size(); ++k)
    if (!points[k].allFinite() || !pixels[k].allFinite())
      return Status::invalidInput("non-finite point or pixel");
  const double c = nonCoplanarity(points);
  if (c < kCoplanarThreshold)
    return Status::degenerate("the points are coplanar (off-plane spread " + std::to_string(c) +
                              "): a linear 3x4 projection matrix is undetermined on one plane; "
                              "move the target along its normal to "
                              "several depths (as the thesis did) or use M = K[R|t] from the "
                              "intrinsics and the target pose");
  return Status::ok();
}

// Rows of the 2n × 12 system for m = (m1, m2, m3) (rows of M).
Eigen::MatrixXd designMatrix(const std::vector<Eigen::Vector3d>& p,
                             const std::vector<Eigen::Vector2d>& q) {
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(2 * p.size(), 12);
  for (size_t k = 0; k < p.size(); ++k) {
    const Eigen::Vector4d ph(p[k].x(), p[k].y(), p[k].z(), 1.0);
    a.block<1, 4>(2 * k, 0) = ph.transpose();
    a.block<1, 4>(2 * k, 8) = -q[k].x() * ph.transpose();
    a.block<1, 4>(2 * k + 1, 4) = ph.transpose();
    a.block<1, 4>(2 * k + 1, 8) = -q[k].y() * ph.transpose();
  }
  return a;
}

ProjectionMatrix fromVector(const Eigen::VectorXd& m) {
  ProjectionMatrix out;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 4; ++c) out(r, c) = m(4 * r + c);
  return out;
}

// Make the points project in front of the camera (positive depth m3·P + m34).
void fixSign(ProjectionMatrix& m, const std::vector<Eigen::Vector3d>& p) {
  double s = 0;
  for (const auto& x : p) s += m.row(2).head<3>().dot(x) + m(2, 3);
  if (s < 0) m = -m;
}

}  // namespace

double nonCoplanarity(const std::vector<Eigen::Vector3d>& points) {
  if (points.size() < 4) return 0.0;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& p : points) mean += p;
  mean /= static_cast<double>(points.size());
  Eigen::MatrixXd c(points.size(), 3);
  for (size_t k = 0; k < points.size(); ++k) c.row(k) = (points[k] - mean).transpose();
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(c);
  const Eigen::Vector3d s = svd.singularValues();
  return s(0) > 0 ? s(2) / s(0) : 0.0;
}

Expected<ProjectionMatrix> projectionFaugerasToscani(const std::vector<Eigen::Vector3d>& points,
                                                     const std::vector<Eigen::Vector2d>& pixels) {
  if (Status s = checkInput(points, pixels); !s) return s;
  // Split m into x = (m1, m14, m2, m24, m34) (9 unknowns) and m3 (3 unknowns):
  // A m = B x + C m3, minimised under ‖m3‖ = 1: x = −(BᵀB)⁻¹BᵀC m3 and m3 is the unit
  // eigenvector of CᵀC − CᵀB(BᵀB)⁻¹BᵀC with the smallest eigenvalue [FT86].
  const Eigen::MatrixXd a = designMatrix(points, pixels);
  const int cols3[3] = {8, 9, 10};
  const int colsX[9] = {0, 1, 2, 3, 4, 5, 6, 7, 11};
  Eigen::MatrixXd b(a.rows(), 9), c(a.rows(), 3);
  for (int j = 0; j < 9; ++j) b.col(j) = a.col(colsX[j]);
  for (int j = 0; j < 3; ++j) c.col(j) = a.col(cols3[j]);
  const Eigen::MatrixXd btb = b.transpose() * b;
  Eigen::LDLT<Eigen::MatrixXd> ldlt(btb);
  if (ldlt.info() != Eigen::Success) return Status::degenerate("Faugeras–Toscani: singular system");
  const Eigen::MatrixXd btc = b.transpose() * c;
  const Eigen::Matrix3d e = c.transpose() * c - btc.transpose() * ldlt.solve(btc);
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(e);
  const Eigen::Vector3d m3 = eig.eigenvectors().col(0);
  const Eigen::VectorXd x = -ldlt.solve(btc * m3);
  Eigen::VectorXd m(12);
  for (int j = 0; j < 9; ++j) m(colsX[j]) = x(j);
  for (int j = 0; j < 3; ++j) m(cols3[j]) = m3(j);
  ProjectionMatrix out = fromVector(m);
  if (!out.allFinite()) return Status::degenerate("Faugeras–Toscani gave a non-finite matrix");
  fixSign(out, points);
  return out;
}

Expected<ProjectionMatrix> projectionNormalisedDlt(const std::vector<Eigen::Vector3d>& points,
                                                   const std::vector<Eigen::Vector2d>& pixels) {
  if (Status s = checkInput(points, pixels); !s) return s;
  // Hartley normalisation: centroid at 0, mean distance √3 (points) and √2 (pixels).
  Eigen::Vector3d pm = Eigen::Vector3d::Zero();
  Eigen::Vector2d qm = Eigen::Vector2d::Zero();
  for (size_t k = 0; k < points.size(); ++k) {
    pm += points[k];
    qm += pixels[k];
  }
  pm /= points.size();
  qm /= pixels.size();
  double pd = 0, qd = 0;
  for (size_t k = 0; k < points.size(); ++k) {
    pd += (points[k] - pm).norm();
    qd += (pixels[k] - qm).norm();
  }
  const double ps = std::sqrt(3.0) * points.size() / pd, qs = std::sqrt(2.0) * pixels.size() / qd;
  std::vector<Eigen::Vector3d> pn;
  std::vector<Eigen::Vector2d> qn;
  for (size_t k = 0; k < points.size(); ++k) {
    pn.push_back((points[k] - pm) * ps);
    qn.push_back((pixels[k] - qm) * qs);
  }
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(designMatrix(pn, qn), Eigen::ComputeFullV);
  const ProjectionMatrix mn = fromVector(svd.matrixV().col(11));
  Eigen::Matrix4d tp = Eigen::Matrix4d::Identity();
  tp.topLeftCorner<3, 3>() *= ps;
  tp.topRightCorner<3, 1>() = -ps * pm;
  Eigen::Matrix3d tq = Eigen::Matrix3d::Identity();
  tq.topLeftCorner<2, 2>() *= qs;
  tq.topRightCorner<2, 1>() = -qs * qm;
  ProjectionMatrix out = tq.inverse() * mn * tp;
  // Same scale as Faugeras–Toscani: ‖m3‖ = 1.
  const double n3 = out.row(2).head<3>().norm();
  if (!(n3 > 0) || !out.allFinite())
    return Status::degenerate("normalised DLT gave a degenerate matrix");
  out /= n3;
  fixSign(out, points);
  return out;
}

ProjectionMatrix projectionFromPose(const Eigen::Matrix3d& K, const geometry::Rigid3& t) {
  ProjectionMatrix rt;
  rt.leftCols<3>() = t.rotation();
  rt.col(3) = t.translation();
  return K * rt;
}

Expected<ProjectionDecomposition> decomposeProjection(const ProjectionMatrix& given) {
  if (!given.allFinite()) return Status::invalidInput("projection matrix is not finite");
  // M is defined up to scale: normalise first, so that 1e300·M or 1e-300·M is not called
  // singular (its determinant would overflow or underflow), and judge singularity relative to
  // the rows' lengths (Hadamard's bound |det A| <= |a1| |a2| |a3|).
  const double largest = given.cwiseAbs().maxCoeff();
  if (!(largest > 0)) return Status::degenerate("the projection matrix is zero");
  const ProjectionMatrix m = given / largest;
  const Eigen::Matrix3d a = m.leftCols<3>();
  const double bound = a.row(0).norm() * a.row(1).norm() * a.row(2).norm();
  if (!(std::abs(a.determinant()) > 1e-12 * bound))
    return Status::degenerate("the 3x3 block of M is singular");
  // RQ of A via QR of the row-reversed transpose: A = C R with C upper triangular, R orthogonal.
  Eigen::Matrix3d p;
  p << 0, 0, 1, 0, 1, 0, 1, 0, 0;
  Eigen::HouseholderQR<Eigen::Matrix3d> qr((p * a).transpose());
  Eigen::Matrix3d q = qr.householderQ();
  Eigen::Matrix3d r = qr.matrixQR().triangularView<Eigen::Upper>();
  Eigen::Matrix3d c = p * r.transpose() * p;
  Eigen::Matrix3d rot = p * q.transpose();
  // Positive diagonal of C.
  for (int i = 0; i < 3; ++i)
    if (c(i, i) < 0) {
      c.col(i) *= -1;
      rot.row(i) *= -1;
    }
  double scale = c(2, 2);
  Eigen::Vector3d t = c.inverse() * m.col(3);
  c /= scale;
  // A proper rotation: M is defined up to sign, flip it if det(R) = −1.
  if (rot.determinant() < 0) {
    rot = -rot;
    t = -t;
    scale = -scale;
  }
  ProjectionDecomposition d;
  d.K = c;
  d.scale = scale * largest;  // of the matrix as given
  d.cameraFromWorld = geometry::Rigid3(rot, t);
  return d;
}

double projectionRmsPx(const ProjectionMatrix& m, const std::vector<Eigen::Vector3d>& p,
                       const std::vector<Eigen::Vector2d>& q) {
  double s = 0;
  for (size_t k = 0; k < p.size(); ++k) {
    const Eigen::Vector3d h = m * Eigen::Vector4d(p[k].x(), p[k].y(), p[k].z(), 1.0);
    s += (h.head<2>() / h.z() - q[k]).squaredNorm();
  }
  return p.empty() ? 0.0 : std::sqrt(s / p.size());
}

}  // namespace hew::camera
