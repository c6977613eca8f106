#pragma once
// `study servo`: thesis §5.7 (experiments 1–3 × error cases a–f × both Jacobians) and §5.8
// (iterations against a depth offset ε and against a rotation β), as CSV tables and a
// Markdown summary that puts the measured numbers beside the thesis' claims.

#include "base/Progress.h"
#include "base/Status.h"
#include "servo/ServoScenario.h"

#include <string>
#include <vector>

namespace hew::servo {

struct ServoStudyOptions {
  ServoSetup setup;
  ServoOptions servo;  // gain, period, tolerance; the Jacobian mode is set per run
  // §5.8: final pose [0,0,0]° / [0,0,150 − ε] cm, and [β,β,β]° / [0,0,150] cm.
  std::vector<double> depthOffsetsCm = range(-100, 100, 10);
  std::vector<double> rotationsDeg = range(-45, 45, 5);
  bool traces = true;  // the per-iteration CSV of §5.7 (plots of ‖e‖, e and trajectories)

  bool check(std::string* why) const;
  static std::vector<double> range(double first, double last, double step);
  static ServoStudyOptions quick();  // coarse sweeps, for the tests
};

// One run's figures of merit.
struct ServoRunSummary {
  int experiment = 0;  // 1–3; 0 for the sweeps
  char errorCase = 'a';
  JacobianMode jacobian = JacobianMode::Variable;
  bool converged = false;
  int iterations = 0;
  double initialErrorPx = 0, finalErrorPx = 0;
  double maxErrorPx = 0;   // overshoot of ‖e‖ above its initial value when > initial
  bool monotonic = false;  // ‖e_{k+1}‖ ≤ ‖e_k‖ at every step
  double medianDecay = 0;  // median of ‖e_{k+1}‖/‖e_k‖ (ideal: 1 − g t_e)
  double maxDecay = 0;
  double maxComponentOvershoot = 0;  // max over components of max_k |e_i(k)| / |e_i(0)|
  double onAxisMaxPx = 0;            // max_k ‖(e_1, e_2)(k)‖: point 1's error
  std::string stopReason;
};

struct ServoStudyTables {
  std::vector<ServoRunSummary> runs;
  std::string experimentsCsv;    // one row per (experiment, case, Jacobian)
  std::string tracesCsv;         // one row per iteration of every run
  std::string depthSweepCsv;     // epsilon_cm, iterations per Jacobian
  std::string rotationSweepCsv;  // beta_deg, iterations per Jacobian
  std::string jacobianErrorCsv;  // claim 4: the constant Ĵ's error at the start pose
  std::string summaryMarkdown;
};

Expected<ServoStudyTables> runServoStudy(const ServoStudyOptions& options, ProgressSink& progress,
                                         const StopToken& stop);

// The figures of merit of one run (used by the study and the tests).
ServoRunSummary summariseRun(const ServoRun& run);

}  // namespace hew::servo
