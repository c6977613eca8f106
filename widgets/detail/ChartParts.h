#pragma once
// Private to hew_widgets: the pieces every chart of the workbench is made of (the plots of
// PlotBuilder and the free charts of ChartView), so that they all read alike.
#include "widgets/Palette.h"

#include <vtkSmartPointer.h>

#include <string>
#include <vector>

class vtkChartXY;
class vtkContextActor;
class vtkContextInteractorStyle;
class vtkPlot;
class vtkTable;

namespace hew::widgets::detail {

struct VtkWindow;

// A 2D context scene on a view's white renderer, with its chart interaction (pan, zoom).
struct ContextChart {
  vtkSmartPointer<vtkContextActor> actor;
  vtkSmartPointer<vtkContextInteractorStyle> style;
  void attach(VtkWindow& w);  // render thread
};

// Two columns x, y; non-finite pairs dropped.
vtkSmartPointer<vtkTable> xyTable(const std::vector<double>& x, const std::vector<double>& y);
// Title and axis titles with the workbench's font sizes; the left axis from 0, auto.
void styleChart(vtkChartXY* chart, const std::string& title, const std::string& xTitle,
                const std::string& yTitle);
vtkPlot* addLine(vtkChartXY* chart, const std::vector<double>& x, const std::vector<double>& y,
                 const Rgb& c, float width, const std::string& name);
vtkPlot* addPoints(vtkChartXY* chart, const std::vector<double>& x, const std::vector<double>& y,
                   const Rgb& c, float size, const std::string& name);
vtkPlot* addBars(vtkChartXY* chart, const std::vector<double>& x, const std::vector<double>& y,
                 const Rgb& c, const std::string& name);

}  // namespace hew::widgets::detail
