#pragma once
// Rotation axes of the motions as points on a sphere (orthographic, two hemispheres side
// by side), plus the suggested next axis: gaps on the sphere are directions the data does
// not constrain yet.

#include <Eigen/Core>
#include <QWidget>

#include <vector>

namespace hew::gui {

class AxisCoverageWidget : public QWidget {
  Q_OBJECT
 public:
  explicit AxisCoverageWidget(QWidget* parent = nullptr);
  void setAxes(std::vector<Eigen::Vector3d> axes, std::vector<double> anglesDeg, bool hasSuggestion,
               const Eigen::Vector3d& suggestion);
  QSize sizeHint() const override { return {300, 150}; }

 protected:
  void paintEvent(QPaintEvent*) override;

 private:
  std::vector<Eigen::Vector3d> axes_;
  std::vector<double> angles_;
  bool hasSuggestion_ = false;
  Eigen::Vector3d suggestion_ = Eigen::Vector3d::UnitX();
};

}  // namespace hew::gui
