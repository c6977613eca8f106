#pragma once
// The simulated cell as a robot the guided policy may command (GuidedAcquisition::visit):
// it moves the virtual arm and previews with the target detector, as a technician watching
// the live view would. `acquire --camera sim` and the GUI's live panel both use it.

#include "acquisition/SimulatedCell.h"
#include "jobs/GuidedAcquisition.h"
#include "targets/TargetDetector.h"

namespace hew::jobs {

class SimulatedCellLink final : public CommandedCell {
 public:
  SimulatedCellLink(acquisition::SimulatedCell& cell, const targets::TargetDetector& detector,
                    double frameTimeoutS)
      : cell_(cell), detector_(detector), frameTimeoutS_(frameTimeoutS) {}
  Status moveTo(const geometry::Rigid3& baseFromGripper) override;
  Status previewShowsTarget() override;

 private:
  acquisition::SimulatedCell& cell_;
  const targets::TargetDetector& detector_;
  double frameTimeoutS_;
};

}  // namespace hew::jobs
