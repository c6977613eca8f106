#include "pose/PoseStudyNumbers.h"

#include <sstream>

namespace hew::pose {
namespace {

const PoseStudyCell kEmpty;

// Tolerances are compared as the same double they were run with.
bool sameTolerance(double a, double b) { return a == b; }

template <class Rows, class Match>
const PoseStudyCell& find(const Rows& rows, Match match) {
  for (const auto& row : rows)
    if (match(row)) return row.cell;
  return kEmpty;
}

void cellCsv(std::ostream& os, const PoseStudyCell& c) {
  os << c.trials << ',' << c.failures << ',' << c.orientationDeg << ',' << c.positionRel << ','
     << c.iterations << ',' << c.iterationsRun;
}

const char* kCellHeader =
    "trials,failures,orientation_err_deg_mean,position_err_rel_mean,iterations_mean,"
    "iterations_run_mean";

}  // namespace

const PoseStudyCell& PoseStudyNumbers::accuracyCell(const std::string& object,
                                                    const std::string& noise, int distance,
                                                    const std::string& method) const {
  return find(accuracy, [&](const AccuracyRow& r) {
    return r.object == object && r.noise == noise && r.distance == distance && r.method == method;
  });
}

const PairedRow* PoseStudyNumbers::pairedRow(const std::string& object, const std::string& noise,
                                             int distance) const {
  for (const PairedRow& r : paired)
    if (r.object == object && r.noise == noise && r.distance == distance) return &r;
  return nullptr;
}

const PoseStudyCell& PoseStudyNumbers::convergenceCell(int offAxisDeg, const std::string& reference,
                                                       double tolerance, int distance,
                                                       const std::string& method) const {
  return find(convergence, [&](const ConvergenceRow& r) {
    return r.offAxisDeg == offAxisDeg && r.reference == reference &&
           sameTolerance(r.tolerance, tolerance) && r.distance == distance && r.method == method;
  });
}

const PoseStudyCell& PoseStudyNumbers::pointCountCell(int points, double tolerance,
                                                      const std::string& method) const {
  return find(pointCounts, [&](const PointCountRow& r) {
    return r.points == points && sameTolerance(r.tolerance, tolerance) && r.method == method;
  });
}

const PoseStudyCell& PoseStudyNumbers::coplanarCell(int distance, int elevation,
                                                    const std::string& method) const {
  return find(coplanar, [&](const CoplanarRow& r) {
    return r.distance == distance && r.elevation == elevation && r.method == method;
  });
}

double PoseStudyNumbers::ambiguityPct(double noisePx, int distance, int elevation,
                                      const std::string& method) const {
  for (const AmbiguityRow& r : ambiguity)
    if (r.noisePx == noisePx && r.distance == distance && r.elevation == elevation &&
        r.method == method)
      return r.pct();
  return NAN;
}

const PoseStudyCell& PoseStudyNumbers::coplanarIterationCell(int elevation, double tolerance,
                                                             const std::string& method) const {
  return find(coplanarIterations, [&](const CoplanarIterationRow& r) {
    return r.elevation == elevation && sameTolerance(r.tolerance, tolerance) && r.method == method;
  });
}

std::string accuracyCsv(const PoseStudyNumbers& n) {
  std::ostringstream os;
  os << "object,noise,distance_ratio,method," << kCellHeader << ",orthogonality_defect_mean\n";
  for (const AccuracyRow& r : n.accuracy) {
    os << r.object << ',' << r.noise << ',' << r.distance << ',' << r.method << ',';
    cellCsv(os, r.cell);
    os << ',' << r.cell.orthogonalityDefect << '\n';
  }
  return os.str();
}

std::string convergenceCsv(const PoseStudyNumbers& n) {
  std::ostringstream os;
  os << "object,off_axis_deg,reference,epsilon_tolerance,distance_ratio,method,converged_pct,"
     << kCellHeader << '\n';
  for (const ConvergenceRow& r : n.convergence) {
    os << "tetrahedron," << r.offAxisDeg << ',' << r.reference << ',' << r.tolerance << ','
       << r.distance << ',' << r.method << ',' << r.cell.convergedPct() << ',';
    cellCsv(os, r.cell);
    os << '\n';
  }
  return os.str();
}

std::string coplanarCsv(const PoseStudyNumbers& n) {
  std::ostringstream os;
  os << "points,distance_ratio,elevation_deg,method," << kCellHeader << '\n';
  for (const CoplanarRow& r : n.coplanar) {
    os << "8," << r.distance << ',' << r.elevation << ',' << r.method << ',';
    cellCsv(os, r.cell);
    os << '\n';
  }
  return os.str();
}

std::string ambiguityCsv(const PoseStudyNumbers& n) {
  std::ostringstream os;
  os << "points,noise_px,distance_ratio,elevation_deg,method,trials,two_acceptable_pct\n";
  for (const AmbiguityRow& r : n.ambiguity)
    os << "4," << r.noisePx << ',' << r.distance << ',' << r.elevation << ',' << r.method << ','
       << r.trials << ',' << r.pct() << '\n';
  return os.str();
}

std::string iterationsCsv(const PoseStudyNumbers& n) {
  std::ostringstream os;
  os << "table,points,elevation_deg,epsilon_tolerance,method," << kCellHeader
     << ",best_branch_iterations_mean,dropped_branch_pct,residual_px_mean,"
        "reference_residual_px_mean\n";
  for (const PointCountRow& r : n.pointCounts) {
    os << "4.1," << r.points << ",," << r.tolerance << ',' << r.method << ',';
    cellCsv(os, r.cell);
    os << ",,,," << '\n';
  }
  for (const CoplanarIterationRow& r : n.coplanarIterations) {
    os << "4.3,4," << r.elevation << ',' << r.tolerance << ',' << r.method << ',';
    cellCsv(os, r.cell);
    os << ',' << r.cell.bestBranchIterations << ',' << r.cell.droppedBranchPct << ','
       << r.cell.residualPx << ',' << r.cell.referenceResidualPx << '\n';
  }
  return os.str();
}

}  // namespace hew::pose
