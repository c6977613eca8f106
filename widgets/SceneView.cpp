#include "widgets/SceneView.h"

#include "widgets/detail/SceneBuilder.h"
#include "widgets/detail/VtkWindow.h"

#include <QPointer>
#include <vtkCamera.h>

#include <atomic>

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
}

}  // namespace hew::widgets
