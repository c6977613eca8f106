#include "gui/ServoImageView.h"

#include <QPainter>
#include <QPainterPath>

#include <algorithm>
#include <cmath>

namespace hew::gui {

namespace {
const QColor kPointColours[] = {QColor(31, 119, 180), QColor(44, 160, 44),  QColor(148, 103, 189),
                                QColor(255, 127, 14), QColor(23, 190, 207), QColor(140, 86, 75)};
const QColor kGoal(214, 39, 40);

// A round tick step near span / 6 (1, 2 or 5 × 10^k).
double tickStep(double span) {
  const double raw = span / 6.0;
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * p >= raw) return m * p;
  return 10.0 * p;
}
}  // namespace

ServoImageView::ServoImageView(QWidget* parent) : QWidget(parent) {
  setObjectName("servoImage");
  setAttribute(Qt::WA_OpaquePaintEvent);
}

void ServoImageView::setImageSize(int width, int height) {
  width_ = width;
  height_ = height;
  update();
}

void ServoImageView::setData(std::vector<Eigen::Vector2d> goalPx,
                             std::vector<std::vector<Eigen::Vector2d>> trajectories) {
  goal_ = std::move(goalPx);
  images_ = std::move(trajectories);
  update();
}

void ServoImageView::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.fillRect(rect(), QColor(250, 250, 248));
  p.setRenderHint(QPainter::Antialiasing);
  // Pixel bounds: the image frame and every point, with a margin.
  double u0 = 0, v0 = 0, u1 = width_, v1 = height_;
  auto grow = [&](const Eigen::Vector2d& x) {
    if (!std::isfinite(x.x()) || !std::isfinite(x.y())) return;
    u0 = std::min(u0, x.x()), u1 = std::max(u1, x.x());
    v0 = std::min(v0, x.y()), v1 = std::max(v1, x.y());
  };
  for (const auto& g : goal_) grow(g);
  for (const auto& img : images_)
    for (const auto& x : img) grow(x);
  const double margin = 0.05 * std::max(u1 - u0, v1 - v0);
  u0 -= margin, v0 -= margin, u1 += margin, v1 += margin;
  const QRectF area = QRectF(rect()).adjusted(52, 40, -12, -44);
  const double scale = std::min(area.width() / (u1 - u0), area.height() / (v1 - v0));
  const QPointF origin(area.left() + 0.5 * (area.width() - scale * (u1 - u0)) - scale * u0,
                       area.top() + 0.5 * (area.height() - scale * (v1 - v0)) - scale * v0);
  auto at = [&](const Eigen::Vector2d& x) {
    return QPointF(origin.x() + scale * x.x(), origin.y() + scale * x.y());
  };
  // The image frame, then ticks along the top and left of the drawn region.
  p.setPen(QPen(QColor(90, 90, 90), 1.5));
  p.setBrush(Qt::white);
  p.drawRect(QRectF(at({0, 0}), at({double(width_), double(height_)})));
  p.setPen(QColor(70, 70, 70));
  const QPointF topLeft = at({u0, v0});
  const double step = tickStep(std::max(u1 - u0, v1 - v0));
  for (double u = std::ceil(u0 / step) * step; u <= u1; u += step) {
    const double x = at({u, v0}).x();
    p.drawLine(QPointF(x, topLeft.y() - 4), QPointF(x, topLeft.y()));
    p.drawText(QRectF(x - 30, topLeft.y() - 20, 60, 14), Qt::AlignCenter, QString::number(u));
  }
  for (double v = std::ceil(v0 / step) * step; v <= v1; v += step) {
    const double y = at({u0, v}).y();
    p.drawLine(QPointF(topLeft.x() - 4, y), QPointF(topLeft.x(), y));
    p.drawText(QRectF(topLeft.x() - 48, y - 7, 42, 14), Qt::AlignRight | Qt::AlignVCenter,
               QString::number(v));
  }
  p.drawText(QRectF(topLeft.x(), topLeft.y() - 36, 200, 14), Qt::AlignLeft | Qt::AlignVCenter,
             tr("u (px) →    v (px) ↓"));
  p.drawText(QRectF(8, height() - 40, width() - 16, 36), Qt::AlignLeft | Qt::TextWordWrap,
             tr("✕ goal s*   ○ start   ● now   — trajectory of each point b_j\n"
                "frame: the %1 × %2 px image (u_c = v_c = 256)")
                 .arg(width_)
                 .arg(height_));
  // Trajectories, start and current points.
  const size_t n = images_.empty() ? 0 : images_.front().size();
  for (size_t j = 0; j < n; ++j) {
    const QColor c = kPointColours[j % 6];
    QPainterPath path;
    for (size_t k = 0; k < images_.size(); ++k) {
      if (j >= images_[k].size()) continue;
      if (k == 0)
        path.moveTo(at(images_[k][j]));
      else
        path.lineTo(at(images_[k][j]));
    }
    p.setBrush(Qt::NoBrush);
    p.setPen(QPen(c, 2));
    p.drawPath(path);
    p.drawEllipse(at(images_.front()[j]), 5, 5);
    p.setBrush(c);
    p.drawEllipse(at(images_.back()[j]), 4, 4);
  }
  p.setPen(QPen(kGoal, 2));
  for (size_t j = 0; j < goal_.size(); ++j) {
    const QPointF g = at(goal_[j]);
    p.drawLine(g + QPointF(-6, -6), g + QPointF(6, 6));
    p.drawLine(g + QPointF(-6, 6), g + QPointF(6, -6));
    p.drawText(g + QPointF(8, -6), QString("b%1*").arg(j + 1));
  }
}

}  // namespace hew::gui
