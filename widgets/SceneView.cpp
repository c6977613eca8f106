#include "widgets/SceneView.h"

#include "widgets/detail/SceneBuilder.h"
#include "widgets/detail/VtkWindow.h"

#include <QKeyEvent>
#include <QMouseEvent>
#include <QPointer>
#include <QWheelEvent>
#include <vtkCamera.h>

#include <algorithm>
#include <atomic>
#include <cmath>

namespace hew::widgets {

// The render thread's copy of what the scene shows (only touched by jobs).
struct SceneView::Work {
  SceneSnapshot snapshot;
  detail::SceneProps props;
  std::atomic<long long> latest{0};  // generation of the newest snapshot posted
};

SceneView::SceneView(QWidget* parent) : VtkView(parent), work_(std::make_shared<Work>()) {
  setObjectName("sceneView");
  auto work = work_;
  setClickHandler([work, handle = guiHandle()](detail::VtkWindow& w, int x, int y) {
    const int index = detail::pickSample(w.renderer, work->props, x, y);
    if (index < 0) return;
    // The signal is emitted on the GUI thread, if the view still exists then.
    callOnGui(handle, [index](VtkView& v) { emit static_cast<SceneView&>(v).samplePicked(index); });
  });
}

SceneView::~SceneView() = default;

void SceneView::setSnapshot(const SceneSnapshot& snapshot) {
  setSnapshot(std::make_shared<const SceneSnapshot>(snapshot));
}

void SceneView::setSnapshot(std::shared_ptr<const SceneSnapshot> snapshot) {
  if (!snapshot) return;
  const bool reframe = snapshot->samples.size() != snapshot_->samples.size() || firstSnapshot_;
  firstSnapshot_ = false;
  snapshot_ = snapshot;
  selected_ = snapshot->selectedSample;
  auto work = work_;
  const long long generation = ++generation_;
  work->latest = generation;
  auto copy = std::move(snapshot);
  post([work, copy, generation, reframe](detail::VtkWindow& w) {
    // A newer snapshot is queued: skip this one (but keep a pending re-framing).
    if (work->latest.load() != generation) {
      if (reframe) work->props.reframePending = true;
      return;
    }
    work->snapshot = *copy;
    const bool frame = reframe || work->props.reframePending;
    work->props.reframePending = false;
    detail::buildScene(w.renderer, work->snapshot, &work->props, frame);
  });
}

void SceneView::setSelectedSample(int index) {
  if (selected_ == index) return;
  selected_ = index;
  auto work = work_;
  post([work, index](detail::VtkWindow& w) {
    work->snapshot.selectedSample = index;
    detail::buildSelection(w.renderer, work->snapshot, &work->props);
  });
}

void SceneView::resetCamera() {
  auto work = work_;
  post([work](detail::VtkWindow& w) {
    detail::buildScene(w.renderer, work->snapshot, &work->props, true);
  });
}

void SceneView::orbitCamera(double azimuthDeg) {
  post([azimuthDeg](detail::VtkWindow& w) { w.renderer->GetActiveCamera()->Azimuth(azimuthDeg); });
  reportCamera();
}

std::vector<double> SceneCamera::toNumbers() const {
  std::vector<double> n(position.begin(), position.end());
  n.insert(n.end(), focalPoint.begin(), focalPoint.end());
  n.insert(n.end(), viewUp.begin(), viewUp.end());
  n.push_back(viewAngleDeg);
  return n;
}

std::optional<SceneCamera> SceneCamera::fromNumbers(const std::vector<double>& n) {
  if (n.size() != 10 || !std::all_of(n.begin(), n.end(), [](double v) { return std::isfinite(v); }))
    return std::nullopt;
  SceneCamera c;
  std::copy(n.begin(), n.begin() + 3, c.position.begin());
  std::copy(n.begin() + 3, n.begin() + 6, c.focalPoint.begin());
  std::copy(n.begin() + 6, n.begin() + 9, c.viewUp.begin());
  c.viewAngleDeg = n[9];
  return c;
}

namespace {
SceneCamera cameraOf(vtkRenderer* renderer) {
  vtkCamera* cam = renderer->GetActiveCamera();
  SceneCamera c;
  cam->GetPosition(c.position.data());
  cam->GetFocalPoint(c.focalPoint.data());
  cam->GetViewUp(c.viewUp.data());
  c.viewAngleDeg = cam->GetViewAngle();
  return c;
}
}  // namespace

void SceneView::setCamera(const SceneCamera& c) {
  auto work = work_;
  post([c, work](detail::VtkWindow& w) {
    // A camera given supersedes a re-framing a skipped snapshot left pending (it would
    // otherwise undo a restored view with the next snapshot).
    work->props.reframePending = false;
    vtkCamera* cam = w.renderer->GetActiveCamera();
    cam->SetPosition(c.position.data());
    cam->SetFocalPoint(c.focalPoint.data());
    cam->SetViewUp(c.viewUp.data());
    cam->SetViewAngle(c.viewAngleDeg);
    w.renderer->ResetCameraClippingRange();
  });
  reportCamera();
}

void SceneView::reportCamera() {
  // Read behind the moves already posted; the owner is the one of the moment of the move.
  post(
      [owner = owner_, handle = guiHandle()](detail::VtkWindow& w) {
        const SceneCamera c = cameraOf(w.renderer);
        callOnGui(handle, [owner, c](VtkView& v) {
          emit static_cast<SceneView&>(v).cameraMoved(owner, c);
        });
      },
      false);
}

SceneCamera SceneView::camera() {
  SceneCamera c;
  runNow([&c](detail::VtkWindow& w) { c = cameraOf(w.renderer); });
  return c;
}

SceneLabelLayout SceneView::labelLayout() {
  SceneLabelLayout out;
  auto work = work_;
  runNow([work, &out](detail::VtkWindow&) {
    if (!work->props.labels) return;
    const detail::PlacedLabels& p = work->props.labels->placed();
    auto rect = [](const detail::ScreenRect& r) {
      return QRectF(r.x0, r.y0, r.x1 - r.x0, r.y1 - r.y0);
    };
    for (const auto& r : p.labels) out.labels.push_back(rect(r));
    for (const auto& t : p.texts) out.texts << QString::fromStdString(t);
    for (const auto& r : p.reserved) out.reserved.push_back(rect(r));
    out.hidden = p.hidden;
  });
  return out;
}

void SceneView::mouseReleaseEvent(QMouseEvent* e) {
  VtkView::mouseReleaseEvent(e);
  reportCamera();  // after a drag (a click leaves the camera as it was: same numbers)
}

void SceneView::wheelEvent(QWheelEvent* e) {
  VtkView::wheelEvent(e);
  reportCamera();
}

void SceneView::keyPressEvent(QKeyEvent* e) {
  VtkView::keyPressEvent(e);
  reportCamera();
}

}  // namespace hew::widgets
