#include "widgets/detail/PlotBuilder.h"

#include "widgets/Palette.h"
#include "widgets/detail/ChartParts.h"

#include <vtkAxis.h>
#include <vtkBrush.h>
#include <vtkChartLegend.h>
#include <vtkChartMatrix.h>
#include <vtkChartXY.h>
#include <vtkContextScene.h>
#include <vtkDoubleArray.h>
#include <vtkFloatArray.h>
#include <vtkNew.h>
#include <vtkPen.h>
#include <vtkPlot.h>
#include <vtkPlotBar.h>
#include <vtkPlotLine.h>
#include <vtkPlotPoints.h>
#include <vtkRenderer.h>
#include <vtkStringArray.h>
#include <vtkTable.h>
#include <vtkTextProperty.h>
#include <vtkVector.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace hew::widgets {

const char* plotKindName(PlotKind k) {
  switch (k) {
    case PlotKind::SampleResiduals:
      return "residuals";
    case PlotKind::Reprojection:
      return "reprojection";
    case PlotKind::InvariantMismatch:
      return "invariants";
    case PlotKind::SolverComparison:
      return "solvers";
  }
  return "plot";
}

}  // namespace hew::widgets

namespace hew::widgets::detail {

namespace {

void thresholdLine(vtkChartXY* chart, double x0, double x1, double y, const std::string& name) {
  if (!(y > 0) || !std::isfinite(y)) return;
  addLine(chart, {x0, x1}, {y, y}, {0.86, 0.12, 0.14}, 2.0f, name);
}

void selectionLine(vtkChartXY* chart, double x, double yMax) {
  addLine(chart, {x, x}, {0.0, yMax}, {0.10, 0.45, 1.0}, 2.0f, "selected");
}

double maxOf(const std::vector<double>& v, double floor) {
  double m = floor;
  for (double x : v)
    if (std::isfinite(x)) m = std::max(m, x);
  return m;
}

// Ticks at whole sample indices labelled with the sample ids (at most ~16 labels; a stride
// of 1, 2, 5, 10, ... beyond), so that a point reads as "s12", never as "11.5".
void sampleTicks(vtkChartXY* chart, const SceneSnapshot& s) {
  const size_t n = s.samples.size();
  size_t stride = 1;
  for (size_t k : {1, 2, 5, 10, 20, 50, 100, 200, 500, 1000, 2000, 5000}) {
    stride = k;
    if (n / k <= 16) break;
  }
  vtkNew<vtkDoubleArray> ticks;
  vtkNew<vtkStringArray> names;
  for (size_t i = 0; i < n; i += stride) {
    ticks->InsertNextValue(static_cast<double>(i));
    names->InsertNextValue(s.samples[i].id);
  }
  chart->GetAxis(vtkAxis::BOTTOM)->SetCustomTickPositions(ticks, names);
}

// Per-sample residuals: each method as a thin line; the selected method's samples as dots
// coloured by state, so the over-threshold and inconsistent ones stand out in red/orange.
void sampleResidualChart(vtkChartXY* chart, const SceneSnapshot& s, bool rotation) {
  const size_t n = s.samples.size();
  styleChart(chart,
             rotation ? "Rotation residual per sample (spread of the constant transform)"
                      : "Translation residual per sample",
             "sample", rotation ? "rotation (deg)" : "translation (mm)");
  double yMax = rotation ? s.maxRotationResidualDeg : s.maxTranslationResidualMm;
  std::vector<double> x(n);
  for (size_t i = 0; i < n; ++i) x[i] = static_cast<double>(i);
  for (size_t m = 0; m < s.methods.size(); ++m) {
    const MethodView& mv = s.methods[m];
    if (!mv.ok) continue;
    const auto& y = rotation ? mv.rotationResidualDeg : mv.translationResidualMm;
    yMax = std::max(yMax, maxOf(y, 0.0));
    addLine(chart, x, y, methodColor(m), 1.5f, mv.name);
  }
  const SampleState states[] = {SampleState::Good, SampleState::OverThreshold,
                                SampleState::Inconsistent, SampleState::Excluded};
  for (SampleState st : states) {
    std::vector<double> xs, ys;
    for (size_t i = 0; i < n; ++i) {
      if (s.samples[i].state != st) continue;
      const double v =
          rotation ? s.samples[i].rotationResidualDeg : s.samples[i].translationResidualMm;
      if (!std::isfinite(v)) continue;
      xs.push_back(static_cast<double>(i));
      ys.push_back(v);
    }
    addPoints(chart, xs, ys, stateColor(st), st == SampleState::Good ? 7.0f : 11.0f,
              sampleStateName(st));
  }
  thresholdLine(chart, -0.5, std::max<double>(0.5, static_cast<double>(n) - 0.5),
                rotation ? s.maxRotationResidualDeg : s.maxTranslationResidualMm, "threshold");
  if (s.selectedSample >= 0) selectionLine(chart, s.selectedSample, yMax * 1.05);
  chart->GetAxis(vtkAxis::LEFT)->SetBehavior(vtkAxis::FIXED);
  chart->GetAxis(vtkAxis::LEFT)->SetRange(0.0, yMax * 1.1);
  chart->GetAxis(vtkAxis::BOTTOM)->SetBehavior(vtkAxis::FIXED);
  chart->GetAxis(vtkAxis::BOTTOM)
      ->SetRange(-0.5, std::max<double>(0.5, static_cast<double>(n) - 0.5));
  sampleTicks(chart, s);
}

void invariantChart(vtkChartXY* chart, const SceneSnapshot& s, bool angle) {
  styleChart(chart,
             angle ? "Screw angle mismatch |theta_A - theta_B| per motion (eq. 2.22)"
                   : "Screw pitch mismatch |d_A - d_B| per motion (eq. 2.23)",
             "motion index", angle ? "angle mismatch (deg)" : "pitch mismatch (mm)");
  std::vector<double> x, y, xBad, yBad;
  for (size_t i = 0; i < s.motions.size(); ++i) {
    const double v = angle ? s.motions[i].angleMismatchDeg : s.motions[i].pitchMismatchMm;
    x.push_back(static_cast<double>(i));
    y.push_back(v);
    if (s.motions[i].inconsistent) {
      xBad.push_back(static_cast<double>(i));
      yBad.push_back(v);
    }
  }
  addBars(chart, x, y, {0.45, 0.55, 0.70}, "motions");
  addPoints(chart, xBad, yBad, stateColor(SampleState::Inconsistent), 10.0f, "inconsistent");
  const double tol = angle ? s.maxAngleMismatchDeg : s.maxPitchMismatchMm;
  thresholdLine(chart, -0.5, std::max<double>(0.5, static_cast<double>(x.size()) - 0.5), tol,
                "tolerance");
  chart->GetAxis(vtkAxis::LEFT)->SetBehavior(vtkAxis::FIXED);
  chart->GetAxis(vtkAxis::LEFT)->SetRange(0.0, std::max(tol, maxOf(y, 0.0)) * 1.15);
  chart->GetAxis(vtkAxis::BOTTOM)->SetBehavior(vtkAxis::FIXED);
  chart->GetAxis(vtkAxis::BOTTOM)
      ->SetRange(-0.5, std::max<double>(0.5, static_cast<double>(x.size()) - 0.5));
}

void solverChart(vtkChartXY* chart, const SceneSnapshot& s, int which) {
  static const char* titles[] = {"Rotation residual RMS per method",
                                 "Translation residual RMS per method", "Solve time per method"};
  static const char* units[] = {"rotation RMS (deg)", "translation RMS (mm)", "time (ms)"};
  styleChart(chart, titles[which], "", units[which]);
  vtkNew<vtkDoubleArray> ticks;
  vtkNew<vtkStringArray> names;
  double yMax = 0;
  for (size_t m = 0; m < s.methods.size(); ++m) {
    const MethodView& mv = s.methods[m];
    ticks->InsertNextValue(static_cast<double>(m));
    names->InsertNextValue(mv.name + (static_cast<int>(m) == s.selectedMethod ? " *" : "") +
                           (mv.ok ? "" : " (failed)"));
    if (!mv.ok) continue;
    const double v = which == 0   ? mv.rotationRmsDeg
                     : which == 1 ? mv.translationRmsMm
                                  : mv.timeUs / 1000.0;
    yMax = std::max(yMax, v);
    addBars(chart, {static_cast<double>(m)}, {v}, methodColor(m), mv.name);
  }
  chart->GetAxis(vtkAxis::BOTTOM)->SetCustomTickPositions(ticks, names);
  chart->GetAxis(vtkAxis::BOTTOM)->SetBehavior(vtkAxis::FIXED);
  chart->GetAxis(vtkAxis::BOTTOM)
      ->SetRange(-0.6, std::max<double>(0.6, static_cast<double>(s.methods.size()) - 0.4));
  chart->GetAxis(vtkAxis::LEFT)->SetBehavior(vtkAxis::FIXED);
  chart->GetAxis(vtkAxis::LEFT)->SetRange(0.0, std::max(yMax * 1.15, 1e-6));
  chart->SetShowLegend(false);
}

void reprojectionCharts(vtkChartXY* perImage, vtkChartXY* histogram, const SceneSnapshot& s) {
  styleChart(perImage, "Reprojection error per image (RMS)", "sample", "RMS (px)");
  sampleTicks(perImage, s);
  styleChart(histogram, "Reprojection error over all corners", "error (px)", "corners");
  std::vector<double> errors;
  std::vector<double> xs, rms;
  std::vector<double> xBad, rmsBad;
  for (size_t i = 0; i < s.samples.size(); ++i) {
    const auto& smp = s.samples[i];
    const size_t n = std::min(smp.detectedCorners.size(), smp.reprojectedCorners.size());
    if (n == 0) continue;
    double sum = 0;
    for (size_t k = 0; k < n; ++k) {
      const double e = (smp.detectedCorners[k] - smp.reprojectedCorners[k]).norm();
      errors.push_back(e);
      sum += e * e;
    }
    xs.push_back(static_cast<double>(i));
    rms.push_back(std::sqrt(sum / static_cast<double>(n)));
    if (smp.state != SampleState::Good) {
      xBad.push_back(static_cast<double>(i));
      rmsBad.push_back(rms.back());
    }
  }
  if (errors.empty()) {
    perImage->SetTitle("Reprojection error per image: this session has no image detections");
    return;
  }
  addBars(perImage, xs, rms, {0.45, 0.55, 0.70}, "RMS");
  addPoints(perImage, xBad, rmsBad, stateColor(SampleState::OverThreshold), 10.0f,
            "flagged samples");
  const double top = maxOf(errors, 1e-6);
  const int bins = 30;
  std::vector<double> hx(bins), hy(bins, 0.0);
  for (int b = 0; b < bins; ++b) hx[static_cast<size_t>(b)] = (b + 0.5) * top / bins;
  for (double e : errors)
    hy[static_cast<size_t>(std::min(bins - 1, static_cast<int>(e / top * bins)))] += 1.0;
  addBars(histogram, hx, hy, {0.30, 0.60, 0.45}, "corners");
  histogram->SetShowLegend(false);
}

}  // namespace

// The legend sits inside the chart at its top right, over the last samples. Room is made for
// it on the x axis: the axes of `charts` (stacked charts all, so that they stay aligned) are
// extended to the right by the share of the plot width the legend needs, estimated from the
// scene width, the `columns` of charts and the longest label (about 7.5 px per character, as
// styleChart's legend font, plus the swatch and padding).
void makeRoomForLegend(vtkContextScene* scene, vtkChartXY* withLegend,
                       std::initializer_list<vtkChartXY*> charts, int columns) {
  size_t longest = 0;
  for (vtkIdType k = 0; k < withLegend->GetNumberOfPlots(); ++k)
    longest = std::max(longest, std::string(withLegend->GetPlot(k)->GetLabel()).size());
  if (longest == 0 || scene == nullptr) return;
  // The scene's size is set at its first render; before it, the renderer's viewport.
  int width = scene->GetSceneWidth();
  if (width <= 0 && scene->GetRenderer() != nullptr) width = scene->GetRenderer()->GetSize()[0];
  const double plotWidth = static_cast<double>(width) / std::max(1, columns) - 110.0;
  const double legendWidth = 40.0 + 7.5 * static_cast<double>(longest);
  if (plotWidth <= 2.0 * legendWidth) return;  // too narrow to help: the legend stays on top
  for (vtkChartXY* chart : charts) {
    vtkAxis* bottom = chart->GetAxis(vtkAxis::BOTTOM);
    const double range = bottom->GetMaximum() - bottom->GetMinimum();
    bottom->SetRange(bottom->GetMinimum(),
                     bottom->GetMaximum() + range * legendWidth / (plotWidth - legendWidth));
  }
}

int samplePickedAt(vtkContextScene* scene, PlotKind kind, const SceneSnapshot& s, int x, int y) {
  if (kind == PlotKind::SolverComparison || scene == nullptr || scene->GetNumberOfItems() == 0)
    return -1;
  auto* matrix = vtkChartMatrix::SafeDownCast(scene->GetItem(0));
  if (matrix == nullptr) return -1;
  const vtkVector2i size = matrix->GetSize();
  for (int col = 0; col < size.GetX(); ++col)
    for (int row = 0; row < size.GetY(); ++row) {
      auto* chart = vtkChartXY::SafeDownCast(matrix->GetChart(vtkVector2i(col, row)));
      if (chart == nullptr) continue;
      // The histogram's x is an error, not an index.
      if (kind == PlotKind::Reprojection && col == 1) continue;
      const int* p1 = chart->GetPoint1();  // the plot area, scene pixels
      const int* p2 = chart->GetPoint2();
      if (x < p1[0] || x > p2[0] || y < p1[1] || y > p2[1] || p2[0] <= p1[0]) continue;
      vtkAxis* bottom = chart->GetAxis(vtkAxis::BOTTOM);
      const double t = static_cast<double>(x - p1[0]) / (p2[0] - p1[0]);
      const double value = bottom->GetMinimum() + t * (bottom->GetMaximum() - bottom->GetMinimum());
      const long index = std::lround(value);
      if (std::abs(value - static_cast<double>(index)) > 0.5 || index < 0) return -1;
      const auto k = static_cast<size_t>(index);
      if (kind == PlotKind::InvariantMismatch)
        return k < s.motions.size() ? static_cast<int>(s.motions[k].to) : -1;
      return k < s.samples.size() ? static_cast<int>(k) : -1;
    }
  return -1;
}

void buildPlot(vtkContextScene* scene, PlotKind kind, const SceneSnapshot& s, bool wide) {
  scene->ClearItems();
  vtkNew<vtkChartMatrix> matrix;
  scene->AddItem(matrix);
  matrix->SetGutter(vtkVector2f(70.0f, 60.0f));
  auto chartAt = [&](int col, int row) {
    return vtkChartXY::SafeDownCast(matrix->GetChart(vtkVector2i(col, row)));
  };
  switch (kind) {
    case PlotKind::SampleResiduals: {
      // Stacked: rotation on top (row 1 is the top one); wide: rotation on the left.
      matrix->SetSize(wide ? vtkVector2i(2, 1) : vtkVector2i(1, 2));
      vtkChartXY* rotation = wide ? chartAt(0, 0) : chartAt(0, 1);
      vtkChartXY* translation = wide ? chartAt(1, 0) : chartAt(0, 0);
      sampleResidualChart(rotation, s, true);
      sampleResidualChart(translation, s, false);
      (wide ? translation : rotation)->SetShowLegend(true);
      (wide ? rotation : translation)->SetShowLegend(false);
      // Side by side only the legend's chart; stacked both, so that their samples align.
      if (wide)
        makeRoomForLegend(scene, translation, {translation}, 2);
      else
        makeRoomForLegend(scene, rotation, {rotation, translation}, 1);
      break;
    }
    case PlotKind::InvariantMismatch: {
      matrix->SetSize(wide ? vtkVector2i(2, 1) : vtkVector2i(1, 2));
      vtkChartXY* angle = wide ? chartAt(0, 0) : chartAt(0, 1);
      vtkChartXY* pitch = wide ? chartAt(1, 0) : chartAt(0, 0);
      invariantChart(angle, s, true);
      invariantChart(pitch, s, false);
      angle->SetShowLegend(true);
      if (wide)
        makeRoomForLegend(scene, angle, {angle}, 2);
      else
        makeRoomForLegend(scene, angle, {angle, pitch}, 1);
      break;
    }
    case PlotKind::SolverComparison: {
      matrix->SetSize(vtkVector2i(3, 1));
      for (int k = 0; k < 3; ++k) solverChart(chartAt(k, 0), s, k);
      break;
    }
    case PlotKind::Reprojection: {
      matrix->SetSize(vtkVector2i(2, 1));
      reprojectionCharts(chartAt(0, 0), chartAt(1, 0), s);
      break;
    }
  }
}

}  // namespace hew::widgets::detail
