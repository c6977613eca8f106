#pragma once
// The numbers of the section 4.10 / 4.11 study (PoseStudy.h) as typed rows: the CSV files and
// the summary (PoseStudySummary.h) are pure functions of them. Method names are
// poseMethodName() plus "paraperspective-raw-rows" (the thesis' raw rows, fig. 4.12a).

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

namespace hew::pose {

// Means over the successful trials of one configuration (NaN where not measured).
struct PoseStudyCell {
  int trials = 0, failures = 0;
  double orientationDeg = NAN;        // see PoseStudy.h for raw rows
  double positionRel = NAN;           // ‖t − t_true‖ / ‖t_true‖
  double iterations = NAN;            // PoseResult::iterations
  double iterationsRun = NAN;         // PoseResult::iterationsRun
  double bestBranchIterations = NAN;  // coplanar: iterations of the best solution's branch
  double droppedBranchPct = NAN;      // coplanar: % of trials with a branch that did not converge
  double orthogonalityDefect = NAN;   // ‖R Rᵀ − I‖_F of the returned matrix
  double residualPx = NAN;            // mean image residual per point (pixels)
  double referenceResidualPx = NAN;   // mean residual of P_0 (pixels)
  int ok() const { return trials - failures; }
  double convergedPct() const { return trials ? 100.0 * ok() / trials : NAN; }
};

struct AccuracyRow {  // A: fig. 4.12–4.14
  std::string object, noise;
  int distance = 0;
  std::string method;
  PoseStudyCell cell;
};

// Paired difference of the orientation errors of two methods on the same images.
struct PairedRow {
  std::string object, noise;
  int distance = 0;
  std::string first, second;
  int trials = 0;
  double meanDifferenceDeg = NAN;  // mean(err_first − err_second)
  double standardErrorDeg = NAN;   // of that mean
};

struct ConvergenceRow {  // B: fig. 4.15–4.16
  int offAxisDeg = 0;
  std::string reference;  // "corner" or "nearest-centroid"
  double tolerance = 0.0;
  int distance = 0;
  std::string method;
  PoseStudyCell cell;
};

struct PointCountRow {  // Tab. 4.1 analogue
  int points = 0;
  double tolerance = 0.0;
  std::string method;
  PoseStudyCell cell;
};

struct CoplanarRow {  // C: fig. 4.18
  int distance = 0, elevation = 0;
  std::string method;
  PoseStudyCell cell;
};

struct AmbiguityRow {  // D: fig. 4.19
  double noisePx = 0.0;
  int distance = 0, elevation = 0;
  std::string method;
  int trials = 0, twoAcceptable = 0;
  double pct() const { return trials ? 100.0 * twoAcceptable / trials : NAN; }
};

// D: weak perspective against paraperspective with P_0 on the optical axis.
struct AmbiguityAgreement {
  int trials = 0;
  int sameVerdict = 0;      // both failed, or both ambiguous, or both not
  int bothSolved = 0;       // both returned a pose
  int referenceOnAxis = 0;  // of bothSolved: P_0 = the corner the camera looks at, for both
  double meanPoseDifferenceDeg = NAN;  // of bothSolved: angle between the two best poses
  double maxPoseDifferenceDeg = NAN;
  int differentBest = 0;  // of bothSolved: best poses more than 1° apart (other branch)
};

struct CoplanarIterationRow {  // Tab. 4.2–4.3 analogue
  int elevation = 0;
  double tolerance = 0.0;
  std::string method;
  PoseStudyCell cell;
};

struct PoseStudyNumbers {
  int rotations = 0, azimuths = 0;
  std::uint32_t seed = 0;
  double thesisTolerance = 0.0, libraryTolerance = 0.0;
  std::vector<double> toleranceSweep;  // Tab. 4.1 analogue
  int pointCountDistanceMin = 5, pointCountDistanceMax = 10;
  int coplanarIterationDistance = 6;
  std::vector<AccuracyRow> accuracy;
  std::vector<PairedRow> paired;
  std::vector<ConvergenceRow> convergence;
  std::vector<PointCountRow> pointCounts;
  std::vector<CoplanarRow> coplanar;
  std::vector<AmbiguityRow> ambiguity;
  AmbiguityAgreement agreement;
  std::vector<CoplanarIterationRow> coplanarIterations;

  // Look-ups; an empty cell (trials 0, NaN means) when the configuration was not run.
  const PoseStudyCell& accuracyCell(const std::string& object, const std::string& noise,
                                    int distance, const std::string& method) const;
  const PairedRow* pairedRow(const std::string& object, const std::string& noise,
                             int distance) const;
  const PoseStudyCell& convergenceCell(int offAxisDeg, const std::string& reference,
                                       double tolerance, int distance,
                                       const std::string& method) const;
  const PoseStudyCell& pointCountCell(int points, double tolerance,
                                      const std::string& method) const;
  const PoseStudyCell& coplanarCell(int distance, int elevation, const std::string& method) const;
  double ambiguityPct(double noisePx, int distance, int elevation, const std::string& method) const;
  const PoseStudyCell& coplanarIterationCell(int elevation, double tolerance,
                                             const std::string& method) const;
};

// The CSV files of the study (one header line, one line per row).
std::string accuracyCsv(const PoseStudyNumbers& numbers);
std::string convergenceCsv(const PoseStudyNumbers& numbers);
std::string coplanarCsv(const PoseStudyNumbers& numbers);
std::string ambiguityCsv(const PoseStudyNumbers& numbers);
std::string iterationsCsv(const PoseStudyNumbers& numbers);  // Tab. 4.1 and 4.2–4.3 analogues

}  // namespace hew::pose
