#include "study/ProjectionStudy.h"

#include "camera/ProjectionMatrix.h"
#include "geometry/LookAt.h"
#include "geometry/Rotation.h"
#include "handeye/HandEye.h"
#include "handeye/ProjectionHandEye.h"
#include "study/StudyMarkdown.h"
#include "study/StudyNoise.h"
#include "study/detail/CaseRunner.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>

namespace hew::study {

namespace {

using geometry::Rigid3;

const char* const kMethods[] = {"tsai-lenz", "quaternion", "nonlinear"};

struct Accumulator {
  double angleDeg = 0, distanceMm = 0, rotationSumSq = 0, translationRel = 0;
  int count = 0, failures = 0;
};

Eigen::Matrix3d intrinsics() {
  Eigen::Matrix3d k;
  k << 1000, 0, 320, 0, 1000, 240, 0, 0, 1;
  return k;
}

std::vector<Eigen::Vector3d> rigPoints() {
  std::vector<Eigen::Vector3d> points;
  for (int depth = 0; depth < 5; ++depth)
    for (int row = 0; row < 9; ++row)
      for (int col = 0; col < 10; ++col)
        points.emplace_back(-0.15 + col * 0.3 / 9.0, -0.1 + row * 0.2 / 8.0, 0.0125 * depth);
  return points;
}

// A camera 0.6–1.0 m from the rig centre, within 40° of its normal (+z), looking at it.
Rigid3 cameraFromTarget(std::mt19937& rng) {
  std::uniform_real_distribution<double> distance(0.6, 1.0), u(0.0, 1.0);
  const double tilt = std::acos(1.0 - u(rng) * (1.0 - std::cos(40.0 / kDegPerRad)));
  const double azimuth = 2.0 * kPi * u(rng), roll = 2.0 * kPi * u(rng);
  const Eigen::Vector3d centre(0.0, 0.0, 0.025);
  const Eigen::Vector3d position =
      centre + distance(rng) * Eigen::Vector3d(std::sin(tilt) * std::cos(azimuth),
                                               std::sin(tilt) * std::sin(azimuth), std::cos(tilt));
  return geometry::worldFromCameraLookingAt(position, centre, roll).inverse();
}

// Lines of sight of a 5 × 5 pixel grid of image 1 in the gripper frame; truth and estimate.
void addLineErrors(const std::vector<handeye::Line3>& truth,
                   const std::vector<handeye::Line3>& estimate, double depth, Accumulator& a) {
  double angle = 0.0, distance = 0.0;
  for (size_t k = 0; k < truth.size(); ++k) {
    const double c = std::min(1.0, std::abs(truth[k].direction.dot(estimate[k].direction)));
    angle += std::acos(c) * kDegPerRad;
    const Eigen::Vector3d p = truth[k].point + depth * truth[k].direction;
    const Eigen::Vector3d d = p - estimate[k].point;
    distance += (d - d.dot(estimate[k].direction) * estimate[k].direction).norm() * 1000.0;
  }
  a.angleDeg += angle / static_cast<double>(truth.size());
  a.distanceMm += distance / static_cast<double>(truth.size());
}

std::vector<Eigen::Vector2d> pixelGrid() {
  std::vector<Eigen::Vector2d> px;
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 5; ++j) px.emplace_back(40.0 + 140.0 * i, 40.0 + 100.0 * j);
  return px;
}

handeye::Line3 cameraLine(const Eigen::Matrix3d& k, const Rigid3& gripperFromCamera,
                          const Eigen::Vector2d& px) {
  handeye::Line3 line;
  line.point = gripperFromCamera.translation();
  line.direction =
      (gripperFromCamera.rotation() * (k.inverse() * Eigen::Vector3d(px(0), px(1), 1.0)))
          .normalized();
  return line;
}

handeye::HandEyeOptions solverOptions() {
  handeye::HandEyeOptions o;
  o.methods = {handeye::Method::TsaiLenz, handeye::Method::Quaternion, handeye::Method::Nonlinear};
  o.motions = handeye::MotionSet::First;
  o.computeUncertainty = false;
  o.validate = false;
  return o;
}

void addResult(const handeye::MethodResult& r, const std::vector<handeye::Line3>& estimate,
               const std::vector<handeye::Line3>& truth, double depth, Accumulator& a) {
  addLineErrors(truth, estimate, depth, a);
  a.rotationSumSq += r.motionResiduals.thesis.rotationSumSq;
  a.translationRel += r.motionResiduals.thesis.translationRelative;
  ++a.count;
}

// One trial: both formulations on the same images and robot poses. acc[0..2] AX = XB,
// acc[3..5] MY = M'YB.
void trial(const ProjectionCase& c, std::mt19937& rng, const std::vector<Eigen::Vector3d>& rig,
           std::vector<Accumulator>& acc) {
  const Eigen::Matrix3d k = intrinsics();
  const Rigid3 cameraFromGripper(haarRotation(rng), 0.157 * randomDirection(rng));
  const Rigid3 baseFromTarget(haarRotation(rng), Eigen::Vector3d(0.6, 0.1, 0.2));
  std::normal_distribution<double> g;
  std::vector<handeye::PoseSample> classical;
  std::vector<handeye::ProjectionSample> projective;
  std::vector<camera::ProjectionMatrix> ms;
  Rigid3 firstCameraFromTarget;
  for (int i = 0; i < c.n; ++i) {
    const Rigid3 a = cameraFromTarget(rng);
    if (i == 0) firstCameraFromTarget = a;
    Rigid3 b = baseFromTarget * a.inverse() * cameraFromGripper;  // baseFromGripper
    const Eigen::Vector3d dr(g(rng), g(rng), g(rng)), dt(g(rng), g(rng), g(rng));
    b = Rigid3(
        b.rotation() * geometry::rotationFromRotationVector(dr * c.robotSigmaDeg / kDegPerRad),
        b.translation() + dt * c.robotSigmaMm / 1000.0);
    std::vector<Eigen::Vector2d> pixels;
    for (const auto& p : rig) {
      const Eigen::Vector3d q = k * (a * p);
      pixels.emplace_back(q(0) / q(2) + c.imageSigmaPx * g(rng),
                          q(1) / q(2) + c.imageSigmaPx * g(rng));
    }
    const auto m = camera::projectionFaugerasToscani(rig, pixels);
    const auto dec =
        m ? camera::decomposeProjection(*m) : Expected<camera::ProjectionDecomposition>(m.status());
    if (!m || !dec) {
      for (auto& x : acc) ++x.failures;
      return;
    }
    ms.push_back(*m);
    classical.push_back({std::to_string(i), b, dec->cameraFromWorld});
    projective.push_back({std::to_string(i), b, *m});
  }
  const Rigid3 gripperFromCamera = cameraFromGripper.inverse();
  const double depth = firstCameraFromTarget.translation().norm();
  std::vector<handeye::Line3> truth;
  for (const auto& px : pixelGrid()) truth.push_back(cameraLine(k, gripperFromCamera, px));

  const auto options = solverOptions();
  const auto axxb = handeye::solveHandEye(classical, options);
  const auto k1 = camera::decomposeProjection(ms[0]);
  for (size_t m = 0; m < 3; ++m) {
    if (!axxb || !axxb->results[m].ok || !k1) {
      ++acc[m].failures;
      continue;
    }
    std::vector<handeye::Line3> estimate;
    for (const auto& px : pixelGrid())
      estimate.push_back(cameraLine(k1->K, axxb->results[m].handEye, px));
    addResult(axxb->results[m], estimate, truth, depth, acc[m]);
  }
  const auto mymyb = handeye::solveProjectionHandEye(projective, options);
  for (size_t m = 0; m < 3; ++m) {
    if (!mymyb || !mymyb->handEye.results[m].ok) {
      ++acc[3 + m].failures;
      continue;
    }
    std::vector<handeye::Line3> estimate;
    for (const auto& px : pixelGrid())
      estimate.push_back(
          handeye::lineOfSightInGripper(ms[0], mymyb->targetFromGripper[m], px(0), px(1)));
    addResult(mymyb->handEye.results[m], estimate, truth, depth, acc[3 + m]);
  }
}

}  // namespace

