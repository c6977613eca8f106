#include "selfcalib/MetricUpgrade.h"

#include "camera/ProjectionMatrix.h"

#include <Eigen/LU>

#include <cmath>

namespace hew::selfcalib {

Expected<CameraDecomposition> decomposeGripperProjection(
    const Matrix34& mIn, const std::vector<Eigen::Vector3d>& points) {
  Matrix34 m = mIn;
  int inFront = 0;
  for (const auto& p : points) inFront += (m.row(2).head<3>().dot(p) + m(2, 3)) > 0.0 ? 1 : -1;
  if (inFront < 0) m = -m;  // M is defined up to scale, sign included: depths positive
  CameraDecomposition out;
  out.leftHandedImage = m.leftCols<3>().determinant() < 0.0;  // det C = α_u α_v with α_v > 0
  Matrix34 f = m;
  if (out.leftHandedImage) f.row(0) *= -1.0;  // F M = (F C) [R | t], F C with positive diagonal
  auto d = camera::decomposeProjection(f);    // RQ, eq. 3.16
  if (!d) return d.status();
  Eigen::Matrix3d c = d->K;
  geometry::Rigid3 x = d->cameraFromWorld;
  if (d->scale < 0.0) {
    // decomposeProjection made det R = +1 by flipping M: with depths fixed that cannot
    // happen for a true camera; report it rather than return a mirrored X.
    return Status::degenerate(
        "M = N1 Y1 does not decompose into a camera with the points in front (eq. 3.16)");
  }
  if (out.leftHandedImage) c.row(0) *= -1.0;
  out.intrinsics = Intrinsics5::fromMatrix(c);
  out.cameraFromGripper = x;
  return out;
}

Expected<MetricUpgrade> upgradeToMetric(const ProjectiveReconstruction& r,
                                        const Eigen::Matrix4d& y) {
  if (r.cameras.empty()) return Status::invalidInput("empty projective reconstruction");
  Eigen::FullPivLU<Eigen::Matrix4d> lu(y);
  if (!lu.isInvertible()) return Status::degenerate("Y1 of eq. 3.6 is singular");
  const Eigen::Matrix4d yInv = lu.inverse();
  MetricUpgrade out;
  out.projection = r.cameras.front() * y;
  for (const auto& s : r.points) {
    const Eigen::Vector4d p = yInv * s;
    out.pointsInGripper.push_back(p.head<3>() / p(3));
  }
  auto c = decomposeGripperProjection(out.projection, out.pointsInGripper);
  if (!c) return c.status();
  out.camera = *c;
  return out;
}

}  // namespace hew::selfcalib
