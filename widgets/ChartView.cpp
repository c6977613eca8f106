#include "widgets/ChartView.h"

#include "widgets/detail/ChartParts.h"
#include "widgets/detail/VtkWindow.h"

#include <vtkAxis.h>
#include <vtkChartXY.h>
#include <vtkContextActor.h>
#include <vtkContextScene.h>
#include <vtkPlot.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>

namespace hew::widgets {

// The render thread's side of a chart (only touched by jobs).
struct ChartView::Work {
  detail::ContextChart chart;
  std::atomic<long long> latest{0};
};

namespace {

// A log axis cannot show values ≤ 0: they are dropped, not clamped (a 0 error is off scale).
ChartSeries positiveOnly(const ChartSeries& s) {
  ChartSeries out = s;
  out.x.clear();
  out.y.clear();
  for (size_t i = 0; i < s.x.size() && i < s.y.size(); ++i)
    if (s.y[i] > 0 && std::isfinite(s.y[i])) {
      out.x.push_back(s.x[i]);
      out.y.push_back(s.y[i]);
    }
  return out;
}

void buildChart(vtkContextScene* scene, const ChartSpec& spec) {
  scene->ClearItems();
  vtkNew<vtkChartXY> chart;
  scene->AddItem(chart);
  detail::styleChart(chart, spec.title, spec.xTitle, spec.yTitle);
  double yMin = std::numeric_limits<double>::infinity(), yMax = 0;
  for (const ChartSeries& raw : spec.series) {
    const ChartSeries s = spec.logY ? positiveOnly(raw) : raw;
    for (double y : s.y)
      if (std::isfinite(y)) yMin = std::min(yMin, y), yMax = std::max(yMax, y);
    switch (s.style) {
      case ChartSeries::Style::Line:
        detail::addLine(chart, s.x, s.y, s.colour, s.width, s.name);
        break;
      case ChartSeries::Style::Points:
        detail::addPoints(chart, s.x, s.y, s.colour, s.width, s.name);
        break;
      case ChartSeries::Style::Bars:
        detail::addBars(chart, s.x, s.y, s.colour, s.name);
        break;
    }
  }
  vtkAxis* left = chart->GetAxis(vtkAxis::LEFT);
  if (spec.logY && yMax > 0) {
    left->SetLogScale(true);
    left->SetBehavior(vtkAxis::FIXED);
    left->SetRange(yMin * 0.7, yMax * 1.4);
  } else if (yMax > 0) {
    left->SetBehavior(vtkAxis::FIXED);
    left->SetRange(std::min(0.0, yMin), yMax * 1.1);
  }
  chart->SetShowLegend(spec.showLegend && spec.series.size() > 1);
}

}  // namespace

ChartView::ChartView(QWidget* parent) : VtkView(parent), work_(std::make_shared<Work>()) {
  auto work = work_;
  post([work](detail::VtkWindow& w) { work->chart.attach(w); }, false);
}

ChartView::~ChartView() = default;

void ChartView::setChart(ChartSpec spec) {
  spec_ = spec;
  auto work = work_;
  const long long generation = ++generation_;
  work->latest = generation;
  post([work, spec = std::move(spec), generation](detail::VtkWindow&) {
    if (work->latest.load() != generation) return;  // a newer chart is queued
    buildChart(work->chart.actor->GetScene(), spec);
  });
}

}  // namespace hew::widgets
