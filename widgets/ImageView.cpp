#include "widgets/ImageView.h"

#include "widgets/Palette.h"

#include <QPainter>
#include <QPainterPath>
#include <QPointer>
#include <QtConcurrent/QtConcurrentRun>

#include <cmath>

namespace hew::widgets {

ImageView::ImageView(QWidget* parent) : QWidget(parent) {
  setObjectName("imageView");
  setMinimumSize(240, 180);
  setAutoFillBackground(false);
}

void ImageView::setSample(const SampleView* sample, const CameraIntrinsics& camera, double) {
  hasSample_ = sample != nullptr;
  if (sample != nullptr) sample_ = *sample;
  camera_ = camera;
  const QString path = hasSample_ ? QString::fromStdString(sample_.imagePath) : QString();
  if (path != loadedPath_) {
    loadedPath_ = path;
    // Decoding a camera frame costs tens of milliseconds: a worker does it, the newest
    // request wins; recent images come from a small cache.
    if (const QImage* cached = cache_.object(path)) {
      image_ = *cached;
      loading_ = false;
    } else {
      image_ = QImage();
      loading_ = !path.isEmpty();
      if (loading_) {
        QPointer<ImageView> self(this);
        (void)QtConcurrent::run([path] {
          return QImage(path);
        }).then(this, [self, path](const QImage& decoded) {
          if (!self) return;
          if (!decoded.isNull())
            self->cache_.insert(path, new QImage(decoded),
                                static_cast<int>(decoded.sizeInBytes() >> 20) + 1);
          if (path != self->loadedPath_) return;  // a newer selection is on display
          self->image_ = decoded;
          self->loading_ = false;
          self->update();
        });
      }
    }
  }
  update();
}

void ImageView::setMagnification(double m) {
  magnification_ = std::max(1.0, m);
  update();
}

void ImageView::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.setRenderHint(QPainter::Antialiasing);
  p.fillRect(rect(), QColor(60, 63, 68));
  if (!hasSample_) {
    p.setPen(Qt::white);
    p.drawText(rect(), Qt::AlignCenter, tr("Select a sample to see its image"));
    return;
  }
  const QSizeF imageSize =
      image_.isNull() ? QSizeF(camera_.width, camera_.height) : QSizeF(image_.size());
  const double scale =
      std::min((width() - 8) / imageSize.width(), (height() - 40) / imageSize.height());
  const QPointF origin((width() - imageSize.width() * scale) / 2,
                       32 + (height() - 40 - imageSize.height() * scale) / 2);
  const QRectF target(origin, imageSize * scale);
  if (image_.isNull()) {
    p.fillRect(target, QColor(28, 30, 34));
    p.setPen(QColor(150, 150, 150));
    p.drawText(target.adjusted(6, 6, -6, -6), Qt::AlignTop | Qt::AlignLeft,
               sample_.imagePath.empty() ? tr("no image in this session")
               : loading_
                   ? tr("loading %1…").arg(QString::fromStdString(sample_.imagePath))
                   : tr("image not found: %1").arg(QString::fromStdString(sample_.imagePath)));
  } else {
    p.drawImage(target, image_);
  }
  auto toWidget = [&](const Eigen::Vector2d& px) {
    return QPointF(origin.x() + px.x() * scale, origin.y() + px.y() * scale);
  };

  const Rgb state = stateColor(sample_.state);
  const QColor stateQ = QColor::fromRgbF(state.r, state.g, state.b);
  // Header: id, state, the reason in words.
  p.setPen(Qt::white);
  QFont f = font();
  f.setBold(true);
  p.setFont(f);
  QString header = QString::fromStdString(sample_.id) + "  ";
  p.drawText(QPointF(8, 18), header);
  const double hx = 8 + p.fontMetrics().horizontalAdvance(header);
  p.setPen(stateQ);
  p.drawText(QPointF(hx, 18), QString(sampleStateName(sample_.state)));
  f.setBold(false);
  p.setFont(f);
  p.setPen(QColor(230, 230, 230));
  if (!sample_.reason.empty())
    p.drawText(QRectF(hx + 110, 4, width() - hx - 116, 24),
               Qt::AlignVCenter | Qt::AlignLeft | Qt::TextSingleLine,
               QString::fromStdString(sample_.reason));

  const size_t n = std::min(sample_.detectedCorners.size(), sample_.reprojectedCorners.size());
  // Detected (or pose-projected) corners: green circles.
  p.setPen(QPen(QColor(80, 220, 120), 1.5));
  for (const auto& c : sample_.detectedCorners) p.drawEllipse(toWidget(c), 3.5, 3.5);
  // Predicted corners: red crosses; residual vectors magnified, yellow.
  double rms = 0;
  for (size_t k = 0; k < n; ++k) {
    const QPointF d = toWidget(sample_.detectedCorners[k]);
    const Eigen::Vector2d r = sample_.reprojectedCorners[k] - sample_.detectedCorners[k];
    rms += r.squaredNorm();
    const QPointF q = toWidget(sample_.reprojectedCorners[k]);
    p.setPen(QPen(QColor(255, 70, 70), 1.5));
    p.drawLine(q + QPointF(-3, -3), q + QPointF(3, 3));
    p.drawLine(q + QPointF(-3, 3), q + QPointF(3, -3));
    p.setPen(QPen(QColor(255, 215, 0), 1.8));
    p.drawLine(d, d + QPointF(r.x(), r.y()) * magnification_ * scale);
  }
  if (n > 0) rms = std::sqrt(rms / static_cast<double>(n));
  // Legend at the bottom.
  p.setPen(QColor(230, 230, 230));
  QString legend =
      n > 0 ? tr("o %1   x predicted by the calibration   — residual ×%2   RMS %3 px")
                  .arg(sample_.cornersFromPose ? tr("board seen through this sample's camera pose")
                                               : tr("detected corners"))
                  .arg(magnification_, 0, 'f', 0)
                  .arg(rms, 0, 'f', 2)
      : sample_.detectedCorners.empty() ? tr("no corners for this sample")
      : (sample_.state == SampleState::Excluded || sample_.state == SampleState::Rejected)
          ? tr("not used in the solve: no predicted corners")
          : tr("not solved yet: no predicted corners");
  p.drawText(QRectF(8, height() - 22, width() - 16, 20), Qt::AlignLeft | Qt::AlignVCenter, legend);
}

}  // namespace hew::widgets
