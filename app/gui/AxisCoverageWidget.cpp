#include "gui/AxisCoverageWidget.h"

#include <QPainter>

#include <algorithm>

namespace hew::gui {

AxisCoverageWidget::AxisCoverageWidget(QWidget* parent) : QWidget(parent) {
  setMinimumSize(180, 120);  // fits the default guided dock at 1366×768
}

void AxisCoverageWidget::setAxes(std::vector<Eigen::Vector3d> axes, std::vector<double> anglesDeg,
                                 bool hasSuggestion, const Eigen::Vector3d& suggestion) {
  axes_ = std::move(axes);
  angles_ = std::move(anglesDeg);
  hasSuggestion_ = hasSuggestion;
  suggestion_ = suggestion;
  update();
}

void AxisCoverageWidget::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.setRenderHint(QPainter::Antialiasing);
  p.fillRect(rect(), palette().base());
  const double r = std::min(width() / 4.0, height() / 2.0) - 12;
  const QPointF centres[2] = {QPointF(width() * 0.25, height() / 2.0 + 6),
                              QPointF(width() * 0.75, height() / 2.0 + 6)};
  const char* names[2] = {"camera +z hemisphere", "camera -z hemisphere"};  // elided below
  for (int hsph = 0; hsph < 2; ++hsph) {
    p.setPen(QPen(QColor(120, 120, 120), 1));
    p.setBrush(QColor(235, 240, 245));
    p.drawEllipse(centres[hsph], r, r);
    // Over its half of the widget (wider than the disc), shortened when even that is too narrow.
    const QRectF title(hsph * width() / 2.0, 0, width() / 2.0, 14);
    p.drawText(title, Qt::AlignCenter,
               p.fontMetrics().elidedText(tr(names[hsph]), Qt::ElideRight,
                                          static_cast<int>(title.width())));
  }
  // An axis and its opposite are the same line: draw both ends, one per hemisphere.
  auto plot = [&](const Eigen::Vector3d& a, const QColor& c, double size) {
    for (double s : {1.0, -1.0}) {
      const Eigen::Vector3d v = s * a;
      const int hsph = v.z() >= 0 ? 0 : 1;
      const QPointF at = centres[hsph] + QPointF(v.x() * r, -v.y() * r);
      p.setBrush(c);
      p.setPen(QPen(c.darker(150), 1));
      p.drawEllipse(at, size, size);
    }
  };
  for (size_t i = 0; i < axes_.size(); ++i) {
    const double angle = i < angles_.size() ? angles_[i] : 10.0;
    // Small rotations constrain their axis poorly: drawn smaller and paler.
    const double size = 2.0 + std::min(5.0, angle / 8.0);
    plot(axes_[i], QColor(40, 110, 200, angle < 5 ? 110 : 220), size);
  }
  if (hasSuggestion_) plot(suggestion_, QColor(255, 140, 0), 6.5);
}

}  // namespace hew::gui
