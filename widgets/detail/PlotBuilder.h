#pragma once
// Private to hew_widgets: fills a vtkContextScene with the charts of one PlotKind.
#include "widgets/PlotKind.h"
#include "widgets/SceneSnapshot.h"

class vtkContextScene;

namespace hew::widgets::detail {

void buildPlot(vtkContextScene* scene, PlotKind kind, const SceneSnapshot& snapshot);

}  // namespace hew::widgets::detail
