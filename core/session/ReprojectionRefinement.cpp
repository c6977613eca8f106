#include "session/ReprojectionRefinement.h"

#include "geometry/Rotation.h"
#include "geometry/RotationMean.h"

#include <ceres/ceres.h>
#include <ceres/rotation.h>

#include <algorithm>
#include <array>
#include <cmath>

namespace hew::session {

namespace {
// Ends the Ceres iterations when a stop is requested.
class StopOnRequest final : public ceres::IterationCallback {
 public:
  explicit StopOnRequest(const StopToken* stop) : stop_(stop) {}
  ceres::CallbackReturnType operator()(const ceres::IterationSummary&) override {
    return stop_ != nullptr && stop_->stopRequested() ? ceres::SOLVER_ABORT
                                                      : ceres::SOLVER_CONTINUE;
  }

 private:
  const StopToken* stop_;
};
}  // namespace

bool RefinementOptions::check(std::string* why) const {
  if (!(huberPx >= 0) || maxIterations < 1) {
    if (why) *why = "refinement: Huber scale must be >= 0 px and iterations >= 1";
    return false;
  }
  return true;
}

namespace {

// Intrinsics block: fx fy cx cy k1 k2 p1 p2 k3 k4 k5 k6 (unused entries stay 0 and fixed).
constexpr int kIntr = 12;

template <typename T>
void projectPoint(const T* intr, bool rational, const T p[3], T out[2]) {
  const T x = p[0] / p[2], y = p[1] / p[2];
  const T r2 = x * x + y * y, r4 = r2 * r2, r6 = r4 * r2;
  T radial = T(1) + intr[4] * r2 + intr[5] * r4 + intr[8] * r6;
  if (rational) radial = radial / (T(1) + intr[9] * r2 + intr[10] * r4 + intr[11] * r6);
  const T xd = x * radial + T(2) * intr[6] * x * y + intr[7] * (r2 + T(2) * x * x);
  const T yd = y * radial + intr[6] * (r2 + T(2) * y * y) + T(2) * intr[7] * x * y;
  out[0] = intr[0] * xd + intr[2];
  out[1] = intr[1] * yd + intr[3];
}

// Quaternion blocks are Eigen order (x, y, z, w) with EigenQuaternionManifold.
template <typename T>
void applyRigid(const T* q, const T* t, const T in[3], T out[3]) {
  const Eigen::Quaternion<T> quat(q[3], q[0], q[1], q[2]);
  const Eigen::Matrix<T, 3, 1> v =
      quat * Eigen::Matrix<T, 3, 1>(in[0], in[1], in[2]) + Eigen::Matrix<T, 3, 1>(t[0], t[1], t[2]);
  out[0] = v[0];
  out[1] = v[1];
  out[2] = v[2];
}

template <typename T>
void applyInverseRigid(const T* q, const T* t, const T in[3], T out[3]) {
  const Eigen::Quaternion<T> quat(q[3], q[0], q[1], q[2]);
  const Eigen::Matrix<T, 3, 1> v = quat.conjugate() * (Eigen::Matrix<T, 3, 1>(in[0], in[1], in[2]) -
                                                       Eigen::Matrix<T, 3, 1>(t[0], t[1], t[2]));
  out[0] = v[0];
  out[1] = v[1];
  out[2] = v[2];
}

struct PointResidual {
  Eigen::Vector3d point;  // target frame
  Eigen::Vector2d pixel;
  geometry::Rigid3 baseFromGripper;  // measured
  bool inHand;
  bool rational;

  // The true robot pose B = (R_B Exp(φ), t_B + ρ) with delta = (φ, ρ) applied to a point: eye-in-
  // hand gripper_from_base · a = Exp(−φ) R_Bᵀ (a − t_B − ρ), eye-to-hand base_from_gripper · a.
  template <typename T>
  void robot(const T* delta, const T a[3], T out[3]) const {
    const Eigen::Matrix<T, 3, 1> va(a[0], a[1], a[2]);
    const Eigen::Matrix<T, 3, 1> rho(delta[3], delta[4], delta[5]);
    if (inHand) {
      const Eigen::Matrix<T, 3, 1> v = baseFromGripper.rotation().transpose().cast<T>() *
                                       (va - baseFromGripper.translation().cast<T>() - rho);
      const T minusPhi[3] = {-delta[0], -delta[1], -delta[2]}, in[3] = {v[0], v[1], v[2]};
      ceres::AngleAxisRotatePoint(minusPhi, in, out);
    } else {
      T u[3];
      ceres::AngleAxisRotatePoint(delta, a, u);
      const Eigen::Matrix<T, 3, 1> v =
          baseFromGripper.rotation().cast<T>() * Eigen::Matrix<T, 3, 1>(u[0], u[1], u[2]) +
          baseFromGripper.translation().cast<T>() + rho;
      out[0] = v[0];
      out[1] = v[1];
      out[2] = v[2];
    }
  }

