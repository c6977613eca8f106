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

 protected:
  void paintEvent(QPaintEvent* e) override;

 private:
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
