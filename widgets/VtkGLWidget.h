#pragma once
// A QOpenGLWidget hosting a VTK render window. VTK's own Qt module (GUISupportQt) is not
// used: Debian builds it against Qt5 and it crashes when mixed with Qt6. Instead the
// widget owns a vtkGenericOpenGLRenderWindow that draws into Qt's framebuffer object
// (SetOwnContext(false), SetFrameBlitModeToBlitToCurrent, rendered in paintGL), and a
// vtkGenericRenderWindowInteractor fed with Qt's mouse, wheel and key events.
// Subclasses build their scene through detail/VtkWindow.h (VTK types stay out of here).

#include <QOpenGLWidget>

#include <memory>

namespace hew::widgets {

namespace detail {
struct VtkWindow;
}

class VtkGLWidget : public QOpenGLWidget {
  Q_OBJECT
 public:
  explicit VtkGLWidget(QWidget* parent = nullptr);
  ~VtkGLWidget() override;

  // Frames drawn since construction (benchmarks).
  long long frameCount() const { return frames_; }
  // Render once now (synchronously, the context made current) — for benchmarks and tests.
  void renderNow();

  detail::VtkWindow& vtk() { return *window_; }

 signals:
  void firstFrameDrawn();

 protected:
  void initializeGL() override;
  void paintGL() override;
  void resizeGL(int w, int h) override;
  void mousePressEvent(QMouseEvent* e) override;
  void mouseReleaseEvent(QMouseEvent* e) override;
  void mouseMoveEvent(QMouseEvent* e) override;
  void wheelEvent(QWheelEvent* e) override;
  void keyPressEvent(QKeyEvent* e) override;
  void keyReleaseEvent(QKeyEvent* e) override;
  void enterEvent(QEnterEvent* e) override;
  void leaveEvent(QEvent* e) override;
  // A click (press and release within a few pixels): x, y in VTK display coordinates.
  virtual void clicked(int /*x*/, int /*y*/) {}
  // Called in paintGL before VTK renders (update actors from a new snapshot there).
  virtual void beforeRender() {}

 private:
  void setEventPosition(const QPointF& p, Qt::KeyboardModifiers m);
  std::unique_ptr<detail::VtkWindow> window_;
  long long frames_ = 0;
  QPoint pressPos_;
  QMetaObject::Connection contextConnection_;
};

}  // namespace hew::widgets
