#include "widgets/ChartView.h"

#include "widgets/detail/ChartParts.h"
#include "widgets/detail/VtkWindow.h"

#include <vtkAxis.h>
#include <vtkChartXY.h>
#include <vtkContextActor.h>
#include <vtkContextScene.h>
#include <vtkDoubleArray.h>
#include <vtkNew.h>
#include <vtkPlot.h>
#include <vtkStringArray.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <sstream>

namespace hew::widgets {

// The render thread's side of a chart (only touched by jobs).
struct ChartView::Work {
  detail::ContextChart chart;
  std::atomic<long long> latest{0};
};

namespace {

// A log axis is drawn as log10 of the values on a linear axis with ticks labelled in the
// values (1, 2, 5 × 10^k): vtkAxis' own log scale with a fixed range drew the data off its
// labels after a re-render (seen 2026-12-16). Values ≤ 0 are dropped, not clamped.
ChartSeries log10Of(const ChartSeries& s) {
  ChartSeries out = s;
  out.x.clear();
  out.y.clear();
  for (size_t i = 0; i < s.x.size() && i < s.y.size(); ++i)
    if (s.y[i] > 0 && std::isfinite(s.y[i])) {
      out.x.push_back(s.x[i]);
      out.y.push_back(std::log10(s.y[i]));
    }
  return out;
}

void logTicks(vtkAxis* axis, double lo, double hi) {
  vtkNew<vtkDoubleArray> ticks;
  vtkNew<vtkStringArray> labels;
  for (int e = static_cast<int>(std::floor(lo)); e <= static_cast<int>(std::ceil(hi)); ++e)
    for (double m : {1.0, 2.0, 5.0}) {
      const double v = m * std::pow(10.0, e);
      const double at = std::log10(v);
      if (at < lo || at > hi) continue;
      ticks->InsertNextValue(at);
      std::ostringstream text;
      text << v;
      labels->InsertNextValue(text.str());
    }
  axis->SetCustomTickPositions(ticks, labels);
}

// Ticks at whole x values (a stride of 1, 2, 5, 10, … keeps them at ~15 labels).
void integerTicks(vtkAxis* axis, const ChartSpec& spec) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const ChartSeries& s : spec.series)
    for (double x : s.x) lo = std::min(lo, x), hi = std::max(hi, x);
  if (!(hi >= lo)) return;
  const long first = std::lround(std::ceil(lo)), last = std::lround(std::floor(hi));
  long stride = 1;
  for (long k : {1L, 2L, 5L, 10L, 20L, 50L, 100L, 200L, 500L, 1000L}) {
    stride = k;
    if ((last - first) / k <= 15) break;
  }
  vtkNew<vtkDoubleArray> ticks;
  vtkNew<vtkStringArray> labels;
  for (long x = first; x <= last; x += stride) {
    ticks->InsertNextValue(static_cast<double>(x));
    labels->InsertNextValue(std::to_string(x));
  }
  axis->SetCustomTickPositions(ticks, labels);
}

void buildChart(vtkContextScene* scene, const ChartSpec& spec) {
  scene->ClearItems();
  vtkNew<vtkChartXY> chart;
  scene->AddItem(chart);
  detail::styleChart(chart, spec.title, spec.xTitle, spec.yTitle);
  double yMin = std::numeric_limits<double>::infinity();
  double yMax = spec.logY ? -yMin : 0.0;
  for (const ChartSeries& raw : spec.series) {
    const ChartSeries s = spec.logY ? log10Of(raw) : raw;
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
  if (spec.logY && std::isfinite(yMin)) {
    const double lo = yMin - 0.15, hi = std::max(yMax, yMin + 0.5) + 0.15;
    left->SetBehavior(vtkAxis::FIXED);
    left->SetRange(lo, hi);
    logTicks(left, lo, hi);
  } else if (yMax > 0) {
    left->SetBehavior(vtkAxis::FIXED);
    left->SetRange(std::min(0.0, yMin), yMax * 1.1);
  }
  if (spec.integerX) integerTicks(chart->GetAxis(vtkAxis::BOTTOM), spec);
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
