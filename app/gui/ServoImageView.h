#pragma once
// The fixed camera's image plane during a servo (thesis chapter 5): the image frame, the
// goal pattern s* (crosses), each point's trajectory s(t) from its start (circle) to where
// it is now (filled disk). Pixel axes as the camera has them (u right, v down); the view
// fits the frame and every point, since the §5.7 goals leave the 512 × 512 image.
// Drawn with QPainter (no GL needed).

#include <Eigen/Core>
#include <QWidget>

#include <vector>

namespace hew::gui {

class ServoImageView : public QWidget {
  Q_OBJECT
 public:
  explicit ServoImageView(QWidget* parent = nullptr);
  void setImageSize(int width, int height);
  // goalPx: s*; trajectories[k]: the pixels of all points in image k.
  void setData(std::vector<Eigen::Vector2d> goalPx,
               std::vector<std::vector<Eigen::Vector2d>> trajectories);
  QSize sizeHint() const override { return {420, 420}; }
  QSize minimumSizeHint() const override { return {200, 200}; }

 protected:
  void paintEvent(QPaintEvent* e) override;

 private:
  int width_ = 512, height_ = 512;
  std::vector<Eigen::Vector2d> goal_;
  std::vector<std::vector<Eigen::Vector2d>> images_;
};

}  // namespace hew::gui
