#pragma once
// Small formatting helpers of the studies' markdown summaries (pure functions).

#include "base/ThesisClaim.h"

#include <string>
#include <vector>

namespace hew::study::md {

// "0.0325" (digits after the point), "—" for NaN.
std::string fixed(double value, int digits);
// "3.3 %" from a fraction 0.033.
std::string percent(double fraction, int digits = 1);
// "| a | b |" and the "|---|---|" line.
std::string row(const std::vector<std::string>& cells);
std::string rule(size_t columns);

}  // namespace hew::study::md

namespace hew::study {

// "- Fig. 2.12, "…": evidence: **reproduced**." lines.
std::string claimsMarkdown(const std::vector<ThesisClaim>& claims);

}  // namespace hew::study
