#include "widgets/PlotView.h"

#include "widgets/detail/ChartParts.h"
#include "widgets/detail/PlotBuilder.h"
#include "widgets/detail/VtkWindow.h"

#include <QResizeEvent>
#include <vtkContextActor.h>
#include <vtkContextScene.h>

#include <algorithm>
#include <atomic>

namespace hew::widgets {

// The render thread's side of a plot (only touched by jobs).
struct PlotView::Work {
  detail::ContextChart chart;
  SceneSnapshot snapshot;
  std::atomic<long long> latest{0};
};

PlotView::PlotView(PlotKind kind, QWidget* parent)
    : VtkView(parent), work_(std::make_shared<Work>()), kind_(kind) {
  setObjectName(QString("plot_") + plotKindName(kind));
  auto work = work_;
  post([work](detail::VtkWindow& w) { work->chart.attach(w); }, false);
  setClickHandler([work, kind, handle = guiHandle()](detail::VtkWindow&, int x, int y) {
    const int index =
        detail::samplePickedAt(work->chart.actor->GetScene(), kind, work->snapshot, x, y);
    if (index < 0) return;
    callOnGui(handle, [index](VtkView& v) { emit static_cast<PlotView&>(v).samplePicked(index); });
  });
}

PlotView::~PlotView() = default;

void PlotView::setSnapshot(const SceneSnapshot& snapshot) {
  setSnapshot(std::make_shared<const SceneSnapshot>(snapshot));
}

void PlotView::setSnapshot(std::shared_ptr<const SceneSnapshot> snapshot) {
  if (!snapshot) return;
  selected_ = snapshot->selectedSample;
  auto work = work_;
  const long long generation = ++generation_;
  work->latest = generation;
  auto copy = std::move(snapshot);
  const PlotKind kind = kind_;
  const bool wide = wide_;
  post([work, copy, generation, kind, wide](detail::VtkWindow&) {
    if (work->latest.load() != generation) return;  // a newer snapshot is queued
    work->snapshot = *copy;
    detail::buildPlot(work->chart.actor->GetScene(), kind, work->snapshot, wide);
  });
}

void PlotView::setSelectedSample(int index) {
  if (selected_ == index) return;
  selected_ = index;
  auto work = work_;
  const PlotKind kind = kind_;
  const bool wide = wide_;
  post([work, index, kind, wide](detail::VtkWindow&) {
    work->snapshot.selectedSample = index;
    detail::buildPlot(work->chart.actor->GetScene(), kind, work->snapshot, wide);
  });
}

void PlotView::resizeEvent(QResizeEvent* e) {
  VtkView::resizeEvent(e);
  const bool wide = width() > kWideAspect * std::max(1, height());
  // A new width changes the room the legend needs on the x axis (PlotBuilder), a new aspect
  // the layout; nothing to lay out before the first snapshot.
  if (wide == wide_ && e->size().width() == e->oldSize().width()) return;
  wide_ = wide;
  if (generation_ > 0) rebuild();
}

// The same snapshot laid out again (after the layout changed).
void PlotView::rebuild() {
  auto work = work_;
  const PlotKind kind = kind_;
  const bool wide = wide_;
  post([work, kind, wide](detail::VtkWindow&) {
    detail::buildPlot(work->chart.actor->GetScene(), kind, work->snapshot, wide);
  });
}

}  // namespace hew::widgets
