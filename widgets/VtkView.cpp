#include "widgets/VtkView.h"

#include "widgets/OffscreenContext.h"
#include "widgets/detail/VtkWindow.h"

#include <QCoreApplication>
#include <QMouseEvent>
#include <QPainter>
#include <QPointer>
#include <QThread>
#include <QWheelEvent>
#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkOpenGLFramebufferObject.h>
#include <vtkOpenGLState.h>

#include <GL/gl.h>
#include <GL/glext.h>
#include <atomic>
#include <cmath>
#include <future>
#include <mutex>
#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>

namespace hew::widgets {

namespace detail {

struct GuiHandle {
  VtkView* view = nullptr;  // dereferenced on the GUI thread only
};

// The render thread's side of one view. Created, used and destroyed on the render thread
// only (the GUI thread holds the shared_ptr but never dereferences it).
struct ViewCore {
  std::unique_ptr<VtkWindow> vtk;
  std::unique_ptr<OffscreenContext> context;
  std::string error;
  bool initialised = false;
  bool dead = false;          // the widget is gone: ignore late jobs
  bool renderQueued = false;  // a render is already queued behind the pending jobs
  int width = 1, height = 1;  // pixels
  double dpr = 1.0;
  std::weak_ptr<GuiHandle> gui;  // where frames go (locked on the GUI thread only)
  std::function<void(VtkWindow&, int, int)> onClick;
};

namespace {

// One worker thread for every view, stopped when the application object goes away.
class RenderThread {
 public:
  static QObject* worker() {
    static RenderThread* self = [] {
      auto* t = new RenderThread();
      qAddPostRoutine([] { RenderThread::shutdown(); });
      return t;
    }();
    return self->worker_;
  }
  static void shutdown() {
    RenderThread* t = instance();
    if (t == nullptr) return;
    t->thread_.quit();
    t->thread_.wait();
  }