  template <typename T>
  bool operator()(const T* hq, const T* ht, const T* wq, const T* wt, const T* intr, const T* delta,
                  T* res) const {
    // point in the frame next to the robot: world · P
    T p[3] = {T(point.x()), T(point.y()), T(point.z())}, a[3], b[3], c[3];
    applyRigid(wq, wt, p, a);
    robot(delta, a, b);
    // camera_from_(gripper|base) = handEye⁻¹
    applyInverseRigid(hq, ht, b, c);
    if (c[2] <= T(1e-6)) {
      res[0] = T(1e3);
      res[1] = T(1e3);
      return true;
    }
    T uv[2];
    projectPoint(intr, rational, c, uv);
    res[0] = uv[0] - T(pixel.x());
    res[1] = uv[1] - T(pixel.y());
    return true;
  }
};

// The prior of a sample's robot pose error, in pixel units: σ_px (φ/σ_r, ρ/σ_t).
struct RobotPrior {
  double rotationWeight, translationWeight;
  template <typename T>
  bool operator()(const T* delta, T* res) const {
    for (int k = 0; k < 3; ++k) {
      res[k] = T(rotationWeight) * delta[k];
      res[3 + k] = T(translationWeight) * delta[3 + k];
    }
    return true;
  }
};

}  // namespace

Expected<RefinementResult> refineReprojection(const Session& s, const geometry::Rigid3& handEye,
                                              const geometry::Rigid3& world,
                                              const RefinementOptions& o) {
  std::string why;
  if (!o.check(&why)) return Status::invalidInput(why);
  if (!s.camera) return Status::invalidInput("refinement needs the intrinsics");
  const camera::CameraIntrinsics& c0 = s.camera->intrinsics;
  if (c0.model == camera::DistortionModel::Fisheye)
    return Status::invalidInput(
        "the reprojection refinement does not support the fisheye model yet");
  if (!handEye.allFinite() || !world.allFinite())
    return Status::invalidInput("refinement: non-finite initial values");
  const bool inHand = s.setup == handeye::Setup::EyeInHand;
  double intr[kIntr] = {c0.fx, c0.fy, c0.cx, c0.cy, 0, 0, 0, 0, 0, 0, 0, 0};
  for (size_t k = 0; k < c0.distortion.size() && k < 8; ++k) intr[4 + k] = c0.distortion[k];
  const bool rational = c0.model == camera::DistortionModel::Rational;
  Eigen::Quaterniond hq(handEye.rotation()), wq(world.rotation());
  double hQ[4] = {hq.x(), hq.y(), hq.z(), hq.w()}, wQ[4] = {wq.x(), wq.y(), wq.z(), wq.w()};
  double hT[3] = {handEye.translation().x(), handEye.translation().y(), handEye.translation().z()};
  double wT[3] = {world.translation().x(), world.translation().y(), world.translation().z()};

  ceres::Problem problem;
  RefinementResult out;
  std::vector<std::pair<const Sample*, size_t>> used;
  std::vector<PointResidual> all;
  std::vector<size_t> sampleOf;
  for (const auto& x : s.samples) {
    if (x.state != SampleState::Detected || !x.detection || !x.detection->found) continue;
    if (std::find(o.excluded.begin(), o.excluded.end(), x.id) != o.excluded.end()) continue;
    for (size_t k = 0; k < x.detection->size(); ++k) {
      all.push_back({x.detection->objectPoints[k], x.detection->imagePoints[k], x.baseFromGripper,
                     inHand, rational});
      sampleOf.push_back(used.size());
    }
    used.push_back({&x, x.detection->size()});
  }
  if (used.size() < 2)
    return Status::degenerate("refinement needs at least 2 samples with detections");
  // One robot-pose correction per sample, free against its prior when the noise is known.
  std::vector<std::array<double, 6>> deltas(used.size(), std::array<double, 6>{});
  const auto& rn = o.robotNoise;
  const bool robotFree = rn.available && rn.cornerSigmaPx > 0.0 && rn.robotRotationDeg > 0.0 &&
                         rn.robotTranslationM > 0.0;
  for (size_t k = 0; k < all.size(); ++k) {
    auto* cost = new ceres::AutoDiffCostFunction<PointResidual, 2, 4, 3, 4, 3, kIntr, 6>(
        new PointResidual(all[k]));
    problem.AddResidualBlock(cost, o.huberPx > 0 ? new ceres::HuberLoss(o.huberPx) : nullptr, hQ,
                             hT, wQ, wT, intr, deltas[sampleOf[k]].data());
  }
  ceres::ParameterBlockOrdering* ordering = nullptr;
  if (robotFree) {
    const RobotPrior prior{rn.cornerSigmaPx / (rn.robotRotationDeg * M_PI / 180.0),
                           rn.cornerSigmaPx / rn.robotTranslationM};
    ordering = new ceres::ParameterBlockOrdering;
    for (auto& d : deltas) {
      problem.AddResidualBlock(
          new ceres::AutoDiffCostFunction<RobotPrior, 6, 6>(new RobotPrior(prior)), nullptr,
          d.data());
      ordering->AddElementToGroup(d.data(), 0);
    }
    for (double* b : {hQ, hT, wQ, wT, intr}) ordering->AddElementToGroup(b, 1);
  } else {
    for (auto& d : deltas) problem.SetParameterBlockConstant(d.data());
  }
  problem.SetManifold(hQ, new ceres::EigenQuaternionManifold());
  problem.SetManifold(wQ, new ceres::EigenQuaternionManifold());
  if (!o.refineIntrinsics) {
    problem.SetParameterBlockConstant(intr);
  } else {
    // Free fx fy cx cy and the model's coefficients; keep the others at 0.
    std::vector<int> fixed;
    const size_t n = camera::distortionCount(c0.model);
    for (int k = 4; k < kIntr; ++k)
      if (static_cast<size_t>(k - 4) >= n) fixed.push_back(k);
    if (!fixed.empty()) problem.SetManifold(intr, new ceres::SubsetManifold(kIntr, fixed));
  }
  auto rms = [&](std::vector<double>* perSample) {
    double sum = 0;
    std::vector<double> ss(used.size(), 0.0);
    for (size_t k = 0; k < all.size(); ++k) {
      double res[2];
      all[k](hQ, hT, wQ, wT, intr, deltas[sampleOf[k]].data(), res);
      const double e = res[0] * res[0] + res[1] * res[1];
      sum += e;
      ss[sampleOf[k]] += e;
    }
    if (perSample) {
      perSample->clear();
      for (size_t i = 0; i < used.size(); ++i)
        perSample->push_back(std::sqrt(ss[i] / used[i].second));
    }
    return std::sqrt(sum / all.size());
  };
  out.rmsBeforePx = rms(nullptr);
  ceres::Solver::Options so;
  so.linear_solver_type = robotFree ? ceres::DENSE_SCHUR : ceres::DENSE_QR;
  if (ordering != nullptr) so.linear_solver_ordering.reset(ordering);
  so.max_num_iterations = o.maxIterations;
  so.num_threads = 1;
  so.logging_type = ceres::SILENT;
  StopOnRequest stopCallback(o.stop);
  if (o.stop != nullptr) so.callbacks.push_back(&stopCallback);
  ceres::Solver::Summary summary;
  ceres::Solve(so, &problem, &summary);
  if (o.stop != nullptr && o.stop->stopRequested())
    return Status::cancelled("the refinement was cancelled");
  if (!summary.IsSolutionUsable())
    return Status::notConverged("refinement did not converge: " + summary.BriefReport());
  out.rmsAfterPx = rms(&out.perSampleRmsPx);
  out.iterations = static_cast<int>(summary.iterations.size());
  out.sampleCount = used.size();
  out.pointCount = all.size();
  out.handEye = geometry::Rigid3(
      Eigen::Quaterniond(hQ[3], hQ[0], hQ[1], hQ[2]).normalized().toRotationMatrix(),
      Eigen::Vector3d(hT[0], hT[1], hT[2]));
  out.world = geometry::Rigid3(
      Eigen::Quaterniond(wQ[3], wQ[0], wQ[1], wQ[2]).normalized().toRotationMatrix(),
      Eigen::Vector3d(wT[0], wT[1], wT[2]));
  out.intrinsics = c0;
  out.refinedIntrinsics = o.refineIntrinsics;
  if (o.refineIntrinsics) {
    out.intrinsics.fx = intr[0];
    out.intrinsics.fy = intr[1];
    out.intrinsics.cx = intr[2];
    out.intrinsics.cy = intr[3];
    for (size_t k = 0; k < out.intrinsics.distortion.size(); ++k)
      out.intrinsics.distortion[k] = intr[4 + k];
  }
  if (!out.handEye.allFinite() || !out.world.allFinite() || !std::isfinite(out.rmsAfterPx))
    return Status::notConverged("refinement produced non-finite values");
  // Spread of the constant transform with the refined hand-eye and the per-image PnP poses.
  std::vector<geometry::Rigid3> consts;
  for (const auto& [x, n] : used) {
    if (!x->pose) continue;
    consts.push_back(inHand
                         ? x->baseFromGripper * out.handEye * x->pose->cameraFromTarget
                         : x->baseFromGripper.inverse() * out.handEye * x->pose->cameraFromTarget);
  }
  if (!consts.empty()) {
    const geometry::Rigid3 mean = geometry::meanTransform(consts);
    double rs = 0, ts = 0;
    for (const auto& t : consts) {
      const double r = geometry::angleBetween(mean.rotation(), t.rotation()) * 180.0 / M_PI;
      const double d = (mean.translation() - t.translation()).norm();
      out.spread.rotationDeg.push_back(r);
      out.spread.translationM.push_back(d);
      rs += r;
      ts += d;
      out.spread.rotationDegMax = std::max(out.spread.rotationDegMax, r);
      out.spread.translationMMax = std::max(out.spread.translationMMax, d);
    }
    out.spread.rotationDegMean = rs / consts.size();
    out.spread.translationMMean = ts / consts.size();
  }
  return out;
}

}  // namespace hew::session
