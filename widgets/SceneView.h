#pragma once
// The 3D view: robot base, gripper and camera frames of every sample, frusta, the target,
// the calibrated transform and the screw axes of the motions (detail/SceneBuilder). A click
// on a sample marker selects that sample.

#include "widgets/SceneSnapshot.h"
#include "widgets/VtkView.h"

#include <QRectF>
#include <QString>
#include <QStringList>

#include <array>
#include <memory>
#include <optional>
#include <vector>

namespace hew::widgets {

// The 3D view's camera in the base frame (metres): remembered per session file.
struct SceneCamera {
  std::array<double, 3> position{0, 0, 1}, focalPoint{0, 0, 0}, viewUp{0, 0, 1};
  double viewAngleDeg = 30.0;  // the zoom (vtkCamera::Zoom narrows the view angle)
  bool operator==(const SceneCamera&) const = default;
  // As 10 numbers (for QSettings); nullopt unless `numbers` has 10 finite values.
  std::vector<double> toNumbers() const;
  static std::optional<SceneCamera> fromNumbers(const std::vector<double>& numbers);
};

// Where the labels were drawn in the last frame, in the frame's pixels (y up, VTK's display
// coordinates): for tests.
struct SceneLabelLayout {
  std::vector<QRectF> labels;
  QStringList texts;
  std::vector<QRectF> reserved;  // the legend's lines and the title
  int hidden = 0;                // labels with no free spot
};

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
  // Puts the camera where `camera` says (a remembered view); cameraMoved follows.
  void setCamera(const SceneCamera& camera);
  // Who the camera belongs to (the session file): cameraMoved names it, as it was when the
  // move was made (a move made before another session opened belongs to the earlier one).
  void setCameraOwner(const QString& owner) { owner_ = owner; }
  // Reports the camera as it is now through cameraMoved (e.g. when the session is saved).
  void reportCamera();
  // The camera after the jobs posted so far (waits for the render thread: tests only).
  SceneCamera camera();
  // The label placement of the last frame (waits for the render thread: tests only).
  SceneLabelLayout labelLayout();

 signals:
  void samplePicked(int index);
  // The camera was moved by the user (drag, wheel, keys) or by setCamera / orbitCamera; not
  // when the view frames a new scene by itself.
  void cameraMoved(const QString& owner, const hew::widgets::SceneCamera& camera);

 protected:
  void mouseReleaseEvent(QMouseEvent* e) override;
  void wheelEvent(QWheelEvent* e) override;
  void keyPressEvent(QKeyEvent* e) override;

 private:
  struct Work;
  std::shared_ptr<const SceneSnapshot> snapshot_ = std::make_shared<const SceneSnapshot>();
  int selected_ = -1;
  std::shared_ptr<Work> work_;  // the render thread's
  long long generation_ = 0;
  bool firstSnapshot_ = true;
  QString owner_;
};

}  // namespace hew::widgets
