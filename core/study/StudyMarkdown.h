#pragma once
// Small formatting helpers of the studies' markdown summaries (pure functions).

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
// "reproduced" / "not reproduced".
const char* verdict(bool holds);

}  // namespace hew::study::md

namespace hew::study {

// A claim of the thesis checked against a study's rows: the markdown prints it, the claim
// tests assert its verdict.
enum class Verdict { Reproduced, Partly, NotReproduced, NotTestable };
const char* verdictName(Verdict v);  // "reproduced", "partly reproduced", …

struct StudyClaim {
  std::string id;         // stable, for the tests: "2.8-2.11/nonlinear-most-stable"
  std::string where;      // "Fig. 2.8–2.11"
  std::string statement;  // the thesis' claim, in English
  std::string evidence;   // our numbers
  Verdict verdict = Verdict::NotTestable;
};

// "- Fig. 2.12, "…": evidence: **reproduced**." lines.
std::string claimsMarkdown(const std::vector<StudyClaim>& claims);

}  // namespace hew::study
