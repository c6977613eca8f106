#pragma once
// Angle units, once for the whole project: a local `180 / M_PI` constant was defined in seven
// files (and once the wrong way round). Use these instead.

#include <numbers>

namespace hew::geometry {

inline constexpr double kRadPerDeg = std::numbers::pi / 180.0;
inline constexpr double kDegPerRad = 180.0 / std::numbers::pi;

constexpr double radians(double degrees) { return degrees * kRadPerDeg; }
constexpr double degrees(double radians) { return radians * kDegPerRad; }

}  // namespace hew::geometry
