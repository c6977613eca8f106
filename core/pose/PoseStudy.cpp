#include "pose/PoseStudy.h"

#include "geometry/Rotation.h"
#include "geometry/Units.h"
#include "pose/PoseSolver.h"
#include "pose/PoseStudySummary.h"
#include "pose/detail/PoseStudyScenes.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <tuple>

namespace hew::pose {
namespace {

using geometry::kRadPerDeg;
using namespace detail::study;

// Sums over the trials of one configuration; cell() gives the means.
struct Accumulator {
  int trials = 0, failures = 0, coplanar = 0, dropped = 0, best = 0, residuals = 0;
  double orientation = 0, position = 0, iterations = 0, run = 0, bestIterations = 0;
  double defect = 0, residual = 0, reference = 0;

  // The orientation error in degrees (section 4.10.1; PoseStudy.h for raw rows), NaN on
  // failure.
  double add(const Expected<PoseResult>& r, const geometry::Rigid3& truth) {
    ++trials;
    if (!r) {
      ++failures;
      return NAN;
    }
    const Eigen::Matrix3d& m = r->cameraFromObject.rotation();
    const double e = geometry::rotationAngle(truth.rotation().transpose() * m) / kRadPerDeg;
    orientation += e;
    position += (r->cameraFromObject.translation() - truth.translation()).norm() /
                truth.translation().norm();
    iterations += r->iterations;
    run += r->iterationsRun;
    defect += (m * m.transpose() - Eigen::Matrix3d::Identity()).norm();
    if (r->coplanar) {
      ++coplanar;
      if (r->iterationsRun > r->iterations) ++dropped;
      if (!r->solutions.empty()) {
        bestIterations += r->solutions[0].iterations;
        ++best;
      }
    }
    return e;
  }
  void addResiduals(const PoseResult& r, const Scene& s) {
    double sum = 0;
    for (size_t i = 0; i < s.model.size(); ++i) {
      const double e =
          (projectToPixel(s.intrinsics, r.cameraFromObject * s.model[i]) - s.pixels[i]).norm();
      sum += e;
      if (static_cast<int>(i) == r.referencePoint) reference += e;
    }
    residual += sum / static_cast<double>(s.model.size());
    ++residuals;
  }
  PoseStudyCell cell() const {
    PoseStudyCell c;
    c.trials = trials;
    c.failures = failures;
    const int ok = trials - failures;
    auto mean = [](double sum, int n) { return n > 0 ? sum / n : NAN; };
    c.orientationDeg = mean(orientation, ok);
    c.positionRel = mean(position, ok);
    c.iterations = mean(iterations, ok);
    c.iterationsRun = mean(run, ok);
    c.orthogonalityDefect = mean(defect, ok);
    c.bestBranchIterations = mean(bestIterations, best);
    c.droppedBranchPct = coplanar > 0 ? 100.0 * dropped / coplanar : NAN;
    c.residualPx = mean(residual, residuals);
    c.referenceResidualPx = mean(reference, residuals);
    return c;
  }
};

struct PairedSum {
  int n = 0;
  double sum = 0, sumSquares = 0;
  void add(double d) {
    ++n;
    sum += d;
    sumSquares += d * d;
  }
};

struct StudyMethod {
  const char* name;
  PoseMethod method;
  bool rawRows = false;
};

const StudyMethod kRawRows{"paraperspective-raw-rows", PoseMethod::Paraperspective, true};
StudyMethod named(PoseMethod m) { return {poseMethodName(m), m}; }

Expected<PoseResult> estimate(const StudyMethod& m, const Scene& s, PoseOptions o) {
  if (m.rawRows) o.orthogonalizeAtConvergence = false;
  return estimatePose(m.method, s.model, s.pixels, s.intrinsics, o);
}

PoseOptions studyPoseOptions(double tolerance, ReferencePointRule reference) {
  PoseOptions o;
  o.maxReprojectionRmsPx = 0.0;  // the study measures every pose, however poor
  o.epsilonTolerance = tolerance;
  o.reference = reference;
  return o;
}

constexpr double kLibraryTolerance = PoseOptions{}.epsilonTolerance;

// A: fig. 4.12–4.14.
Status runAccuracy(const PoseStudyOptions& o, std::mt19937& rng, ProgressSink& progress,
                   const StopToken& stop, PoseStudyNumbers& out) {
  const StudyMethod methods[] = {named(PoseMethod::WeakPerspective),
                                 kRawRows,
                                 named(PoseMethod::Paraperspective),
                                 named(PoseMethod::ParaperspectiveOrthogonal),
                                 named(PoseMethod::ParaperspectiveRefined),
                                 named(PoseMethod::Nonlinear),
                                 named(PoseMethod::OpenCvIterative),
                                 named(PoseMethod::OpenCvEpnp),
                                 named(PoseMethod::OpenCvSqpnp)};
  std::map<std::tuple<std::string, std::string, int, std::string>, Accumulator> acc;
  std::map<std::tuple<std::string, std::string, int>, PairedSum> paired;
  const PoseOptions po = studyPoseOptions(kLibraryTolerance, ReferencePointRule::First);
  int done = 0;
  for (const ObjectModel& object : {tetrahedron(), cube()}) {
    for (const NoiseModel& noise : kNoiseModels) {
      if (object.name != std::string("tetrahedron") && noise.name != std::string("gauss-1px"))
        continue;  // fig. 4.13: the cube with σ = 1 px
      for (int d = 2; d <= 26; d += 2) {
        if (stop.stopRequested()) return Status::cancelled("pose study cancelled");
        for (int r = 0; r < o.rotations; ++r) {
          const geometry::Rigid3 truth(eulerRotation(rng), Eigen::Vector3d(0, 0, d * kSize));
          const Scene s = noisyScene(object.points, truth, noise, rng);
          double raw = NAN, each = NAN;
          for (const StudyMethod& m : methods) {
            const double e =
                acc[{object.name, noise.name, d, m.name}].add(estimate(m, s, po), truth);
            if (m.rawRows) raw = e;
            if (m.method == PoseMethod::ParaperspectiveOrthogonal) each = e;
          }
          if (std::isfinite(raw) && std::isfinite(each))
            paired[{object.name, noise.name, d}].add(raw - each);
        }
      }
      progress.report(0.6 * ++done / 7, std::string("accuracy ") + object.name + " " + noise.name);
    }
  }
  for (const auto& [key, a] : acc)
    out.accuracy.push_back(
        {std::get<0>(key), std::get<1>(key), std::get<2>(key), std::get<3>(key), a.cell()});
  for (const auto& [key, p] : paired) {
    const double mean = p.sum / p.n;
    const double var = p.n > 1 ? (p.sumSquares - p.n * mean * mean) / (p.n - 1) : NAN;
    out.paired.push_back({std::get<0>(key), std::get<1>(key), std::get<2>(key), kRawRows.name,
                          poseMethodName(PoseMethod::ParaperspectiveOrthogonal), p.n, mean,
                          std::sqrt(std::max(0.0, var) / p.n)});
  }
  return Status::ok();
}

// B: fig. 4.15–4.16.
Status runConvergence(const PoseStudyOptions& o, std::mt19937& rng, const StopToken& stop,
                      PoseStudyNumbers& out) {
  std::map<std::tuple<int, std::string, double, int, std::string>, Accumulator> acc;
  const NoiseModel gauss = kNoiseModels[0];
  for (int angle : {23, 30, 35}) {
    for (int d = 2; d <= 26; d += 2) {
      if (stop.stopRequested()) return Status::cancelled("pose study cancelled");
      for (int r = 0; r < o.rotations; ++r) {
        const double z = d * kSize;
        const geometry::Rigid3 truth(eulerRotation(rng),
                                     Eigen::Vector3d(z * std::tan(angle * kRadPerDeg), 0, z));
        const Scene s = noisyScene(tetrahedron().points, truth, gauss, rng);
        for (double tol : {o.thesisTolerance, kLibraryTolerance})
          for (auto [rule, name] :
               {std::pair{ReferencePointRule::First, "corner"},
                {ReferencePointRule::ClosestToImageCentroid, "nearest-centroid"}})
            for (PoseMethod m : {PoseMethod::WeakPerspective, PoseMethod::Paraperspective})
              acc[{angle, name, tol, d, poseMethodName(m)}].add(
                  estimate(named(m), s, studyPoseOptions(tol, rule)), truth);
      }
    }
  }
  for (const auto& [k, a] : acc)
    out.convergence.push_back(
        {std::get<0>(k), std::get<1>(k), std::get<2>(k), std::get<3>(k), std::get<4>(k), a.cell()});
  return Status::ok();
}

// T1: Tab. 4.1 analogue.
Status runPointCounts(const PoseStudyOptions& o, std::mt19937& rng, const StopToken& stop,
                      PoseStudyNumbers& out) {
  const std::vector<Eigen::Vector3d> house = houseModel();
  const Eigen::Vector3d centre(0.5 * kSize, 0.5 * kSize, 0.7 * kSize);
  const NoiseModel uniform = kNoiseModels[1];
  std::uniform_real_distribution<double> distance(out.pointCountDistanceMin,
                                                  out.pointCountDistanceMax);
  std::map<std::tuple<int, double, std::string>, Accumulator> acc;
  for (int n = 4; n <= 11; ++n) {
    if (stop.stopRequested()) return Status::cancelled("pose study cancelled");
    const std::vector<Eigen::Vector3d> model(house.begin(), house.begin() + n);
    for (int r = 0; r < o.rotations; ++r) {
      const Eigen::Matrix3d rotation = eulerRotation(rng);
      const geometry::Rigid3 truth(
          rotation, Eigen::Vector3d(0, 0, distance(rng) * kSize) - rotation * centre);
      const Scene s = noisyScene(model, truth, uniform, rng);
      for (double tol : out.toleranceSweep)
        acc[{n, tol, "paraperspective"}].add(
            estimate(named(PoseMethod::Paraperspective), s,
                     studyPoseOptions(tol, ReferencePointRule::ClosestToImageCentroid)),
            truth);
      acc[{n, kLibraryTolerance, "nonlinear"}].add(
          estimate(named(PoseMethod::Nonlinear), s,
                   studyPoseOptions(kLibraryTolerance, ReferencePointRule::ClosestToImageCentroid)),
          truth);
    }
  }
  for (const auto& [k, a] : acc)
    out.pointCounts.push_back({std::get<0>(k), std::get<1>(k), std::get<2>(k), a.cell()});
  return Status::ok();
}

// C: fig. 4.18.
Status runCoplanarAccuracy(const PoseStudyOptions& o, std::mt19937& rng, const StopToken& stop,
                           PoseStudyNumbers& out) {
  const PoseMethod methods[] = {
      PoseMethod::WeakPerspective, PoseMethod::Paraperspective, PoseMethod::ParaperspectiveRefined,
      PoseMethod::Nonlinear,       PoseMethod::OpenCvIterative, PoseMethod::OpenCvEpnp,
      PoseMethod::OpenCvSqpnp,     PoseMethod::OpenCvIppe};
  const PoseOptions po =
      studyPoseOptions(kLibraryTolerance, ReferencePointRule::ClosestToOpticalAxis);
  const NoiseModel uniform = kNoiseModels[1];
  std::map<std::tuple<int, int, std::string>, Accumulator> acc;
  for (int d : {4, 8, 16}) {
    for (int el = 10; el <= 90; el += 5) {
      if (stop.stopRequested()) return Status::cancelled("pose study cancelled");
      for (int az = 0; az < o.azimuths; ++az) {
        const geometry::Rigid3 truth =
            viewOfPlane(d * kSize, el * kRadPerDeg, 2.0 * M_PI * az / o.azimuths);
        const Scene s = noisyScene(planeOfEight(), truth, uniform, rng);
        for (PoseMethod m : methods)
          acc[{d, el, poseMethodName(m)}].add(estimate(named(m), s, po), truth);
      }
    }
  }
  for (const auto& [k, a] : acc)
    out.coplanar.push_back({std::get<0>(k), std::get<1>(k), std::get<2>(k), a.cell()});
  return Status::ok();
}

// D: fig. 4.19, with the weak/para agreement.
Status runAmbiguity(const PoseStudyOptions& o, std::mt19937& rng, const StopToken& stop,
                    PoseStudyNumbers& out) {
  std::map<std::tuple<double, int, int, std::string>, std::pair<int, int>> count;
  AmbiguityAgreement& agree = out.agreement;
  double differenceSum = 0, differenceMax = 0;
  for (double noise : {0.5, 1.0}) {
    PoseOptions po = studyPoseOptions(kLibraryTolerance, ReferencePointRule::ClosestToOpticalAxis);
    po.ambiguityThresholdPx = noise;
    const NoiseModel uniform{"uniform", 0.0, noise, 0.0, 0.0};
    for (int d : {4, 8, 16}) {
      for (int el = 10; el <= 90; el += 5) {
        if (stop.stopRequested()) return Status::cancelled("pose study cancelled");
        for (int az = 0; az < o.azimuths; ++az) {
          const geometry::Rigid3 truth =
              viewOfPlane(d * kSize, el * kRadPerDeg, 2.0 * M_PI * az / o.azimuths);
          const Scene s = noisyScene(squareOfFour(), truth, uniform, rng);
          Expected<PoseResult> result[3] = {Status::internal(""), Status::internal(""),
                                            Status::internal("")};
          const PoseMethod methods[3] = {PoseMethod::WeakPerspective, PoseMethod::Paraperspective,
                                         PoseMethod::OpenCvIppe};
          for (int m = 0; m < 3; ++m) {
            result[m] = estimate(named(methods[m]), s, po);
            auto& c = count[{noise, d, el, poseMethodName(methods[m])}];
            ++c.second;
            if (result[m] && result[m]->ambiguous) ++c.first;
          }
          const Expected<PoseResult>& w = result[0];
          const Expected<PoseResult>& p = result[1];
          ++agree.trials;
          if (bool(w) == bool(p) && (!w || w->ambiguous == p->ambiguous)) ++agree.sameVerdict;
          if (w && p) {
            ++agree.bothSolved;
            if (w->referencePoint == 0 && p->referencePoint == 0) ++agree.referenceOnAxis;
            const double diff = geometry::angleBetween(w->cameraFromObject.rotation(),
                                                       p->cameraFromObject.rotation()) /
                                kRadPerDeg;
            differenceSum += diff;
            if (diff > 1.0) ++agree.differentBest;
            differenceMax = std::max(differenceMax, diff);
          }
        }
      }
    }
  }
  agree.meanPoseDifferenceDeg = agree.bothSolved ? differenceSum / agree.bothSolved : NAN;
  agree.maxPoseDifferenceDeg = differenceMax;
  for (const auto& [k, c] : count)
    out.ambiguity.push_back(
        {std::get<0>(k), std::get<1>(k), std::get<2>(k), std::get<3>(k), c.second, c.first});
  return Status::ok();
}

// T3: Tab. 4.2–4.3 analogue.
Status runCoplanarIterations(const PoseStudyOptions& o, std::mt19937& rng, const StopToken& stop,
                             PoseStudyNumbers& out) {
  std::map<std::tuple<int, double, std::string>, Accumulator> acc;
  const NoiseModel uniform = kNoiseModels[1];
  const Eigen::Vector3d centre(0.5 * kSize, 0.5 * kSize, 0.0);
  for (int el : {30, 60, 80}) {
    if (stop.stopRequested()) return Status::cancelled("pose study cancelled");
    for (int az = 0; az < o.azimuths; ++az) {
      const geometry::Rigid3 truth =
          viewOfPlane(out.coplanarIterationDistance * kSize, el * kRadPerDeg,
                      2.0 * M_PI * az / o.azimuths, centre);
      const Scene s = noisyScene(squareOfFour(), truth, uniform, rng);
      auto add = [&](PoseMethod m, double tol) {
        const auto r = estimate(named(m), s,
                                studyPoseOptions(tol, ReferencePointRule::ClosestToImageCentroid));
        Accumulator& a = acc[{el, tol, poseMethodName(m)}];
        a.add(r, truth);
        if (r) a.addResiduals(*r, s);
      };
      for (double tol : {o.thesisTolerance, kLibraryTolerance})
        for (PoseMethod m : {PoseMethod::WeakPerspective, PoseMethod::Paraperspective}) add(m, tol);
      add(PoseMethod::Nonlinear, kLibraryTolerance);
    }
  }
  for (const auto& [k, a] : acc)
    out.coplanarIterations.push_back({std::get<0>(k), std::get<1>(k), std::get<2>(k), a.cell()});
  return Status::ok();
}

std::vector<double> toleranceSweep(double thesisTolerance) {
  std::vector<double> sweep = {1e-3, 1e-4, 1e-5, 1e-6, 1e-7, 1e-8, 1e-9, kLibraryTolerance};
  if (std::find(sweep.begin(), sweep.end(), thesisTolerance) == sweep.end())
    sweep.push_back(thesisTolerance);
  std::sort(sweep.begin(), sweep.end(), std::greater<double>());
  return sweep;
}

}  // namespace

bool PoseStudyOptions::check(std::string* why) const {
  if (rotations < 1 || azimuths < 1) {
    if (why) *why = "rotations and azimuths must be at least 1";
    return false;
  }
  if (!(thesisTolerance > 0) || !std::isfinite(thesisTolerance)) {
    if (why) *why = "thesisTolerance must be a positive number";
    return false;
  }
  return true;
}

PoseStudyOptions PoseStudyOptions::quick() {
  PoseStudyOptions o;
  o.rotations = 20;
  o.azimuths = 12;
  return o;
}

Expected<PoseStudyTables> runPoseStudy(const PoseStudyOptions& o, ProgressSink& progress,
                                       const StopToken& stop) {
  std::string why;
  if (!o.check(&why)) return Status::invalidInput(why);
  std::mt19937 rng(o.seed);
  PoseStudyTables out;
  PoseStudyNumbers& n = out.numbers;
  n.rotations = o.rotations;
  n.azimuths = o.azimuths;
  n.seed = o.seed;
  n.thesisTolerance = o.thesisTolerance;
  n.libraryTolerance = kLibraryTolerance;
  n.toleranceSweep = toleranceSweep(o.thesisTolerance);
  if (Status s = runAccuracy(o, rng, progress, stop, n); !s) return s;
  if (Status s = runConvergence(o, rng, stop, n); !s) return s;
  progress.report(0.7, "convergence");
  if (Status s = runPointCounts(o, rng, stop, n); !s) return s;
  progress.report(0.8, "iterations against the number of points");
  if (Status s = runCoplanarAccuracy(o, rng, stop, n); !s) return s;
  progress.report(0.9, "coplanar accuracy");
  if (Status s = runAmbiguity(o, rng, stop, n); !s) return s;
  if (Status s = runCoplanarIterations(o, rng, stop, n); !s) return s;
  progress.report(1.0, "coplanar ambiguity and iterations");
  out.accuracyCsv = accuracyCsv(n);
  out.convergenceCsv = convergenceCsv(n);
  out.coplanarCsv = coplanarCsv(n);
  out.ambiguityCsv = ambiguityCsv(n);
  out.iterationsCsv = iterationsCsv(n);
  out.summaryMarkdown = poseStudySummary(n);
  return out;
}

}  // namespace hew::pose
