#include "gui/NextPoseAdvisor.h"

namespace hew::gui {

acquisition::AdvisorInput toCoreAdvisorInput(const AdvisorInput& in) {
  acquisition::AdvisorInput out;
  out.samples = in.samples;
  out.camera.width = in.camera.width;
  out.camera.height = in.camera.height;
  out.camera.fx = in.camera.fx;
  out.camera.fy = in.camera.fy;
  out.camera.cx = in.camera.cx;
  out.camera.cy = in.camera.cy;
  out.boardPoints = in.target.points;
  if (out.boardPoints.empty())
    out.boardPoints = widgets::chessboardPoints(in.target.cols, in.target.rows, in.target.squareM);
  out.gripperFromCamera = in.gripperFromCamera;
  out.currentRotationSigmaDeg = in.currentRotationSigmaDeg;
  out.limits = in.limits;
  return out;
}

CoverageReport adviseNextPose(const AdvisorInput& input) {
  return acquisition::adviseNextPose(toCoreAdvisorInput(input));
}

}  // namespace hew::gui
