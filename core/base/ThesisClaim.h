#pragma once
// A claim of the thesis checked against a study's numbers (the hand-eye and robot-world
// studies of core/study, the pose study of core/pose): what the README's generated tables
// print and the slow claim tests assert. One vocabulary for every study.

#include <string>
#include <utility>

namespace hew {

enum class ClaimVerdict { Reproduced, PartlyReproduced, NotReproduced, NotTestable };

inline const char* claimVerdictName(ClaimVerdict v) {
  switch (v) {
    case ClaimVerdict::Reproduced:
      return "reproduced";
    case ClaimVerdict::PartlyReproduced:
      return "partly reproduced";
    case ClaimVerdict::NotReproduced:
      return "not reproduced";
    case ClaimVerdict::NotTestable:
      return "not testable";
  }
  return "?";
}

struct ThesisClaim {
  std::string id;        // stable, for the tests: "2.8-2.11/nonlinear-most-stable"
  std::string figure;    // "Fig. 2.8–2.11", "Tab. 4.1"
  std::string claim;     // the thesis' claim, paraphrased or quoted
  std::string protocol;  // "as the thesis" or the assumption made; empty: stated elsewhere
  std::string measured;  // our numbers
  ClaimVerdict verdict = ClaimVerdict::NotTestable;
  std::string verdictText;  // "reproduced", "partly reproduced (…)", …
};

// A claim whose verdict text is the verdict's name (no reason in parentheses).
inline ThesisClaim thesisClaim(std::string id, std::string figure, std::string claim,
                               std::string measured, ClaimVerdict verdict,
                               std::string protocol = "") {
  return {std::move(id),       std::move(figure), std::move(claim),         std::move(protocol),
          std::move(measured), verdict,           claimVerdictName(verdict)};
}

}  // namespace hew
