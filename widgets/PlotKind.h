#pragma once
// The plots of the workbench (VTK charts), drawn from a SceneSnapshot by the GUI's PlotView
// and by the headless report.

namespace hew::widgets {

enum class PlotKind {
  SampleResiduals,    // per-sample rotation and translation residuals, every method
  Reprojection,       // reprojection error per image and the histogram over corners
  InvariantMismatch,  // screw-invariant mismatch (θ, d of eq. 2.22–2.23) per motion
  SolverComparison    // RMS residuals and time of every method
};

const char* plotKindName(PlotKind k);  // "residuals", "reprojection", "invariants", "solvers"

}  // namespace hew::widgets
