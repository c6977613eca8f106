#pragma once
// A free XY chart described in plain data (no Qt, no VTK): what ChartView draws for pages
// whose data are not a SceneSnapshot (the self-calibration residuals, the servo's error).

#include "widgets/Palette.h"

#include <string>
#include <vector>

namespace hew::widgets {

struct ChartSeries {
  enum class Style { Line, Points, Bars };
  std::string name;  // legend text
  std::vector<double> x, y;
  Style style = Style::Line;
  Rgb colour{0.20, 0.40, 0.75};
  float width = 2.0f;  // line width or marker size
};

struct ChartSpec {
  std::string title, xTitle, yTitle;  // axis titles carry the units: "‖s* − s‖ (px)"
  std::vector<ChartSeries> series;
  bool logY = false;  // logarithmic left axis (values ≤ 0 are dropped)
  bool showLegend = true;
  bool integerX = false;  // x ticks at whole numbers only (image or sample indices)
};

}  // namespace hew::widgets
