#include "widgets/SceneView.h"

#include "widgets/detail/SceneBuilder.h"
#include "widgets/detail/VtkWindow.h"

namespace hew::widgets {

SceneView::SceneView(QWidget* parent) : VtkView(parent), props_(std::make_unique<detail::SceneProps>()) {
  setObjectName("sceneView");
}

SceneView::~SceneView() = default;

void SceneView::setSnapshot(const SceneSnapshot& snapshot) {
  if (snapshot.samples.size() != snapshot_.samples.size()) reframe_ = true;
  snapshot_ = snapshot;
  dirty_ = true;
  requestRender();
}

void SceneView::setSelectedSample(int index) {
  if (snapshot_.selectedSample == index) return;
  snapshot_.selectedSample = index;
  dirty_ = true;
  requestRender();
}

void SceneView::resetCamera() {
  reframe_ = true;
  dirty_ = true;
  requestRender();
}

void SceneView::beforeRender() {
  if (!dirty_) return;
  detail::buildScene(vtk().renderer, snapshot_, props_.get(), reframe_);
  dirty_ = false;
  reframe_ = false;
}

void SceneView::clicked(int x, int y) {
  const int index = detail::pickSample(vtk().renderer, *props_, x, y);
  if (index >= 0) emit samplePicked(index);
}

}  // namespace hew::widgets
