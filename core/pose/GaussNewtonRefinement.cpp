#include "pose/GaussNewtonRefinement.h"

#include <Eigen/Cholesky>

#include <cmath>

namespace hew::pose {

GaussNewtonOutcome refineGaussNewton(const Eigen::Vector3d* model, const Eigen::Vector2d* image,
                                     int n, double fx, double fy, const geometry::Rigid3& start,
                                     int maxIterations, double stepTolerance) {
  GaussNewtonOutcome out;
  Eigen::Matrix3d r = start.rotation();
  Eigen::Vector3d t = start.translation();
  for (int it = 0; it < maxIterations; ++it) {
    Eigen::Matrix<double, 6, 6> jtj = Eigen::Matrix<double, 6, 6>::Zero();
    Eigen::Matrix<double, 6, 1> jtr = Eigen::Matrix<double, 6, 1>::Zero();
    for (int i = 0; i < n; ++i) {
      const Eigen::Vector3d rx = r * model[i];
      const Eigen::Vector3d p = rx + t;
      const double iz = 1.0 / p.z();
      const double x = p.x() * iz, y = p.y() * iz;
      const Eigen::Vector2d res(fx * (x - image[i].x()), fy * (y - image[i].y()));
      // Rows of ∂res/∂(δθ, δt) with ∂p/∂(δθ, δt) = [−[R X]×, I]: for a row a of ∂res/∂p the
      // rotation part is −aᵀ[R X]× = (R X × a)ᵀ.
      const Eigen::Vector3d a0(fx * iz, 0.0, -fx * x * iz), a1(0.0, fy * iz, -fy * y * iz);
      Eigen::Matrix<double, 6, 1> j0, j1;
      j0 << rx.cross(a0), a0;
      j1 << rx.cross(a1), a1;
      jtj.noalias() += j0 * j0.transpose();
      jtj.noalias() += j1 * j1.transpose();
      jtr.noalias() += j0 * res.x() + j1 * res.y();
    }
    const Eigen::Matrix<double, 6, 1> step = jtj.ldlt().solve(-jtr);
    if (!step.allFinite()) break;
    const double angle = step.head<3>().norm();
    if (angle > 0.0) r = Eigen::AngleAxisd(angle, step.head<3>() / angle).toRotationMatrix() * r;
    t += step.tail<3>();
    out.iterations = it + 1;
    if (angle < stepTolerance && step.tail<3>().norm() < stepTolerance * t.norm()) {
      out.converged = true;
      break;
    }
  }
  out.cameraFromObject = geometry::Rigid3(r, t);
  return out;
}

}  // namespace hew::pose
