#include "widgets/VtkGLWidget.h"

#include "widgets/detail/VtkWindow.h"

#include <QMouseEvent>
#include <QOpenGLContext>
#include <QOpenGLFunctions>
#include <QSurfaceFormat>
#include <QWheelEvent>

#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkOpenGLState.h>

#include <cmath>

namespace hew::widgets {

namespace {
QSurfaceFormat vtkFormat() {
  // VTK 9.1's OpenGL2 backend needs 3.2 core; no multisampling (llvmpipe pays for it).
  QSurfaceFormat f;
  f.setRenderableType(QSurfaceFormat::OpenGL);
  f.setVersion(3, 2);
  f.setProfile(QSurfaceFormat::CoreProfile);
  f.setDepthBufferSize(24);
  f.setStencilBufferSize(8);
  f.setSamples(0);
  f.setSwapInterval(0);
  return f;
}
}  // namespace

VtkGLWidget::VtkGLWidget(QWidget* parent) : QOpenGLWidget(parent), window_(std::make_unique<detail::VtkWindow>()) {
  setFormat(vtkFormat());
  setFocusPolicy(Qt::StrongFocus);
  setMouseTracking(false);
  setMinimumSize(160, 120);
  auto& w = *window_->window;
  w.SetOwnContext(false);
  w.SetFrameBlitModeToBlitToCurrent();
  w.SetReadyForRendering(false);
  w.SetMultiSamples(0);
  w.AddRenderer(window_->renderer);
  window_->interactor->SetRenderWindow(&w);
  window_->interactor->EnableRenderOff();  // renders go through Qt's update()/paintGL
  vtkNew<vtkInteractorStyleTrackballCamera> style;
  window_->interactor->SetInteractorStyle(style);

  // The generic window asks its host through events; answer for Qt's context.
  auto onEvent = [](vtkObject*, unsigned long eventId, void* clientData, void* callData) {
    auto* self = static_cast<VtkGLWidget*>(clientData);
    switch (eventId) {
      case vtkCommand::WindowMakeCurrentEvent:
        self->makeCurrent();
        break;
      case vtkCommand::WindowIsCurrentEvent:
        *static_cast<bool*>(callData) =
            self->context() != nullptr && QOpenGLContext::currentContext() == self->context();
        break;
      case vtkCommand::WindowSupportsOpenGLEvent:
        *static_cast<int*>(callData) = 1;
        break;
      case vtkCommand::WindowIsDirectEvent:
        *static_cast<int*>(callData) = 1;
        break;
      case vtkCommand::RenderEvent:  // the interactor asks for a frame
        self->update();
        break;
      default:
        break;
    }
  };
  vtkNew<vtkCallbackCommand> cb;
  cb->SetCallback(onEvent);
  cb->SetClientData(this);
  w.AddObserver(vtkCommand::WindowMakeCurrentEvent, cb);
  w.AddObserver(vtkCommand::WindowIsCurrentEvent, cb);
  w.AddObserver(vtkCommand::WindowSupportsOpenGLEvent, cb);
  w.AddObserver(vtkCommand::WindowIsDirectEvent, cb);
  window_->interactor->AddObserver(vtkCommand::RenderEvent, cb);
}

VtkGLWidget::~VtkGLWidget() {
  // Our members die before QOpenGLWidget destroys its context: stop listening first.
  disconnect(contextConnection_);
  // Release VTK's GL resources while Qt's context still exists.
  if (context() != nullptr) {
    makeCurrent();
    window_->window->Finalize();
    doneCurrent();
  }
}

void VtkGLWidget::initializeGL() {
  auto& w = *window_->window;
  contextConnection_ = connect(context(), &QOpenGLContext::aboutToBeDestroyed, this, [this] {
    makeCurrent();
    window_->window->Finalize();
    doneCurrent();
  }, Qt::DirectConnection);
  const qreal dpr = devicePixelRatioF();
  w.SetSize(std::lround(width() * dpr), std::lround(height() * dpr));
  w.SetMapped(1);
  w.SetIsCurrent(true);
  w.OpenGLInitContext();
  window_->interactor->Initialize();
  window_->interactor->SetSize(w.GetSize());
}

void VtkGLWidget::resizeGL(int w, int h) {
  const qreal dpr = devicePixelRatioF();
  window_->window->SetSize(std::lround(w * dpr), std::lround(h * dpr));
  window_->interactor->SetSize(window_->window->GetSize());
}

void VtkGLWidget::paintGL() {
  auto& w = *window_->window;
  const qreal dpr = devicePixelRatioF();
  w.SetSize(std::lround(width() * dpr), std::lround(height() * dpr));
  beforeRender();
  // Qt leaves its own GL state behind; VTK caches state, so reset its view of it.
  // Qt's compositor may leave pixel-store and scissor state that VTK does not reset
  // (garbled text textures, clipped clears): put them back to GL's defaults.
  if (QOpenGLContext* ctx = QOpenGLContext::currentContext()) {
    QOpenGLFunctions* f = ctx->functions();
    f->glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    f->glPixelStorei(GL_PACK_ALIGNMENT, 4);
    f->glPixelStorei(0x0CF2 /* GL_UNPACK_ROW_LENGTH */, 0);
    f->glPixelStorei(0x0D02 /* GL_PACK_ROW_LENGTH */, 0);
    f->glDisable(GL_SCISSOR_TEST);
    f->glDisable(GL_BLEND);
  }
  vtkOpenGLState* state = w.GetState();
  state->Reset();
  state->Push();
  state->vtkglDepthFunc(GL_LEQUAL);  // Qt sets GL_LESS, VTK expects GL_LEQUAL
  w.SetReadyForRendering(true);
  w.Render();
  w.SetReadyForRendering(false);
  state->Pop();
  if (++frames_ == 1) emit firstFrameDrawn();
}

void VtkGLWidget::renderNow() {
  if (!isValid()) return;
  makeCurrent();
  // Bind Qt's FBO like QOpenGLWidget does before paintGL.
  QOpenGLContext::currentContext()->functions();
  paintGL();
  doneCurrent();
}

void VtkGLWidget::setEventPosition(const QPointF& p, Qt::KeyboardModifiers m) {
  const qreal dpr = devicePixelRatioF();
  window_->interactor->SetEventInformationFlipY(static_cast<int>(p.x() * dpr), static_cast<int>(p.y() * dpr),
                                                (m & Qt::ControlModifier) ? 1 : 0, (m & Qt::ShiftModifier) ? 1 : 0);
  window_->interactor->SetAltKey((m & Qt::AltModifier) ? 1 : 0);
}

void VtkGLWidget::mousePressEvent(QMouseEvent* e) {
  pressPos_ = e->position().toPoint();
  setEventPosition(e->position(), e->modifiers());
  auto& i = *window_->interactor;
  switch (e->button()) {
    case Qt::LeftButton: i.InvokeEvent(vtkCommand::LeftButtonPressEvent); break;
    case Qt::MiddleButton: i.InvokeEvent(vtkCommand::MiddleButtonPressEvent); break;
    case Qt::RightButton: i.InvokeEvent(vtkCommand::RightButtonPressEvent); break;
    default: break;
  }
  update();
}

void VtkGLWidget::mouseReleaseEvent(QMouseEvent* e) {
  setEventPosition(e->position(), e->modifiers());
  auto& i = *window_->interactor;
  switch (e->button()) {
    case Qt::LeftButton: i.InvokeEvent(vtkCommand::LeftButtonReleaseEvent); break;
    case Qt::MiddleButton: i.InvokeEvent(vtkCommand::MiddleButtonReleaseEvent); break;
    case Qt::RightButton: i.InvokeEvent(vtkCommand::RightButtonReleaseEvent); break;
    default: break;
  }
  if (e->button() == Qt::LeftButton && (e->position().toPoint() - pressPos_).manhattanLength() <= 3) {
    const int* pos = i.GetEventPosition();
    clicked(pos[0], pos[1]);
  }
  update();
}

void VtkGLWidget::mouseMoveEvent(QMouseEvent* e) {
  setEventPosition(e->position(), e->modifiers());
  window_->interactor->InvokeEvent(vtkCommand::MouseMoveEvent);
  update();
}

void VtkGLWidget::wheelEvent(QWheelEvent* e) {
  setEventPosition(e->position(), e->modifiers());
  const int delta = e->angleDelta().y();
  if (delta > 0) window_->interactor->InvokeEvent(vtkCommand::MouseWheelForwardEvent);
  else if (delta < 0) window_->interactor->InvokeEvent(vtkCommand::MouseWheelBackwardEvent);
  e->accept();
  update();
}

void VtkGLWidget::keyPressEvent(QKeyEvent* e) {
  const QByteArray text = e->text().toLatin1();
  const char key = text.isEmpty() ? 0 : text.at(0);
  auto& i = *window_->interactor;
  i.SetKeyEventInformation((e->modifiers() & Qt::ControlModifier) ? 1 : 0,
                           (e->modifiers() & Qt::ShiftModifier) ? 1 : 0, key, e->isAutoRepeat() ? 1 : 0,
                           text.isEmpty() ? nullptr : text.constData());
  // 'q'/'e' would end VTK's event loop, which the generic interactor does not own; ignore them.
  if (key == 'q' || key == 'e' || key == 'Q' || key == 'E') return;
  i.InvokeEvent(vtkCommand::KeyPressEvent);
  if (key != 0) i.InvokeEvent(vtkCommand::CharEvent);
  update();
}

void VtkGLWidget::keyReleaseEvent(QKeyEvent* e) {
  window_->interactor->InvokeEvent(vtkCommand::KeyReleaseEvent);
  QOpenGLWidget::keyReleaseEvent(e);
}

void VtkGLWidget::enterEvent(QEnterEvent* e) {
  window_->interactor->InvokeEvent(vtkCommand::EnterEvent);
  QOpenGLWidget::enterEvent(e);
}

void VtkGLWidget::leaveEvent(QEvent* e) {
  window_->interactor->InvokeEvent(vtkCommand::LeaveEvent);
  QOpenGLWidget::leaveEvent(e);
}

}  // namespace hew::widgets
