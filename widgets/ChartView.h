#pragma once
// A VTK chart of a ChartSpec in a Qt widget (built on the render thread like PlotView);
// drag to pan, wheel to zoom. setChart replaces the whole chart (cheap: a few series).

#include "widgets/ChartSpec.h"
#include "widgets/VtkView.h"

#include <memory>

namespace hew::widgets {

class ChartView : public VtkView {
  Q_OBJECT
 public:
  explicit ChartView(QWidget* parent = nullptr);
  ~ChartView() override;
  void setChart(ChartSpec spec);
  const ChartSpec& chart() const { return spec_; }  // the last one given

 private:
  struct Work;
  std::shared_ptr<Work> work_;  // the render thread's side
  ChartSpec spec_;
  long long generation_ = 0;
};

}  // namespace hew::widgets
