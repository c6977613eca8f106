#include "widgets/ImageView.h"

#include "widgets/Palette.h"

#include <QCoreApplication>
#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <QPointer>
#include <QWheelEvent>
#include <QtConcurrent/QtConcurrentRun>

#include <algorithm>
#include <cmath>

namespace hew::widgets {

ImageView::ImageView(QWidget* parent) : QWidget(parent) {
  setObjectName("imageView");
  setToolTip(tr("Wheel: zoom about the cursor; drag: pan; double-click: the whole image"));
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
        // The continuation's context is the application, not this panel: Qt 6.4 posts it from
        // the pool thread, and a panel destroyed meanwhile (its window closed) left a dangling
        // receiver in the GUI thread's event queue (a crash seen in MainWindowTest). `self` is
        // checked on the GUI thread.
        (void)QtConcurrent::run([path] {
          return QImage(path);
        }).then(QCoreApplication::instance(), [self, path](const QImage& decoded) {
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

QSizeF ImageView::imageSize() const {
  return image_.isNull() ? QSizeF(std::max(camera_.width, 1), std::max(camera_.height, 1))
                         : QSizeF(image_.size());
}

ImageView::Frame ImageView::frame() const {
  const QSizeF size = imageSize();
  const double fitScale =
      std::max(1e-6, std::min((width() - 8) / size.width(), (height() - 40) / size.height()));
  const QPointF fitOrigin((width() - size.width() * fitScale) / 2,
                          32 + (height() - 40 - size.height() * fitScale) / 2);
  Frame f;
  f.fit = QRectF(fitOrigin, size * fitScale);
  f.scale = fitScale * zoom_;
  const QPointF centre =
      centrePx_.x() < 0 ? QPointF(size.width() / 2, size.height() / 2) : centrePx_;
  f.origin = f.fit.center() - centre * f.scale;
  return f;
}

QPointF ImageView::imagePixelAt(const QPointF& w) const {
  const Frame f = frame();
  return (w - f.origin) / f.scale;
}

void ImageView::setZoom(double zoom, const QPointF& about) {
  const QPointF px = imagePixelAt(about);
  zoom_ = std::clamp(zoom, 1.0, 40.0);
  // Keep `px` under `about`: the new centre is the pixel at the fit rectangle's centre.
  const Frame f = frame();
  const QPointF origin = about - px * f.scale;
  centrePx_ = (f.fit.center() - origin) / f.scale;
  if (zoom_ == 1.0) centrePx_ = QPointF(-1, -1);
  update();
}

void ImageView::resetZoom() {
  zoom_ = 1.0;
  centrePx_ = QPointF(-1, -1);
  update();
}

void ImageView::wheelEvent(QWheelEvent* e) {
  const double steps = e->angleDelta().y() / 120.0;
  if (steps == 0 || !hasSample_) return;
  setZoom(zoom_ * std::pow(1.25, steps), e->position());
  e->accept();
}

void ImageView::mousePressEvent(QMouseEvent* e) { dragFrom_ = e->position(); }

void ImageView::mouseMoveEvent(QMouseEvent* e) {
  if (!(e->buttons() & Qt::LeftButton) || zoom_ <= 1.0) return;
  const Frame f = frame();
  const QPointF size(imageSize().width(), imageSize().height());
  const QPointF centre = centrePx_.x() < 0 ? size / 2 : centrePx_;
  centrePx_ = centre - (e->position() - dragFrom_) / f.scale;
  dragFrom_ = e->position();
  update();
}

void ImageView::mouseDoubleClickEvent(QMouseEvent*) { resetZoom(); }

void ImageView::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.setRenderHint(QPainter::Antialiasing);
  p.fillRect(rect(), QColor(60, 63, 68));
  if (!hasSample_) {
    p.setPen(Qt::white);
    p.drawText(rect(), Qt::AlignCenter, tr("Select a sample to see its image"));
    return;
  }
  const Frame fr = frame();
  const double scale = fr.scale;
  const QPointF origin = fr.origin;
  auto toWidget = [&](const Eigen::Vector2d& px) {
    return QPointF(origin.x() + px.x() * scale, origin.y() + px.y() * scale);
  };
  // The image and its overlays, zoomed, inside the rectangle the whole image fits.
  p.save();
  p.setClipRect(fr.fit);
  if (image_.isNull()) {
    p.fillRect(fr.fit, QColor(28, 30, 34));
    p.setPen(QColor(150, 150, 150));
    p.drawText(fr.fit.adjusted(6, 6, -6, -6), Qt::AlignTop | Qt::AlignLeft,
               sample_.imagePath.empty() ? tr("no image in this session")
               : loading_
                   ? tr("loading %1…").arg(QString::fromStdString(sample_.imagePath))
                   : tr("image not found: %1").arg(QString::fromStdString(sample_.imagePath)));
  } else {
    p.drawImage(QRectF(origin, imageSize() * scale), image_);
  }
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
  p.restore();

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
  // Legend at the bottom.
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
  if (zoom_ > 1.0) legend += tr("   zoom ×%1 (double-click: fit)").arg(zoom_, 0, 'f', 1);
  p.drawText(QRectF(8, height() - 22, width() - 16, 20), Qt::AlignLeft | Qt::AlignVCenter, legend);
}

}  // namespace hew::widgets
