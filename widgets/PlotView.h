#pragma once
// A VTK chart (detail/PlotBuilder) in a Qt widget; drag to pan, wheel to zoom, click a sample
// to select it.

#include "widgets/PlotKind.h"
#include "widgets/SceneSnapshot.h"
#include "widgets/VtkView.h"

#include <memory>

namespace hew::widgets {

class PlotView : public VtkView {
  Q_OBJECT
 public:
  explicit PlotView(PlotKind kind, QWidget* parent = nullptr);
  ~PlotView() override;
  void setSnapshot(const SceneSnapshot& snapshot);
  void setSnapshot(std::shared_ptr<const SceneSnapshot> snapshot);  // shared, no copy
  void setSelectedSample(int index);
  PlotKind kind() const { return kind_; }
  // Whether the two stacked charts are laid out side by side: the view is more than
  // kWideAspect times wider than tall (set on resize; tests read it).
  bool wideLayout() const { return wide_; }
  static constexpr double kWideAspect = 2.5;

 signals:
  // A click (not a drag) on a sample's point or bar: its index in the snapshot.
  void samplePicked(int index);

 protected:
  void resizeEvent(QResizeEvent* e) override;

 private:
  void rebuild();
  struct Work;
  std::shared_ptr<Work> work_;  // the render thread's side
  PlotKind kind_;
  int selected_ = -1;
  long long generation_ = 0;
  bool wide_ = false;
};

}  // namespace hew::widgets
