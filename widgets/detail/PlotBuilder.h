#pragma once
// Private to hew_widgets: fills a vtkContextScene with the charts of one PlotKind.
#include "widgets/PlotKind.h"
#include "widgets/SceneSnapshot.h"

class vtkContextScene;

namespace hew::widgets::detail {

// `wide`: the two charts that are otherwise stacked (residuals, invariants) side by side, for
// a view much wider than tall (a plots dock along the bottom of a 768-px screen).
void buildPlot(vtkContextScene* scene, PlotKind kind, const SceneSnapshot& snapshot,
               bool wide = false);

}  // namespace hew::widgets::detail
