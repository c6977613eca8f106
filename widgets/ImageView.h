#pragma once
// The image of one sample with its evidence: the detected corners (or, in a session without
// images, the board projected through the sample's own camera pose), the corners predicted
// through the solved chain, and the residual vectors between them magnified so that a
// sub-pixel error is visible. Drawn with QPainter (no GL needed).

#include "widgets/SceneSnapshot.h"

#include <QCache>
#include <QImage>
#include <QWidget>

namespace hew::widgets {

class ImageView : public QWidget {
  Q_OBJECT
 public:
  explicit ImageView(QWidget* parent = nullptr);
  void setSample(const SampleView* sample, const CameraIntrinsics& camera, double thresholdPx);
  void setMagnification(double m);
  double magnification() const { return magnification_; }
  QSize sizeHint() const override { return {480, 360}; }
  // Zoom (1 = the whole image fits) about the image pixel under the cursor with the wheel, pan
  // by dragging, double-click fits again; kept from one sample to the next, so that the same
  // corner can be compared across samples.
  double zoom() const { return zoom_; }
  void setZoom(double zoom, const QPointF& aboutWidgetPoint);
  void resetZoom();
  // The image pixel (x, y) drawn at a widget point.
  QPointF imagePixelAt(const QPointF& widgetPoint) const;

 protected:
  void paintEvent(QPaintEvent* e) override;
  void wheelEvent(QWheelEvent* e) override;
  void mousePressEvent(QMouseEvent* e) override;
  void mouseMoveEvent(QMouseEvent* e) override;
  void mouseDoubleClickEvent(QMouseEvent* e) override;

 private:
  struct Frame {
    QRectF fit;      // where the whole image is drawn at zoom 1 (the clip of the zoomed one)
    QPointF origin;  // widget point of image pixel (0, 0)
    double scale;    // widget pixels per image pixel
  };
  Frame frame() const;
  QSizeF imageSize() const;
  double zoom_ = 1.0;
  QPointF centrePx_{-1, -1};  // the image pixel at the centre of `fit` (−1: the image centre)
  QPointF dragFrom_;
  bool hasSample_ = false;
  SampleView sample_;
  CameraIntrinsics camera_;
  QImage image_;
  QString loadedPath_;
  bool loading_ = false;
  QCache<QString, QImage> cache_{64};  // decoded images, cost in MiB
  double magnification_ = 20.0;
};

}  // namespace hew::widgets
