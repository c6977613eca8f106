#include "gui/NextPoseAdvisor.h"

#include "session/SessionPipeline.h"

namespace hew::gui {

AdvisorInput advisorInput(const SessionDocument& doc, const widgets::SceneSnapshot& snapshot,
                          const AdvisorLimits& limits) {
  AdvisorInput in;
  in.samples = session::poseSamples(doc.session());
  in.camera = snapshot.camera;
  in.boardPoints = snapshot.target.points;
  in.limits = limits;
  const handeye::HandEyeReport* report = doc.report();
  if (report != nullptr && report->selected >= 0 &&
      doc.session().setup == handeye::Setup::EyeInHand) {
    const auto& best = report->results[static_cast<size_t>(report->selected)];
    if (best.ok) {
      in.gripperFromCamera = best.handEye;  // eye-in-hand: gripper_from_camera
      for (const auto& r : report->results)
        if (r.ok && r.uncertainty.available) in.currentRotationSigmaDeg = r.uncertainty.rotationDeg;
    }
  }
  return in;
}

}  // namespace hew::gui
