#include "servo/ServoStudy.h"

#include "geometry/Rotation.h"
#include "servo/InteractionMatrix.h"
#include "servo/detail/StudyRows.h"

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <map>
#include <sstream>

namespace hew::servo {

std::vector<double> ServoStudyOptions::range(double first, double last, double step) {
  std::vector<double> v;
  for (double x = first; x <= last + 1e-9; x += step) v.push_back(std::abs(x) < 1e-12 ? 0.0 : x);
  return v;
}

ServoStudyOptions ServoStudyOptions::quick() {
  ServoStudyOptions o;
  o.depthOffsetsCm = {-50, 0, 50};
  o.rotationsDeg = {-20, 20};
  o.traces = false;
  return o;
}

bool ServoStudyOptions::check(std::string* why) const {
  if (!servo.check(why)) return false;
  for (double e : depthOffsetsCm)
    if (!(e < setup.startCameraFromGripper.translation().z() * 100 - 5)) {
      if (why)
        *why =
            "study servo: a depth offset ε leaves less than 5 cm between the camera and the goal";
      return false;
    }
  return true;
}

ServoRunSummary summariseRun(const ServoRun& run) {
  ServoRunSummary s;
  s.converged = run.converged;
  s.iterations = run.iterations;
  s.stopReason = run.stopReason;
  if (run.history.empty()) return s;
  const Eigen::VectorXd& e0 = run.history.front().errorPx;
  s.initialErrorPx = run.history.front().errorNormPx;
  s.finalErrorPx = run.history.back().errorNormPx;
  s.monotonic = true;
  std::vector<double> decay;
  for (size_t k = 0; k < run.history.size(); ++k) {
    const auto& h = run.history[k];
    s.maxErrorPx = std::max(s.maxErrorPx, h.errorNormPx);
    s.onAxisMaxPx = std::max(s.onAxisMaxPx, h.errorPx.head<2>().norm());
    for (int i = 0; i < h.errorPx.size(); ++i)
      if (std::abs(e0(i)) > 1.0)  // components that start at a pixel or more
        s.maxComponentOvershoot =
            std::max(s.maxComponentOvershoot, std::abs(h.errorPx(i)) / std::abs(e0(i)));
    if (k > 0) {
      const double r = h.errorNormPx / run.history[k - 1].errorNormPx;
      decay.push_back(r);
      if (r > 1.0) s.monotonic = false;
    }
  }
  if (!decay.empty()) {
    s.maxDecay = *std::max_element(decay.begin(), decay.end());
    std::nth_element(decay.begin(), decay.begin() + decay.size() / 2, decay.end());
    s.medianDecay = decay[decay.size() / 2];
  }
  return s;
}

namespace {

std::string fmt(double v, int precision = 4) {
  std::ostringstream o;
  o << std::setprecision(precision) << v;
  return o.str();
}

const JacobianMode kModes[2] = {JacobianMode::Variable, JacobianMode::Constant};

void appendTraces(std::ostringstream& csv, int experiment, char errorCase, JacobianMode mode,
                  const SimulatedServo& sim) {
  csv << std::setprecision(9);
  for (size_t k = 0; k < sim.run.history.size(); ++k) {
    const auto& h = sim.run.history[k];
    csv << experiment << ',' << errorCase << ',' << jacobianModeName(mode) << ',' << h.iteration
        << ',' << h.errorNormPx;
    for (int i = 0; i < h.errorPx.size(); ++i) csv << ',' << h.errorPx(i);
    for (const auto& p : h.featuresPx) csv << ',' << p.x() << ',' << p.y();
    const Eigen::Vector3d t = 100 * sim.trueCameraFromGripper[k].translation();
    csv << ',' << t.x() << ',' << t.y() << ',' << t.z() << '\n';
  }
}

std::string tracesHeader(size_t points) {
  std::ostringstream h;
  h << "experiment,case,jacobian,iteration,error_norm_px";
  for (size_t i = 1; i <= points; ++i) h << ",e_u" << i << "_px,e_v" << i << "_px";
  for (size_t i = 1; i <= points; ++i) h << ",u" << i << "_px,v" << i << "_px";
  h << ",x_cm,y_cm,z_cm\n";
  return h.str();
}

using detail::JacobianError;
using detail::SweepRow;

JacobianError constantJacobianError(const ServoSetup& setup, const geometry::Rigid3& goal) {
  const Eigen::MatrixXd jHat = pointsJacobianPixel(goal, setup.pointsInGripper, setup.intrinsics);
  const Eigen::MatrixXd j =
      pointsJacobianPixel(setup.startCameraFromGripper, setup.pointsInGripper, setup.intrinsics);
  JacobianError e;
  e.relativeError = (jHat - j).norm() / j.norm();
  // The sufficient condition of §5.5 in its 6 × 6 form: Ĵ⁺ J > 0.
  const Eigen::MatrixXd pinv = jHat.completeOrthogonalDecomposition().pseudoInverse();
  const Eigen::MatrixXd m = pinv * j;
  e.minEigen = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(0.5 * (m + m.transpose()))
                   .eigenvalues()
                   .minCoeff();
  e.offsetDeg =
      geometry::angleBetween(goal.rotation(), setup.startCameraFromGripper.rotation()) * 180 / M_PI;
  e.offsetCm = 100 * (goal.translation() - setup.startCameraFromGripper.translation()).norm();
  return e;
}

Expected<std::vector<SweepRow>> sweep(const ServoStudyOptions& o, bool depth,
                                      ProgressSink& progress, const StopToken& stop, double from,
                                      double span) {
  const auto& xs = depth ? o.depthOffsetsCm : o.rotationsDeg;
  std::vector<SweepRow> rows;
  NullProgress quiet;
  for (size_t i = 0; i < xs.size(); ++i) {
    const double x = xs[i];
    const geometry::Rigid3 goal =
        depth ? poseFromDegCm({0, 0, 0}, {0, 0, 150 - x}) : poseFromDegCm({x, x, x}, {0, 0, 150});
    SweepRow row{x, {}};
    for (int m = 0; m < 2; ++m) {
      ServoOptions so = o.servo;
      so.jacobian = kModes[m];
      auto sim = simulateServo(o.setup, goal, Perturbation{}, so, quiet, stop);
      if (!sim) return sim.status();
      row.run[m] = summariseRun(sim->run);
    }
    rows.push_back(row);
    progress.report(
        from + span * (i + 1) / xs.size(),
        std::string(depth ? "§5.8 depth sweep, ε = " : "§5.8 rotation sweep, β = ") + fmt(x));
  }
  return rows;
}

std::string sweepCsv(const std::vector<SweepRow>& rows, const char* key) {
  std::ostringstream csv;
  csv << key << ",iterations_variable,converged_variable,iterations_constant,converged_constant\n";
  for (const auto& r : rows)
    csv << r.x << ',' << r.run[0].iterations << ',' << r.run[0].converged << ','
        << r.run[1].iterations << ',' << r.run[1].converged << '\n';
  return csv.str();
}

}  // namespace

Expected<ServoStudyTables> runServoStudy(const ServoStudyOptions& o, ProgressSink& progress,
                                         const StopToken& stop) {
  std::string why;
  if (!o.check(&why)) return Status::invalidInput(why);
  ServoStudyTables t;
  std::ostringstream exps, traces, jcsv;
  exps << "experiment,case,jacobian,converged,iterations,initial_error_px,final_error_px,max_error_"
          "px,"
          "monotonic,median_decay,max_decay,max_component_overshoot,on_axis_max_px,stop_reason\n";
  traces << tracesHeader(o.setup.pointsInGripper.size());
  NullProgress quiet;
  const auto experiments = thesisExperiments();
  const size_t total = experiments.size() * allErrorCases().size() * 2;
  std::vector<JacobianError> jerr;
  jcsv << "experiment,offset_deg,offset_cm,constant_jacobian_relative_error,min_eigenvalue_sym_"
          "pinvJhat_J\n";
  for (const auto& ex : experiments) {
    JacobianError je = constantJacobianError(o.setup, ex.goalCameraFromGripper);
    je.experiment = ex.id;
    jerr.push_back(je);
    jcsv << ex.id << ',' << fmt(je.offsetDeg) << ',' << fmt(je.offsetCm) << ','
         << fmt(je.relativeError) << ',' << fmt(je.minEigen) << '\n';
    for (ErrorCase c : allErrorCases())
      for (JacobianMode mode : kModes) {
        ServoOptions so = o.servo;
        so.jacobian = mode;
        auto sim =
            simulateServo(o.setup, ex.goalCameraFromGripper, perturbationFor(c), so, quiet, stop);
        if (!sim) return sim.status();
        ServoRunSummary s = summariseRun(sim->run);
        s.experiment = ex.id, s.errorCase = errorCaseLetter(c), s.jacobian = mode;
        t.runs.push_back(s);
        exps << s.experiment << ',' << s.errorCase << ',' << jacobianModeName(mode) << ','
             << s.converged << ',' << s.iterations << ',' << fmt(s.initialErrorPx, 6) << ','
             << fmt(s.finalErrorPx, 6) << ',' << fmt(s.maxErrorPx, 6) << ',' << s.monotonic << ','
             << fmt(s.medianDecay, 6) << ',' << fmt(s.maxDecay, 6) << ','
             << fmt(s.maxComponentOvershoot, 6) << ',' << fmt(s.onAxisMaxPx, 6) << ",\""
             << s.stopReason << "\"\n";
        if (o.traces) appendTraces(traces, ex.id, s.errorCase, mode, *sim);
        progress.report(0.6 * t.runs.size() / total, "§5.7 experiment " + std::to_string(ex.id) +
                                                         " case " + std::string(1, s.errorCase) +
                                                         " " + jacobianModeName(mode));
      }
  }
  auto depth = sweep(o, true, progress, stop, 0.6, 0.2);
  if (!depth) return depth.status();
  auto rotation = sweep(o, false, progress, stop, 0.8, 0.2);
  if (!rotation) return rotation.status();
  t.experimentsCsv = exps.str();
  t.tracesCsv = o.traces ? traces.str() : std::string();
  t.jacobianErrorCsv = jcsv.str();
  t.depthSweepCsv = sweepCsv(*depth, "epsilon_cm");
  t.rotationSweepCsv = sweepCsv(*rotation, "beta_deg");
  t.summaryMarkdown = detail::summaryMarkdown(o, t.runs, jerr, *depth, *rotation);
  return t;
}

}  // namespace hew::servo