bool ProjectionStudyOptions::check(std::string* why) const {
  const bool casesOk = std::all_of(cases.begin(), cases.end(), [](const ProjectionCase& c) {
    return c.n >= 3 && c.n <= 100 && c.imageSigmaPx >= 0.0 && c.robotSigmaDeg >= 0.0 &&
           c.robotSigmaMm >= 0.0;
  });
  if (trials >= 1 && trials <= 1000000 && threads >= 0 && casesOk) return true;
  if (why != nullptr)
    *why = "trials must be from 1 to 1000000 (not " + std::to_string(trials) +
           "), threads ≥ 0, and each case's n from 3 to 100 with noise ≥ 0";
  return false;
}

std::vector<ProjectionCase> projectionStudyCases() {
  std::vector<ProjectionCase> cases;
  for (int n : {7, 6})
    for (double sigma : {0.1, 0.2, 0.5, 1.0}) cases.push_back({n, sigma, 0.0, 0.0});
  cases.push_back({7, 0.2, 0.05, 0.2});  // the thesis' situation: M precise, the robot less
  return cases;
}

Expected<std::vector<ProjectionStudyRow>> runProjectionStudy(const ProjectionStudyOptions& o,
                                                             ProgressSink& progress,
                                                             const StopToken& stop) {
  std::string why;
  if (!o.check(&why)) return Status::invalidInput("study projection: " + why);
  const auto cases = o.cases.empty() ? projectionStudyCases() : o.cases;
  const auto rig = rigPoints();
  std::vector<std::vector<Accumulator>> results(cases.size());
  const Status st =
      detail::runCases(cases.size(), o.threads, "study projection", progress, stop, [&](size_t k) {
        std::mt19937 rng = caseGenerator(o.seed, static_cast<std::uint32_t>(k));
        results[k].assign(6, Accumulator{});
        for (int t = 0; t < o.trials; ++t) {
          if (stop.stopRequested()) return false;
          trial(cases[k], rng, rig, results[k]);
        }
        return true;
      });
  if (!st.isOk()) return st;
  std::vector<ProjectionStudyRow> rows;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (size_t k = 0; k < cases.size(); ++k)
    for (size_t m = 0; m < 6; ++m) {
      const Accumulator& a = results[k][m];
      const double n = a.count > 0 ? a.count : nan;
      rows.push_back({cases[k], m < 3 ? "AX = XB" : "MY = M'YB", kMethods[m % 3], a.angleDeg / n,
                      a.distanceMm / n, a.rotationSumSq / n, a.translationRel / n, a.count,
                      a.failures});
    }
  return rows;
}

