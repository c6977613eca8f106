#pragma once
// A VTK chart (detail/PlotBuilder) in a Qt widget; drag to pan, wheel to zoom.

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
  void setSelectedSample(int index);
  PlotKind kind() const { return kind_; }

 protected:
  void beforeRender() override;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  PlotKind kind_;
  SceneSnapshot snapshot_;
  bool dirty_ = true;
};

}  // namespace hew::widgets
