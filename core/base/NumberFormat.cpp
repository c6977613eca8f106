#include "base/NumberFormat.h"

#include <algorithm>
#include <charconv>

namespace hew {

std::string formatFixed(double value, int digits) {
  // 309 digits before the point at most (DBL_MAX), the point, up to 30 after, the sign.
  char buffer[352];
  const int precision = std::clamp(digits, 0, 30);
  const auto [end, error] =
      std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::fixed, precision);
  if (error != std::errc()) return "?";
  return std::string(buffer, end);
}

}  // namespace hew
