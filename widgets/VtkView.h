#pragma once
// A Qt widget showing a VTK render window drawn in software on a worker thread, so that the
// GUI thread never waits for VTK (building a 1000-sample scene or rendering it at 1280×800
// under llvmpipe takes tens of milliseconds).
//
// Every VTK object of a view lives on one shared render thread (VtkRenderThread): jobs the
// widget posts there (new snapshot, camera moves, mouse events, picking) run in order; after
// them the view renders through a vtkGenericOpenGLRenderWindow into the framebuffer of its
// own EGL context on Mesa's surfaceless platform (OffscreenContext, llvmpipe), the pixels
// come back to the GUI thread as a QImage, and paintEvent draws the latest one. It is the
// path the headless report and the image tests use, so the GUI shows what they write.
// One thread for all views: VTK's text rendering keeps process-wide caches.
//
// Why not a QOpenGLWidget (VTK's GUISupportQt is Qt5-only on Debian, so the first version
// hosted the render window in a Qt6 QOpenGLWidget): with two such widgets in one window
// under Xvfb + llvmpipe the 3D view came out black on screen and streaked in grabs (seen
// 2026-12-15), and its renders ran on the GUI thread.

#include <QImage>
#include <QWidget>

#include <functional>
#include <memory>
#include <string>

namespace hew::widgets {

namespace detail {
struct VtkWindow;
struct ViewCore;
struct GuiHandle;  // the GUI-thread side of a view, reachable from the render thread by weak_ptr
}  // namespace detail

// Runs `job` on the one render thread (after the jobs already posted), for VTK work that is
// not a view's, such as the GUI's report figures. `job` must capture by value.
void postToRenderThread(std::function<void()> job);

class VtkView : public QWidget {
  Q_OBJECT
 public:
  explicit VtkView(QWidget* parent = nullptr);
  ~VtkView() override;

  // Frames received from the render thread since construction (benchmarks, tests).
  long long frameCount() const { return frames_; }
  // Renders now and waits for the frame (benchmarks and tests only; never from a view).
  void renderNow();
  // The last frame received (what the widget shows).
  const QImage& frame() const { return frame_; }
  // Empty while rendering works; otherwise why the view cannot draw (shown in the widget).
  const QString& renderError() const { return error_; }

 signals:
  void firstFrameDrawn();

 protected:
  // Runs `job` on the render thread with this view's VTK objects (in posting order), then
  // renders a frame when `render` is set. Jobs must capture by value; never `this`'s
  // GUI-side members.
  using Job = std::function<void(detail::VtkWindow&)>;
  void post(Job job, bool render = true);
  // Runs `job` on the render thread behind the jobs already posted and waits for it (test
  // queries only, like renderNow; never from a view's own event handling).
  void runNow(Job job);
  // Called on the render thread for a click (press and release within a few pixels), in
  // VTK display coordinates. Like a job, it must capture only shared state and QPointers.
  using ClickHandler = std::function<void(detail::VtkWindow&, int x, int y)>;
  void setClickHandler(ClickHandler handler);
  // From the render thread: runs `call` on the GUI thread with this view, unless the view is
  // gone by then (the handle is weak; it is only dereferenced on the GUI thread).
  std::weak_ptr<detail::GuiHandle> guiHandle() const;
  static void callOnGui(const std::weak_ptr<detail::GuiHandle>& handle,
                        std::function<void(VtkView&)> call);

  void paintEvent(QPaintEvent* e) override;
  void resizeEvent(QResizeEvent* e) override;
  void showEvent(QShowEvent* e) override;
  void mousePressEvent(QMouseEvent* e) override;
  void mouseReleaseEvent(QMouseEvent* e) override;
  void mouseMoveEvent(QMouseEvent* e) override;
  void wheelEvent(QWheelEvent* e) override;
  void keyPressEvent(QKeyEvent* e) override;

 private:
  void postSize();
  void postMouse(unsigned long vtkEvent, const QPointF& p, Qt::KeyboardModifiers m);
  void receiveFrame(const QImage& image, const QString& error);
  std::shared_ptr<detail::ViewCore> core_;
  std::shared_ptr<detail::GuiHandle> gui_;
  QImage frame_;
  QString error_;
  long long frames_ = 0;
  QPoint pressPos_;
};

}  // namespace hew::widgets
