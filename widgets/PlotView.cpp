#include "widgets/PlotView.h"

#include "widgets/detail/PlotBuilder.h"
#include "widgets/detail/VtkWindow.h"

#include <vtkContextActor.h>
#include <vtkContextInteractorStyle.h>
#include <vtkContextScene.h>

namespace hew::widgets {

struct PlotView::Impl {
  vtkNew<vtkContextActor> actor;
  vtkNew<vtkContextInteractorStyle> style;
};

PlotView::PlotView(PlotKind kind, QWidget* parent)
    : VtkView(parent), impl_(std::make_unique<Impl>()), kind_(kind) {
  setObjectName(QString("plot_") + plotKindName(kind));
  vtk().renderer->SetBackground(1, 1, 1);
  impl_->actor->GetScene()->SetRenderer(vtk().renderer);
  vtk().renderer->AddActor(impl_->actor);
  impl_->style->SetScene(impl_->actor->GetScene());
  vtk().interactor->SetInteractorStyle(impl_->style);
}

PlotView::~PlotView() = default;

void PlotView::setSnapshot(const SceneSnapshot& snapshot) {
  snapshot_ = snapshot;
  dirty_ = true;
  requestRender();
}

void PlotView::setSelectedSample(int index) {
  if (snapshot_.selectedSample == index) return;
  snapshot_.selectedSample = index;
  dirty_ = true;
  requestRender();
}

void PlotView::beforeRender() {
  if (!dirty_) return;
  detail::buildPlot(impl_->actor->GetScene(), kind_, snapshot_);
  dirty_ = false;
}

}  // namespace hew::widgets
