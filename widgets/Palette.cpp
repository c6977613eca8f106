#include "widgets/Palette.h"

#include <algorithm>

namespace hew::widgets {

Rgb stateColor(SampleState s) {
  switch (s) {
    case SampleState::Good:
      return {0.18, 0.66, 0.30};
    case SampleState::OverThreshold:
      return {0.96, 0.56, 0.08};
    case SampleState::Inconsistent:
      return {0.86, 0.12, 0.14};
    case SampleState::Excluded:
      return {0.62, 0.62, 0.62};
    case SampleState::Rejected:
      return {0.36, 0.30, 0.42};
    case SampleState::Pending:
      return {0.45, 0.45, 0.55};
  }
  return {1, 1, 1};
}

Rgb methodColor(size_t i) {
  static const std::array<Rgb, 6> colors = {{{0.12, 0.47, 0.71},
                                             {0.58, 0.40, 0.74},
                                             {0.09, 0.75, 0.81},
                                             {0.55, 0.34, 0.29},
                                             {0.89, 0.47, 0.76},
                                             {0.74, 0.74, 0.13}}};
  return colors[i % colors.size()];
}

Rgb agreementColor(double ratio) {
  const double t =
      std::clamp(ratio / 2.0, 0.0, 1.0);  // 0 → green, 0.5 (at tolerance) → yellow, 1 → red
  if (t < 0.5) {
    const double u = t / 0.5;
    return {0.18 + u * (0.95 - 0.18), 0.66 + u * (0.80 - 0.66), 0.30 - u * 0.20};
  }
  const double u = (t - 0.5) / 0.5;
  return {0.95 - u * (0.95 - 0.86), 0.80 - u * (0.80 - 0.12), 0.10 + u * 0.04};
}

// Display words of the core verdicts (README, tables and labels).
const char* sampleStateName(SampleState s) {
  switch (s) {
    case SampleState::Good:
      return "good";
    case SampleState::OverThreshold:
      return "over threshold";
    case SampleState::Inconsistent:
      return "inconsistent";
    case SampleState::Excluded:
      return "excluded";
    case SampleState::Rejected:
      return "rejected";
    case SampleState::Pending:
      return "pending";
  }
  return "?";
}

}  // namespace hew::widgets
