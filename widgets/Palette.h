#pragma once
// One set of colours for sample states and methods, shared by the list icons, the image
// view, the 3D scene and the plots, so that "red" means the same thing everywhere.

#include "widgets/SceneSnapshot.h"

#include <array>

namespace hew::widgets {

struct Rgb {
  double r, g, b;  // [0, 1]
};

Rgb stateColor(SampleState s);
// The highlight of the selected sample, in every view.
inline constexpr Rgb kSelectedColour{0.10, 0.45, 1.0};
// Colour of the i-th method in plots (cycles).
Rgb methodColor(size_t i);
// Agreement of two screw invariants, 0 = equal, 1 = at the tolerance, ≥ 2 = far beyond:
// green → yellow → red.
Rgb agreementColor(double ratioToTolerance);

}  // namespace hew::widgets
