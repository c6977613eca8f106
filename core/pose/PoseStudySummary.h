#pragma once
// The claims of thesis chapter 4 (figures 4.12–4.19, tables 4.1–4.3) against the numbers of
// the pose study, each with the protocol, our numbers and a verdict computed from them by a
// stated rule; and the markdown summary (a README section: tables and bullets, no top-level
// heading). Both are pure functions of PoseStudyNumbers: the same numbers give the same text.

#include "pose/PoseStudyNumbers.h"

#include <string>
#include <vector>

namespace hew::pose {

enum class ClaimVerdict { Reproduced, PartlyReproduced, NotReproduced, NotTestable };

struct PoseStudyClaim {
  std::string id;        // stable key, e.g. "fig4.12a-orthogonalisation"
  std::string figure;    // "Fig. 4.12a", "Tab. 4.1"
  std::string claim;     // the thesis' claim, paraphrased or quoted
  std::string protocol;  // "as the thesis" or the assumption made
  std::string measured;  // our numbers
  ClaimVerdict verdict = ClaimVerdict::NotTestable;
  std::string verdictText;  // "reproduced", "partly reproduced (…)", "not reproduced (…)", …
};

std::vector<PoseStudyClaim> poseStudyClaims(const PoseStudyNumbers& numbers);
const PoseStudyClaim* findClaim(const std::vector<PoseStudyClaim>& claims, const std::string& id);

std::string poseStudySummary(const PoseStudyNumbers& numbers);

}  // namespace hew::pose
