#include "jobs/SimulatedCellLink.h"

namespace hew::jobs {

Status SimulatedCellLink::moveTo(const geometry::Rigid3& baseFromGripper) {
  return cell_.moveTo(baseFromGripper);
}

Status SimulatedCellLink::previewShowsTarget() {
  auto frame = cell_.camera().grab(frameTimeoutS_);
  if (!frame) return frame.status();
  if (!detector_.detect(frame->image).found)
    return Status::invalidInput("the board was not found from the suggested pose");
  return Status::ok();
}

}  // namespace hew::jobs
