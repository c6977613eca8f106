#pragma once
// Numbers in messages and reports: fixed notation with a given count of digits after the
// point, as printf's "%.*f" (std::to_chars: no stream or locale set-up per number).

#include <string>

namespace hew {

// "0.0325" for formatFixed(0.03249, 4); "nan", "inf" and "-inf" as printf writes them.
std::string formatFixed(double value, int digits);

}  // namespace hew