 private:
  RenderThread() {
    thread_.setObjectName("hew-vtk-render");
    worker_ = new QObject();
    worker_->moveToThread(&thread_);
    QObject::connect(&thread_, &QThread::finished, worker_, &QObject::deleteLater);
    thread_.start();
    // Nice the render thread (Linux: per thread) before it creates any context: Mesa's
    // llvmpipe threads inherit it, so on a 2-core machine the GUI thread wins the CPU and
    // stays responsive while a big scene renders.
    QMetaObject::invokeMethod(
        worker_, [] { setpriority(PRIO_PROCESS, static_cast<id_t>(::syscall(SYS_gettid)), 5); },
        Qt::QueuedConnection);
    instanceRef() = this;
  }
  static RenderThread*& instanceRef() {
    static RenderThread* p = nullptr;
    return p;
  }
  static RenderThread* instance() { return instanceRef(); }
  QThread thread_;
  QObject* worker_ = nullptr;
};

void ensureInitialised(ViewCore& core) {
  if (core.vtk) return;
  core.vtk = std::make_unique<VtkWindow>();
  auto& w = *core.vtk->window;
  w.SetOwnContext(false);
  w.SetFrameBlitModeToNoBlit();  // the frame is read from VTK's display framebuffer
  w.SetMultiSamples(0);          // llvmpipe pays for multisampling
  w.SetIsDirect(true);
  w.SetSupportsOpenGL(true);
  w.SetReadyForRendering(false);
  w.AddRenderer(core.vtk->renderer);
  core.vtk->interactor->SetRenderWindow(&w);
  core.vtk->interactor->EnableRenderOff();  // frames are rendered by renderFrame()
  vtkNew<vtkInteractorStyleTrackballCamera> style;
  core.vtk->interactor->SetInteractorStyle(style);
  auto onEvent = [](vtkObject*, unsigned long eventId, void* clientData, void* callData) {
    auto* c = static_cast<ViewCore*>(clientData);
    if (eventId == vtkCommand::WindowMakeCurrentEvent) {
      if (c->context) c->context->makeCurrent();
    } else if (eventId == vtkCommand::WindowIsCurrentEvent) {
      *static_cast<bool*>(callData) = c->context != nullptr && c->context->isCurrent();
    }
  };
  vtkNew<vtkCallbackCommand> cb;
  cb->SetCallback(onEvent);
  cb->SetClientData(&core);
  w.AddObserver(vtkCommand::WindowMakeCurrentEvent, cb);
  w.AddObserver(vtkCommand::WindowIsCurrentEvent, cb);
}

// Renders one frame of `core` (render thread). Returns a null image and fills `error` when
// no software context can be had.
QImage renderFrame(ViewCore& core, std::string* error) {
  ensureInitialised(core);
  if (!core.context) {
    if (!core.error.empty()) {
      *error = core.error;
      return {};
    }
    core.context = OffscreenContext::create(&core.error);
    if (!core.context) {
      if (core.error.empty()) core.error = "no software OpenGL context";
      *error = core.error;
      return {};
    }
  }
  auto& w = *core.vtk->window;
  const int pw = std::max(1, core.width), ph = std::max(1, core.height);
  core.context->bindFramebuffer(pw, ph);
  if (!core.initialised) {
    w.SetSize(pw, ph);
    w.SetMapped(1);
    w.SetIsCurrent(true);
    w.OpenGLInitContext();
    core.vtk->interactor->Initialize();
    core.initialised = true;
  }
  w.SetSize(pw, ph);
  core.vtk->interactor->SetSize(pw, ph);
  w.GetState()->Reset();  // our FBO binding and viewport were set behind VTK's cache
  w.SetReadyForRendering(true);
  w.Render();
  w.SetReadyForRendering(false);
  QImage image;
  if (vtkOpenGLFramebufferObject* display = w.GetDisplayFramebuffer()) {
    display->Bind(GL_READ_FRAMEBUFFER);
    display->ActivateReadBuffer(0);
    core.context->readPixelsInto(&image, pw, ph);
    image.setDevicePixelRatio(core.dpr);
  }
  return image;
}

void finalise(ViewCore& core) {
  if (core.vtk && core.context && core.initialised) {
    core.context->makeCurrent();
    core.vtk->window->Finalize();
  }
  core.vtk.reset();
  core.context.reset();
  core.dead = true;
}

}  // namespace
}  // namespace detail

VtkView::VtkView(QWidget* parent) : QWidget(parent), core_(std::make_shared<detail::ViewCore>()) {
  setFocusPolicy(Qt::StrongFocus);
  setMouseTracking(false);
  setMinimumSize(160, 120);
  setAttribute(Qt::WA_OpaquePaintEvent);  // every pixel comes from the frame: no erase
  gui_ = std::make_shared<detail::GuiHandle>();
  gui_->view = this;
  core_->gui = gui_;
  postSize();
}

VtkView::~VtkView() {
  // The GUI side goes now (late frames find no view); the VTK objects and the context are
  // released on the render thread after the jobs already queued. Nothing waits.
  gui_.reset();
  auto core = core_;
  QMetaObject::invokeMethod(
      detail::RenderThread::worker(), [core] { detail::finalise(*core); }, Qt::QueuedConnection);
}

std::weak_ptr<detail::GuiHandle> VtkView::guiHandle() const { return gui_; }

void VtkView::callOnGui(const std::weak_ptr<detail::GuiHandle>& handle,
                        std::function<void(VtkView&)> call) {
  QMetaObject::invokeMethod(
      qApp,
      [handle, call = std::move(call)] {
        if (auto g = handle.lock(); g && g->view != nullptr) call(*g->view);
      },
      Qt::QueuedConnection);
}

void postToRenderThread(std::function<void()> job) {
  QMetaObject::invokeMethod(detail::RenderThread::worker(), std::move(job), Qt::QueuedConnection);
}

void VtkView::post(Job job, bool render) {
  auto core = core_;
  QObject* worker = detail::RenderThread::worker();
  QMetaObject::invokeMethod(
      worker,
      [core, job = std::move(job)] {
        if (core->dead) return;
        detail::ensureInitialised(*core);
        if (job) job(*core->vtk);
      },
      Qt::QueuedConnection);
  if (!render) return;
  if (!isVisible()) return;  // hidden tabs and docks render when shown (showEvent → postSize)
  // One render behind all the jobs queued so far (a drag posts many moves, one frame each
  // burst).
  QMetaObject::invokeMethod(
      worker,
      [core, worker] {
        if (core->dead || core->renderQueued) return;
        core->renderQueued = true;
        QMetaObject::invokeMethod(
            worker,
            [core] {
              core->renderQueued = false;
              if (core->dead) return;
              std::string error;
              const QImage image = detail::renderFrame(*core, &error);
              const QString message = QString::fromStdString(error);
              VtkView::callOnGui(core->gui,
                                 [image, message](VtkView& v) { v.receiveFrame(image, message); });
            },
            Qt::QueuedConnection);
      },
      Qt::QueuedConnection);
}

void VtkView::setClickHandler(ClickHandler handler) {
  auto core = core_;
  post([core, handler = std::move(handler)](detail::VtkWindow&) { core->onClick = handler; },
       false);
}

void VtkView::renderNow() {
  // Tests and benchmarks only: waits on a future for the frame rendered behind the jobs
  // already posted.
  auto core = core_;
  auto done = std::make_shared<std::promise<std::pair<QImage, std::string>>>();
  auto frame = done->get_future();
  QMetaObject::invokeMethod(
      detail::RenderThread::worker(),
      [core, done] {
        std::string error;
        QImage image;
        if (!core->dead) image = detail::renderFrame(*core, &error);
        done->set_value({image, error});
      },
      Qt::QueuedConnection);
  auto [image, error] = frame.get();
  receiveFrame(image, QString::fromStdString(error));
  repaint();
}

void VtkView::runNow(Job job) {
  auto core = core_;
  auto done = std::make_shared<std::promise<void>>();
  auto finished = done->get_future();
  QMetaObject::invokeMethod(
      detail::RenderThread::worker(),
      [core, done, job = std::move(job)] {
        if (!core->dead) {
          detail::ensureInitialised(*core);
          job(*core->vtk);
        }
        done->set_value();
      },
      Qt::QueuedConnection);
  finished.wait();
}

void VtkView::receiveFrame(const QImage& image, const QString& error) {
  error_ = error;
  if (!image.isNull()) {
    frame_ = image;
    if (++frames_ == 1) emit firstFrameDrawn();
  }
  update();
}

void VtkView::postSize() {
  const double dpr = devicePixelRatioF();
  const int w = std::max(1L, std::lround(width() * dpr)),
            h = std::max(1L, std::lround(height() * dpr));
  auto core = core_;
  post([core, w, h, dpr](detail::VtkWindow&) {
    core->width = w;
    core->height = h;
    core->dpr = dpr;
  });
}

void VtkView::paintEvent(QPaintEvent*) {
  QPainter p(this);
  if (frame_.isNull()) {
    p.fillRect(rect(), QColor(238, 240, 242));
    p.setPen(QColor(60, 60, 60));
    p.drawText(rect().adjusted(8, 8, -8, -8), Qt::AlignCenter | Qt::TextWordWrap,
               error_.isEmpty() ? tr("Rendering…") : tr("This view cannot draw: %1").arg(error_));
    return;
  }
  // While a resize is being rendered, the last frame is stretched to the new size.
  const QSizeF logical = frame_.deviceIndependentSize();
  if (std::abs(logical.width() - width()) < 1 && std::abs(logical.height() - height()) < 1)
    p.drawImage(QPointF(0, 0), frame_);
  else
    p.drawImage(QRectF(0, 0, width(), height()), frame_);
}

void VtkView::resizeEvent(QResizeEvent* e) {
  QWidget::resizeEvent(e);
  postSize();
}

void VtkView::showEvent(QShowEvent* e) {
  QWidget::showEvent(e);
  postSize();
}

void VtkView::postMouse(unsigned long vtkEvent, const QPointF& pos, Qt::KeyboardModifiers m) {
  const double dpr = devicePixelRatioF();
  const int x = static_cast<int>(pos.x() * dpr), y = static_cast<int>(pos.y() * dpr);
  const int ctrl = (m & Qt::ControlModifier) ? 1 : 0, shift = (m & Qt::ShiftModifier) ? 1 : 0;
  const int alt = (m & Qt::AltModifier) ? 1 : 0;
  post([x, y, ctrl, shift, alt, vtkEvent](detail::VtkWindow& w) {
    w.interactor->SetEventInformationFlipY(x, y, ctrl, shift);
    w.interactor->SetAltKey(alt);
    w.interactor->InvokeEvent(vtkEvent);
  });
}

void VtkView::mousePressEvent(QMouseEvent* e) {
  pressPos_ = e->position().toPoint();
  switch (e->button()) {
    case Qt::LeftButton:
      postMouse(vtkCommand::LeftButtonPressEvent, e->position(), e->modifiers());
      break;
    case Qt::MiddleButton:
      postMouse(vtkCommand::MiddleButtonPressEvent, e->position(), e->modifiers());
      break;
    case Qt::RightButton:
      postMouse(vtkCommand::RightButtonPressEvent, e->position(), e->modifiers());
      break;
    default:
      break;
  }
}

void VtkView::mouseReleaseEvent(QMouseEvent* e) {
  switch (e->button()) {
    case Qt::LeftButton:
      postMouse(vtkCommand::LeftButtonReleaseEvent, e->position(), e->modifiers());
      break;
    case Qt::MiddleButton:
      postMouse(vtkCommand::MiddleButtonReleaseEvent, e->position(), e->modifiers());
      break;
    case Qt::RightButton:
      postMouse(vtkCommand::RightButtonReleaseEvent, e->position(), e->modifiers());
      break;
    default:
      break;
  }
  if (e->button() == Qt::LeftButton &&
      (e->position().toPoint() - pressPos_).manhattanLength() <= 3) {
    const double dpr = devicePixelRatioF();
    const int x = static_cast<int>(e->position().x() * dpr);
    const int y = static_cast<int>((height() - e->position().y()) * dpr);  // VTK's y goes up
    auto core = core_;
    post(
        [core, x, y](detail::VtkWindow& w) {
          if (core->onClick) core->onClick(w, x, y);
        },
        false);
  }
}

void VtkView::mouseMoveEvent(QMouseEvent* e) {
  postMouse(vtkCommand::MouseMoveEvent, e->position(), e->modifiers());
}

void VtkView::wheelEvent(QWheelEvent* e) {
  const int delta = e->angleDelta().y();
  if (delta > 0)
    postMouse(vtkCommand::MouseWheelForwardEvent, e->position(), e->modifiers());
  else if (delta < 0)
    postMouse(vtkCommand::MouseWheelBackwardEvent, e->position(), e->modifiers());
  e->accept();
}

void VtkView::keyPressEvent(QKeyEvent* e) {
  const QByteArray text = e->text().toLatin1();
  const char key = text.isEmpty() ? 0 : text.at(0);
  // 'q'/'e' would end VTK's event loop, which the generic interactor does not own.
  if (key == 0 || key == 'q' || key == 'e' || key == 'Q' || key == 'E')
    return QWidget::keyPressEvent(e);
  const int ctrl = (e->modifiers() & Qt::ControlModifier) ? 1 : 0,
            shift = (e->modifiers() & Qt::ShiftModifier) ? 1 : 0;
  post([key, ctrl, shift](detail::VtkWindow& w) {
    const char s[2] = {key, 0};
    w.interactor->SetKeyEventInformation(ctrl, shift, key, 0, s);
    w.interactor->InvokeEvent(vtkCommand::KeyPressEvent);
    w.interactor->InvokeEvent(vtkCommand::CharEvent);
  });
}

}  // namespace hew::widgets
