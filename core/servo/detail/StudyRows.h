#pragma once
// What ServoStudy.cpp hands to the Markdown summary (ServoStudySummary.cpp).

#include "servo/ServoStudy.h"

#include <string>
#include <vector>

namespace hew::servo::detail {

// Claim 4: the constant Ĵ (at the goal) against the true J at the start pose.
struct JacobianError {
  int experiment = 0;
  double relativeError = 0;            // ‖Ĵ − J‖_F / ‖J‖_F
  double minEigen = 0;                 // of sym(Ĵ⁺ J): the §5.5 sufficient condition needs > 0
  double offsetDeg = 0, offsetCm = 0;  // start to goal
};

struct SweepRow {
  double x = 0;            // ε (cm) or β (deg)
  ServoRunSummary run[2];  // variable, constant
};

std::string summaryMarkdown(const ServoStudyOptions& options,
                            const std::vector<ServoRunSummary>& runs,
                            const std::vector<JacobianError>& jacobianErrors,
                            const std::vector<SweepRow>& depth,
                            const std::vector<SweepRow>& rotation);

}  // namespace hew::servo::detail
