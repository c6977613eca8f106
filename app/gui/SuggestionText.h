#pragma once
// The one next-pose text of the workbench (issue 15: "one advisor, one suggestion on screen").
// The guided panel shows it while no camera and robot are connected; the live panel shows it,
// with the distance to go, while they are; the other one says where it is. Both write it with
// this function, so that it reads the same wherever it is: the robot's target in the chosen
// convention, the move from where the tool is in tool coordinates, the predicted 1σ of X's
// rotation after that pose, then the policy's own instruction (core/jobs/GuidedAcquisition).

#include "geometry/Rigid3.h"
#include "jobs/GuidedAcquisition.h"

#include <QString>

#include <optional>

namespace hew::gui {

struct SuggestionContext {
  // Where the tool is now: the live robot pose, or the last sample's when not connected.
  std::optional<geometry::Rigid3> baseFromGripperNow;
  QString convention;              // session::RobotPoseFormat preset, "" for base_from_gripper
  double rotationSigmaNowDeg = 0;  // 1σ of X's rotation in the current result (0: unknown)
  QString distanceToGo;            // "Distance to go: …" (live only), first when given
};

QString suggestionText(const jobs::Proposal& p, const SuggestionContext& c);

}  // namespace hew::gui
