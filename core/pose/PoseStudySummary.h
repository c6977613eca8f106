#pragma once
// The claims of thesis chapter 4 (figures 4.12–4.19, tables 4.1–4.3) against the numbers of
// the pose study, each with the protocol, our numbers and a verdict computed from them by a
// stated rule; and the markdown summary (a README section: tables and bullets, no top-level
// heading). Both are pure functions of PoseStudyNumbers: the same numbers give the same text.

#include "base/ThesisClaim.h"
#include "pose/PoseStudyNumbers.h"

#include <string>
#include <vector>

namespace hew::pose {

using hew::ClaimVerdict;
using PoseStudyClaim = ThesisClaim;  // base/ThesisClaim.h, shared with core/study

std::vector<PoseStudyClaim> poseStudyClaims(const PoseStudyNumbers& numbers);
const PoseStudyClaim* findClaim(const std::vector<PoseStudyClaim>& claims, const std::string& id);

std::string poseStudySummary(const PoseStudyNumbers& numbers);

}  // namespace hew::pose
