#pragma once
// Private to hew_widgets: fills a vtkContextScene with the charts of one PlotKind.
#include "widgets/PlotKind.h"
#include "widgets/SceneSnapshot.h"

class vtkContextScene;

namespace hew::widgets::detail {

// `wide`: the two charts that are otherwise stacked (residuals, invariants) side by side, for
// a view much wider than tall (a plots dock along the bottom of a 768-px screen).
// The sample under a click at scene pixel (x, y) of a plot buildPlot drew, or −1: the sample at
// the nearest whole x of a per-sample chart (residuals, reprojection per image), the later
// sample of the motion at the nearest x of an invariant chart; the solver comparison and the
// histogram pick nothing.
int samplePickedAt(vtkContextScene* scene, PlotKind kind, const SceneSnapshot& snapshot, int x,
                   int y);

void buildPlot(vtkContextScene* scene, PlotKind kind, const SceneSnapshot& snapshot,
               bool wide = false);

}  // namespace hew::widgets::detail
