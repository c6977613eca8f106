#pragma once
// The 3D view: robot base, gripper and camera frames of every sample, frusta, the target,
// the calibrated transform and the screw axes of the motions (detail/SceneBuilder). A click
// on a sample marker selects that sample.

#include "widgets/SceneSnapshot.h"
#include "widgets/VtkView.h"

#include <memory>

namespace hew::widgets {

class SceneView : public VtkView {
  Q_OBJECT
 public:
  explicit SceneView(QWidget* parent = nullptr);
  ~SceneView() override;

  // Takes a copy; the scene is rebuilt on the next paint. The camera is re-framed when the
  // number of samples changes (a new session), kept otherwise.
  void setSnapshot(const SceneSnapshot& snapshot);
  // Shares an immutable snapshot (no copy on the GUI thread).
  void setSnapshot(std::shared_ptr<const SceneSnapshot> snapshot);
  void setSelectedSample(int index);
  const SceneSnapshot& snapshot() const { return *snapshot_; }
  int selectedSample() const { return selected_; }
  void resetCamera();
  // Turns the camera about the view's vertical axis (degrees) and renders.
  void orbitCamera(double azimuthDeg);

 signals:
  void samplePicked(int index);

 private:
  struct Work;
  std::shared_ptr<const SceneSnapshot> snapshot_ = std::make_shared<const SceneSnapshot>();
  int selected_ = -1;
  std::shared_ptr<Work> work_;  // the render thread's
  long long generation_ = 0;
  bool firstSnapshot_ = true;
};

}  // namespace hew::widgets