std::string projectionStudyCsv(const std::vector<ProjectionStudyRow>& rows) {
  std::ostringstream csv;
  csv << std::setprecision(6)
      << "n,image_sigma_px,robot_sigma_deg,robot_sigma_mm,formulation,method,line_angle_deg,"
         "line_distance_mm,residual_rotation_sum_sq,residual_translation_rel,solved,failures\n";
  for (const auto& r : rows)
    csv << r.c.n << ',' << r.c.imageSigmaPx << ',' << r.c.robotSigmaDeg << ',' << r.c.robotSigmaMm
        << ",\"" << r.formulation << "\"," << r.method << ',' << r.lineAngleDeg << ','
        << r.lineDistanceMm << ',' << r.residualRotationSumSq << ',' << r.residualTranslationRel
        << ',' << r.solved << ',' << r.failures << '\n';
  return csv.str();
}

std::vector<ThesisClaim> projectionThesisClaims(const std::vector<ProjectionStudyRow>& rows) {
  int comparisons = 0, better = 0;
  for (size_t i = 0; i + 5 < rows.size(); i += 6)
    for (size_t m = 0; m < 3; ++m) {
      const auto& a = rows[i + m];
      const auto& b = rows[i + 3 + m];
      ++comparisons;
      better += b.lineAngleDeg < a.lineAngleDeg && b.lineDistanceMm < a.lineDistanceMm ? 1 : 0;
    }
  if (comparisons == 0) return {};
  return {thesisClaim(
      "2.2-2.3/projective-more-accurate", "Tab. 2.2–2.3",
      "the new formulation (MY = M'YB) gives more accurate results than the classical one",
      "lower line-of-sight errors (angle and distance) in " + std::to_string(better) + "/" +
          std::to_string(comparisons) + " rows",
      better == comparisons      ? ClaimVerdict::Reproduced
      : better * 2 > comparisons ? ClaimVerdict::PartlyReproduced
                                 : ClaimVerdict::NotReproduced)};
}

std::string projectionStudyMarkdown(const std::vector<ProjectionStudyRow>& rows) {
  std::ostringstream out;
  int trials = 0;
  for (const auto& r : rows) trials = std::max(trials, r.solved + r.failures);
  out << "Line-of-sight error in the gripper frame (angle / distance at the rig), then the "
         "thesis' residuals (Σ rotation² / relative translation), "
      << trials << " configurations per row:\n\n"
      << md::row({"n", "image σ", "robot σ", "method", "AX = XB", "MY = M'YB", "residuals AX = XB",
                  "residuals MY = M'YB"})
      << md::rule(8);
  for (size_t i = 0; i + 5 < rows.size(); i += 6)
    for (size_t m = 0; m < 3; ++m) {
      const auto& a = rows[i + m];
      const auto& b = rows[i + 3 + m];
      auto line = [](const ProjectionStudyRow& r) {
        return md::fixed(r.lineAngleDeg, 4) + "° / " + md::fixed(r.lineDistanceMm, 3) + " mm";
      };
      auto residuals = [](const ProjectionStudyRow& r) {
        return md::fixed(r.residualRotationSumSq, 6) + " / " +
               md::fixed(r.residualTranslationRel, 6);
      };
      const std::string robot = a.c.robotSigmaDeg > 0.0 ? md::fixed(a.c.robotSigmaDeg, 2) + "°, " +
                                                              md::fixed(a.c.robotSigmaMm, 1) + " mm"
                                                        : "0";
      out << md::row({std::to_string(a.c.n), md::fixed(a.c.imageSigmaPx, 1) + " px", robot,
                      a.method, line(a), line(b), residuals(a), residuals(b)});
    }
  out << "\n" << claimsMarkdown(projectionThesisClaims(rows));
  return out.str();
}

}  // namespace hew::study
