#include "widgets/detail/ChartParts.h"

#include "widgets/detail/VtkWindow.h"

#include <vtkAxis.h>
#include <vtkChartXY.h>
#include <vtkContextActor.h>
#include <vtkContextInteractorStyle.h>
#include <vtkContextScene.h>
#include <vtkDoubleArray.h>
#include <vtkNew.h>
#include <vtkPlot.h>
#include <vtkPlotLine.h>
#include <vtkPlotPoints.h>
#include <vtkTable.h>
#include <vtkTextProperty.h>

#include <cmath>

namespace hew::widgets::detail {

void ContextChart::attach(VtkWindow& w) {
  actor = vtkSmartPointer<vtkContextActor>::New();
  style = vtkSmartPointer<vtkContextInteractorStyle>::New();
  w.renderer->SetBackground(1, 1, 1);
  actor->GetScene()->SetRenderer(w.renderer);
  w.renderer->AddActor(actor);
  style->SetScene(actor->GetScene());
  w.interactor->SetInteractorStyle(style);
}

vtkSmartPointer<vtkTable> xyTable(const std::vector<double>& x, const std::vector<double>& y) {
  auto t = vtkSmartPointer<vtkTable>::New();
  vtkNew<vtkDoubleArray> cx, cy;
  cx->SetName("x");
  cy->SetName("y");
  for (size_t i = 0; i < x.size() && i < y.size(); ++i) {
    if (!std::isfinite(x[i]) || !std::isfinite(y[i])) continue;
    cx->InsertNextValue(x[i]);
    cy->InsertNextValue(y[i]);
  }
  t->AddColumn(cx);
  t->AddColumn(cy);
  return t;
}

void styleChart(vtkChartXY* chart, const std::string& title, const std::string& xTitle,
                const std::string& yTitle) {
  chart->SetTitle(title);
  chart->GetTitleProperties()->SetFontSize(15);
  chart->GetTitleProperties()->SetBold(true);
  chart->GetAxis(vtkAxis::BOTTOM)->SetTitle(xTitle);
  chart->GetAxis(vtkAxis::LEFT)->SetTitle(yTitle);
  for (int a : {vtkAxis::BOTTOM, vtkAxis::LEFT}) {
    chart->GetAxis(a)->GetTitleProperties()->SetFontSize(12);
    chart->GetAxis(a)->GetLabelProperties()->SetFontSize(11);
  }
  chart->GetAxis(vtkAxis::LEFT)->SetMinimum(0.0);
  chart->GetAxis(vtkAxis::LEFT)->SetBehavior(vtkAxis::AUTO);
}

namespace {
// One plot of `type` with the data and colour; null when no finite pair is left.
vtkPlot* addPlot(vtkChartXY* chart, int type, const std::vector<double>& x,
                 const std::vector<double>& y, const Rgb& c, const std::string& name) {
  auto t = xyTable(x, y);
  if (t->GetNumberOfRows() == 0) return nullptr;
  vtkPlot* p = chart->AddPlot(type);
  p->SetInputData(t, 0, 1);
  p->SetColor(static_cast<unsigned char>(c.r * 255), static_cast<unsigned char>(c.g * 255),
              static_cast<unsigned char>(c.b * 255), 255);
  p->SetLabel(name);
  return p;
}
}  // namespace

vtkPlot* addLine(vtkChartXY* chart, const std::vector<double>& x, const std::vector<double>& y,
                 const Rgb& c, float width, const std::string& name) {
  // One finite point is no line (VTK would log an error for it): a marker shows it.
  if (xyTable(x, y)->GetNumberOfRows() < 2) return addPoints(chart, x, y, c, 3.0f * width, name);
  vtkPlot* p = addPlot(chart, vtkChart::LINE, x, y, c, name);
  if (p == nullptr) return nullptr;
  p->SetWidth(width);
  if (auto* line = vtkPlotLine::SafeDownCast(p)) line->SetMarkerStyle(vtkPlotPoints::NONE);
  return p;
}

vtkPlot* addPoints(vtkChartXY* chart, const std::vector<double>& x, const std::vector<double>& y,
                   const Rgb& c, float size, const std::string& name) {
  vtkPlot* p = addPlot(chart, vtkChart::POINTS, x, y, c, name);
  if (auto* pts = vtkPlotPoints::SafeDownCast(p)) {
    pts->SetMarkerStyle(vtkPlotPoints::CIRCLE);
    pts->SetMarkerSize(size);
  }
  return p;
}

vtkPlot* addBars(vtkChartXY* chart, const std::vector<double>& x, const std::vector<double>& y,
                 const Rgb& c, const std::string& name) {
  return addPlot(chart, vtkChart::BAR, x, y, c, name);
}

}  // namespace hew::widgets::detail
