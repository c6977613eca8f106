#pragma once
// The 3D view: robot base, gripper and camera frames of every sample, frusta, the target,
// the calibrated transform and the screw axes of the motions (detail/SceneBuilder). A click
// on a sample marker selects that sample.

#include "widgets/SceneSnapshot.h"
#include "widgets/VtkView.h"

#include <memory>

namespace hew::widgets {

namespace detail {
struct SceneProps;
}

class SceneView : public VtkView {
  Q_OBJECT
 public:
  explicit SceneView(QWidget* parent = nullptr);
  ~SceneView() override;

  // Takes a copy; the scene is rebuilt on the next paint. The camera is re-framed when the
  // number of samples changes (a new session), kept otherwise.
  void setSnapshot(const SceneSnapshot& snapshot);
  void setSelectedSample(int index);
  const SceneSnapshot& snapshot() const { return snapshot_; }
  void resetCamera();

 signals:
  void samplePicked(int index);

 protected:
  void clicked(int x, int y) override;
  void beforeRender() override;

 private:
  SceneSnapshot snapshot_;
  std::unique_ptr<detail::SceneProps> props_;
  bool dirty_ = true;
  bool reframe_ = true;
};

}  // namespace hew::widgets
