#pragma once
// Numbers from text (CSV fields, command-line lists, XML tags): the whole field must be one
// finite number. strtod's ERANGE is an error only on overflow (±HUGE_VAL): an underflow to a
// subnormal or to zero (1e-320) is a valid, tiny number.

#include <string>

namespace hew {

// Leading/trailing blanks allowed; "", "1x", "nan", "inf", "1e999" refused.
bool parseFiniteNumber(const std::string& text, double* out);
// A whole number in [lo, hi] ("12", not "12.5" or "1e3").
bool parseWholeNumber(const std::string& text, long long lo, long long hi, long long* out);

// Physical ranges at input: "translation 1e+300 m is beyond 1 km" style messages.
inline constexpr double kMaxTranslationM = 1000.0;  // a robot cell is far smaller than 1 km
inline constexpr double kMaxPixel = 1e6;            // image coordinates and focal lengths (px)

}  // namespace hew
