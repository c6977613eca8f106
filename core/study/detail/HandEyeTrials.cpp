#include "study/detail/HandEyeTrials.h"

#include "geometry/Rotation.h"
#include "handeye/HandEye.h"
#include "handeye/NonlinearSolver.h"
#include "handeye/RotationSolvers.h"
#include "study/OpenCvPeer.h"
#include "study/StudyNoise.h"
#include "study/detail/Coverage.h"

#include <cmath>

namespace hew::study::detail {

namespace {

using geometry::Rigid3;

constexpr double kTranslationNorm = 0.157;  // ‖t_X‖ = 157 mm (§2.8)

// X = cameraFromGripper with ‖t‖ = 157 mm.
Rigid3 randomX(std::mt19937& rng, bool halfTurn) {
  const Eigen::Vector3d t = kTranslationNorm * randomDirection(rng);
  if (halfTurn) return {geometry::rotationFromAxisAngle(randomDirection(rng), kPi), t};
  return {haarRotation(rng), t};
}

// Camera positions A_i = cameraFromTarget: orientations uniform on SO(3) (relative motion
// angles then have the density (1 − cos θ)/π on [0, π]: median ≈ 126°, up to 180°), the
// target 0.4–0.8 m in front and ±0.15 m across.
std::vector<Rigid3> cameraPositions(std::mt19937& rng, int count) {
  std::uniform_real_distribution<double> across(-0.15, 0.15), depth(0.4, 0.8);
  std::vector<Rigid3> a;
  for (int i = 0; i < count; ++i)
    a.emplace_back(haarRotation(rng), Eigen::Vector3d(across(rng), across(rng), depth(rng)));
  return a;
}

bool axesSeparated(const Rigid3& a, const Rigid3& b, double minDeg) {
  const auto aa = geometry::axisAngleFromRotation(a.rotation());
  const auto bb = geometry::axisAngleFromRotation(b.rotation());
  return std::abs(aa.axis.dot(bb.axis)) < std::cos(minDeg / kDegPerRad);
}

// The thesis' protocol: the motions of n + 1 positions (axis rule at n = 2, see the header).
std::vector<Rigid3> motionsFromPositions(std::mt19937& rng, int n) {
  for (;;) {
    const auto positions = cameraPositions(rng, n + 1);
    std::vector<Rigid3> motions;
    for (size_t i = 0; i + 1 < positions.size(); ++i)
      motions.push_back(positions[i + 1] * positions[i].inverse());
    if (n != 2 || axesSeparated(motions[0], motions[1], 30.0)) return motions;
  }
}

// The project's earlier protocol: axes uniform on the sphere with every pair at least 30°
// apart (beyond 6 axes the sphere is crowded: accepted), angles uniform in [30°, 180°],
// translations 0.1–0.3 m in a uniform direction.
std::vector<Rigid3> drawnMotions(std::mt19937& rng, int count) {
  std::uniform_real_distribution<double> angle(kPi / 6.0, kPi), length(0.1, 0.3);
  std::vector<Eigen::Vector3d> axes;
  std::vector<Rigid3> out;
  while (static_cast<int>(out.size()) < count) {
    const Eigen::Vector3d axis = randomDirection(rng);
    bool separated = true;
    for (const auto& other : axes)
      separated = separated && std::abs(axis.dot(other)) < std::cos(kPi / 6.0);
    if (!separated && axes.size() < 6) continue;
    axes.push_back(axis);
    const Eigen::Vector3d dir = randomDirection(rng);
    out.emplace_back(geometry::rotationFromAxisAngle(axis, angle(rng)), length(rng) * dir);
  }
  return out;
}

// Motions A_i (camera) and B_i = X⁻¹ A_i X perturbed as §2.8 does; the four estimators.
void motionTrial(const std::vector<Rigid3>& as, const Rigid3& x, const Noise& rotNoise,
                 const Noise& trNoise, std::mt19937& rng, std::vector<MethodAccumulator>& acc) {
  const size_t n = as.size();
  std::vector<Rigid3> bs;
  double nominal = 0.0;
  for (const auto& a : as) {
    bs.push_back(x.inverse() * a * x);  // A X = X B
    nominal += a.translation().norm() + bs.back().translation().norm();
  }
  nominal /= 2.0 * static_cast<double>(n);
  handeye::RotationTranslationProblem pr;
  for (size_t i = 0; i < n; ++i) {
    const auto aa = geometry::axisAngleFromRotation(as[i].rotation());
    const auto bb = geometry::axisAngleFromRotation(bs[i].rotation());
    const Eigen::Vector3d nA = (aa.axis + rotNoise.vec(rng)).normalized();
    const Eigen::Vector3d nB = (bb.axis + rotNoise.vec(rng)).normalized();
    pr.v.push_back(nB);
    pr.vPrime.push_back(nA);
    pr.k.push_back(geometry::rotationFromAxisAngle(nA, aa.angle));
    pr.p.push_back(bs[i].translation() + nominal * trNoise.vec(rng));
    pr.pPrime.push_back(as[i].translation() + nominal * trNoise.vec(rng));
    pr.angle.push_back(aa.angle);
    pr.useAxis.push_back(true);
  }
  auto solveTwoStep = [&](const Expected<Eigen::Matrix3d>& r, MethodAccumulator& a) {
    if (!r) {
      ++a.failures;
      return;
    }
    const auto t = handeye::solveTranslationLinear(pr, *r);
    if (t)
      a.add(Rigid3(*r, *t), x);
    else
      ++a.failures;
  };
  solveTwoStep(handeye::solveRotationTsaiLenz(pr), acc[0]);
  const auto quat = handeye::solveRotationQuaternion(pr);
  solveTwoStep(quat, acc[1]);
  const auto tQuat =
      quat ? handeye::solveTranslationLinear(pr, *quat) : Expected<Eigen::Vector3d>(quat.status());
  for (size_t m = 2; m < 4; ++m) {
    if (!quat || !tQuat) {
      ++acc[m].failures;
      continue;
    }
    handeye::NonlinearOptions o;
    o.computeCovariance = false;
    if (m == 3) {  // λ1 = λ2 = 1 with the axis unitless and lengths in mm
      o.rotationWeight = 1.0;
      o.translationWeight = 1000.0;
    }
    const auto nl = handeye::solveNonlinear(pr, *quat, *tQuat, o);
    if (nl)
      acc[m].add(Rigid3(nl->rotation, nl->translation), x);
    else
      ++acc[m].failures;
  }
}

// Absolute poses perturbed (Gaussian, rotation vector and translation), every method on
// the same samples: ours on all pairs (as OpenCV builds its motions), OpenCV's five.
void absoluteTrial(const HandEyeCase& c, const Noise& rotNoise, const Noise& trNoise,
                   std::mt19937& rng, std::vector<MethodAccumulator>& acc) {
  const Rigid3 x = randomX(rng, c.xHalfTurn);  // cameraFromGripper
  const Rigid3 baseFromTarget(haarRotation(rng), Eigen::Vector3d(0.6, 0.1, 0.2));
  const auto positions = cameraPositions(rng, c.n);
  std::vector<handeye::PoseSample> samples;
  for (int i = 0; i < c.n; ++i) {
    const Rigid3& cameraFromTarget = positions[static_cast<size_t>(i)];
    samples.push_back(
        {std::to_string(i), baseFromTarget * cameraFromTarget.inverse() * x, cameraFromTarget});
  }
  double nominal = 0.0;
  for (size_t i = 0; i + 1 < positions.size(); ++i)
    nominal += (positions[i + 1] * positions[i].inverse()).translation().norm();
  nominal /= static_cast<double>(positions.size() - 1);
  for (auto& s : samples) {
    s.cameraFromTarget = Rigid3(
        geometry::rotationFromRotationVector(rotNoise.vec(rng)) * s.cameraFromTarget.rotation(),
        s.cameraFromTarget.translation() + nominal * trNoise.vec(rng));
    s.baseFromGripper = Rigid3(
        geometry::rotationFromRotationVector(rotNoise.vec(rng)) * s.baseFromGripper.rotation(),
        s.baseFromGripper.translation() + nominal * trNoise.vec(rng));
  }
  handeye::HandEyeOptions options;
  options.motions = handeye::MotionSet::AllPairs;
  options.methods = {handeye::Method::TsaiLenz, handeye::Method::Quaternion,
                     handeye::Method::Nonlinear};
  const auto report = handeye::solveHandEye(samples, options);
  for (size_t m = 0; m < 3; ++m) {
    if (!report || !report->results[m].ok) {
      ++acc[m].failures;
      continue;
    }
    acc[m].add(report->results[m].handEye.inverse(), x);
    if (m == 2)
      addCoverage(report->results[m].uncertainty, report->results[m].handEye, x.inverse(),
                  &acc[m].coverageHits, &acc[m].coverageTotal);
  }
  const auto input = peer::handEyeInput(samples);
  const auto& methods = peer::openCvHandEyeMethods();
  for (size_t m = 0; m < methods.size(); ++m) {
    const auto gripperFromCamera = peer::solveHandEye(input, methods[m].method);
    if (gripperFromCamera)
      acc[3 + m].add(gripperFromCamera->inverse(), x);
    else
      ++acc[3 + m].failures;
  }
}

}  // namespace

void MethodAccumulator::add(const Rigid3& estimate, const Rigid3& truth) {
  sumRot2 += (estimate.rotation() - truth.rotation()).squaredNorm();
  sumTr2 += (estimate.translation() - truth.translation()).squaredNorm();
  ++count;
}

bool runHandEyeCase(const HandEyeCase& c, int trials, std::mt19937& rng, const StopToken& stop,
                    std::vector<MethodAccumulator>* out) {
  std::vector<std::string> names;
  if (c.protocol == HandEyeProtocol::Absolute) {
    names = {"tsai-lenz", "quaternion", "nonlinear"};
    for (const auto& m : peer::openCvHandEyeMethods()) names.push_back(m.name);
  } else {
    names = {"tsai-lenz", "quaternion", "nonlinear", "nonlinear-thesis"};
  }
  out->assign(names.size(), MethodAccumulator{});
  for (size_t m = 0; m < names.size(); ++m) (*out)[m].method = names[m];
  const Noise rotNoise{c.gaussian, c.levelPct / 100.0};
  const Noise trNoise{c.gaussian, c.translationNoise ? c.translationLevelPct / 100.0 : 0.0};
  for (int trial = 0; trial < trials; ++trial) {
    if (stop.stopRequested()) return false;
    if (c.protocol == HandEyeProtocol::Absolute) {
      absoluteTrial(c, rotNoise, trNoise, rng, *out);
      continue;
    }
    const Rigid3 x = randomX(rng, false);
    const auto motions = c.protocol == HandEyeProtocol::Positions ? motionsFromPositions(rng, c.n)
                                                                  : drawnMotions(rng, c.n);
    motionTrial(motions, x, rotNoise, trNoise, rng, *out);
  }
  return true;
}

}  // namespace hew::study::detail
