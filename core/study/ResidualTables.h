#pragma once
// The thesis' real-data tables for one's own data: Tab. 2.1–2.3 (AX = XB, or MY = M'YB on
// projection matrices) and Tab. 2.4–2.5 (AX = ZB), their residual metrics
// (handeye::ThesisResiduals) for every method solved, as markdown.

#include "handeye/HandEye.h"
#include "handeye/RobotWorld.h"

#include <string>

namespace hew::study {

// `formulation` names the equations ("AX = XB" or "MY = M'YB").
std::string handEyeResidualTable(const handeye::HandEyeReport& report,
                                 const std::string& formulation);
std::string robotWorldResidualTable(const handeye::RobotWorldReport& report);

}  // namespace hew::study
