#pragma once
// The report's figures (scene, residuals, invariants, solvers, reprojection), rendered with
// the widgets' EGL software renderer into the report folder. Installed into `report` by
// app/main.cpp (the CLI has no figures without the GUI build); the GUI calls it on the
// render thread.

#include "cli/ReportFigures.h"

namespace hew::gui {

cli::FigureOutcome writeReportFigures(const cli::FigureRequest& request);

}  // namespace hew::gui
