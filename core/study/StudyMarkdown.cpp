#include "study/StudyMarkdown.h"

#include "base/NumberFormat.h"

#include <cmath>

namespace hew::study::md {

std::string fixed(double value, int digits) {
  if (!std::isfinite(value)) return "—";
  return formatFixed(value, digits);
}

std::string percent(double fraction, int digits) {
  if (!std::isfinite(fraction)) return "—";
  return fixed(100.0 * fraction, digits) + " %";
}

std::string row(const std::vector<std::string>& cells) {
  std::string out = "|";
  for (const auto& c : cells) out += " " + c + " |";
  return out + "\n";
}

std::string rule(size_t columns) {
  std::string out = "|";
  for (size_t i = 0; i < columns; ++i) out += "---|";
  return out + "\n";
}

}  // namespace hew::study::md

namespace hew::study {

std::string claimsMarkdown(const std::vector<ThesisClaim>& claims) {
  std::string out;
  for (const auto& c : claims)
    out +=
        "- " + c.figure + ", \"" + c.claim + "\": " + c.measured + ": **" + c.verdictText + "**.\n";
  return out;
}

}  // namespace hew::study
