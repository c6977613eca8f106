#pragma once
// A Qt widget showing a VTK render window drawn in software with no window-system GL: VTK
// renders through a vtkGenericOpenGLRenderWindow into a framebuffer object of this view's
// own EGL context on Mesa's surfaceless platform (OffscreenContext, llvmpipe), the pixels
// are read back into a QImage and painted with QPainter. It is the same path the headless
// report and the image tests use, so the GUI shows exactly what they write.
//
// Why not a QOpenGLWidget (VTK's GUISupportQt is Qt5-only on Debian, so the first version
// hosted the render window in a Qt6 QOpenGLWidget): with two such widgets in one window
// under Xvfb + llvmpipe the 3D view came out black on screen and streaked in grabs (seen
// 2026-12-15); a widget that owns its context and hands Qt an image has no shared GL state.
// Interaction: Qt's mouse, wheel and key events feed a vtkGenericRenderWindowInteractor.
// Subclasses build their scene through detail/VtkWindow.h (VTK types stay out of here).

#include <QImage>
#include <QWidget>

#include <memory>
#include <string>

namespace hew::widgets {

namespace detail {
struct VtkWindow;
}
class OffscreenContext;

class VtkView : public QWidget {
  Q_OBJECT
 public:
  explicit VtkView(QWidget* parent = nullptr);
  ~VtkView() override;

  // Frames rendered since construction (benchmarks, tests).
  long long frameCount() const { return frames_; }
  // Render once now, synchronously (benchmarks and tests); the widget repaints from it.
  void renderNow();
  // The last rendered frame (what the widget shows).
  const QImage& frame() const { return frame_; }
  // Empty when rendering works; otherwise why the view cannot draw (shown in the widget).
  const std::string& renderError() const { return error_; }

  detail::VtkWindow& vtk() { return *window_; }

 signals:
  void firstFrameDrawn();

 protected:
  void paintEvent(QPaintEvent* e) override;
  void resizeEvent(QResizeEvent* e) override;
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
  // Called before VTK renders (update actors from a new snapshot there).
  virtual void beforeRender() {}
  // Asks for a new VTK frame at the next paint.
  void requestRender();

 private:
  bool ensureContext();
  void render();
  void setEventPosition(const QPointF& p, Qt::KeyboardModifiers m);
  std::unique_ptr<detail::VtkWindow> window_;
  std::unique_ptr<OffscreenContext> context_;
  QImage frame_;
  std::string error_;
  bool needsRender_ = true;
  bool initialised_ = false;
  long long frames_ = 0;
  QPoint pressPos_;
};

}  // namespace hew::widgets
