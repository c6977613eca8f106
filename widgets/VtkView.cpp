#include "widgets/VtkView.h"

#include "widgets/OffscreenContext.h"
#include "widgets/detail/VtkWindow.h"

#include <QMouseEvent>
#include <QPainter>
#include <QWheelEvent>

#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkOpenGLState.h>

#include <cmath>

namespace hew::widgets {

VtkView::VtkView(QWidget* parent) : QWidget(parent), window_(std::make_unique<detail::VtkWindow>()) {
  setFocusPolicy(Qt::StrongFocus);
  setMouseTracking(false);
  setMinimumSize(160, 120);
  // We paint every pixel from the rendered frame: no background erase, no flicker.
  setAttribute(Qt::WA_OpaquePaintEvent);
  auto& w = *window_->window;
  w.SetOwnContext(false);
  w.SetFrameBlitModeToBlitToCurrent();  // into the FBO bound by OffscreenContext
  w.SetMultiSamples(0);                 // llvmpipe pays for multisampling
  w.SetIsDirect(true);
  w.SetSupportsOpenGL(true);
  w.SetReadyForRendering(false);
  w.AddRenderer(window_->renderer);
  window_->interactor->SetRenderWindow(&w);
  window_->interactor->EnableRenderOff();  // frames go through requestRender()/paintEvent
  vtkNew<vtkInteractorStyleTrackballCamera> style;
  window_->interactor->SetInteractorStyle(style);

  auto onEvent = [](vtkObject*, unsigned long eventId, void* clientData, void* callData) {
    auto* self = static_cast<VtkView*>(clientData);
    switch (eventId) {
      case vtkCommand::WindowMakeCurrentEvent:
        if (self->context_) self->context_->makeCurrent();
        break;
      case vtkCommand::WindowIsCurrentEvent:
        *static_cast<bool*>(callData) = self->context_ != nullptr && self->context_->isCurrent();
        break;
      case vtkCommand::RenderEvent:  // the interactor (camera moves) asks for a frame
        self->requestRender();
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
  window_->interactor->AddObserver(vtkCommand::RenderEvent, cb);
}

VtkView::~VtkView() {
  // Release VTK's GL objects while our context still exists.
  if (context_ && initialised_) {
    context_->makeCurrent();
    window_->window->Finalize();
  }
}

bool VtkView::ensureContext() {
  if (context_) return true;
  if (!error_.empty()) return false;
  context_ = OffscreenContext::create(&error_);
  if (!context_) {
    if (error_.empty()) error_ = "no software OpenGL context";
    return false;
  }
  return true;
}

void VtkView::requestRender() {
  needsRender_ = true;
  update();
}

void VtkView::render() {
  if (!ensureContext()) return;
  const qreal dpr = devicePixelRatioF();
  const int pw = std::max(1L, std::lround(width() * dpr)), ph = std::max(1L, std::lround(height() * dpr));
  auto& w = *window_->window;
  context_->bindFramebuffer(pw, ph);
  if (!initialised_) {
    w.SetSize(pw, ph);
    w.SetMapped(1);
    w.SetIsCurrent(true);
    w.OpenGLInitContext();
    window_->interactor->Initialize();
    initialised_ = true;
  }
  w.SetSize(pw, ph);
  window_->interactor->SetSize(pw, ph);
  beforeRender();
  vtkOpenGLState* state = w.GetState();
  state->Reset();  // our FBO binding and viewport were set behind VTK's cache
  w.SetReadyForRendering(true);
  w.Render();
  w.SetReadyForRendering(false);
  context_->readFramebufferInto(&frame_);
  frame_.setDevicePixelRatio(dpr);
  needsRender_ = false;
  if (++frames_ == 1) emit firstFrameDrawn();
}

void VtkView::renderNow() {
  render();
  update();
}

void VtkView::paintEvent(QPaintEvent*) {
  const qreal dpr = devicePixelRatioF();
  if (needsRender_ || frame_.isNull() || frame_.width() != std::lround(width() * dpr) ||
      frame_.height() != std::lround(height() * dpr))
    render();
  QPainter p(this);
  if (frame_.isNull()) {
    p.fillRect(rect(), palette().window());
    p.drawText(rect().adjusted(8, 8, -8, -8), Qt::AlignCenter | Qt::TextWordWrap,
               QString::fromStdString("The 3D view cannot draw: " + error_));
    return;
  }
  p.drawImage(QPointF(0, 0), frame_);
}

void VtkView::resizeEvent(QResizeEvent* e) {
  QWidget::resizeEvent(e);
  needsRender_ = true;
}

void VtkView::setEventPosition(const QPointF& p, Qt::KeyboardModifiers m) {
  const qreal dpr = devicePixelRatioF();
  window_->interactor->SetEventInformationFlipY(static_cast<int>(p.x() * dpr), static_cast<int>(p.y() * dpr),
                                                (m & Qt::ControlModifier) ? 1 : 0, (m & Qt::ShiftModifier) ? 1 : 0);
  window_->interactor->SetAltKey((m & Qt::AltModifier) ? 1 : 0);
}

void VtkView::mousePressEvent(QMouseEvent* e) {
  if (!initialised_) return;
  pressPos_ = e->position().toPoint();
  setEventPosition(e->position(), e->modifiers());
  auto& i = *window_->interactor;
  switch (e->button()) {
    case Qt::LeftButton: i.InvokeEvent(vtkCommand::LeftButtonPressEvent); break;
    case Qt::MiddleButton: i.InvokeEvent(vtkCommand::MiddleButtonPressEvent); break;
    case Qt::RightButton: i.InvokeEvent(vtkCommand::RightButtonPressEvent); break;
    default: break;
  }
  requestRender();
}

void VtkView::mouseReleaseEvent(QMouseEvent* e) {
  if (!initialised_) return;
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
    // Picking reads VTK's buffers: make our context current first.
    if (context_) context_->makeCurrent();
    clicked(pos[0], pos[1]);
  }
  requestRender();
}

void VtkView::mouseMoveEvent(QMouseEvent* e) {
  if (!initialised_) return;
  setEventPosition(e->position(), e->modifiers());
  window_->interactor->InvokeEvent(vtkCommand::MouseMoveEvent);
  requestRender();
}

void VtkView::wheelEvent(QWheelEvent* e) {
  if (!initialised_) return;
  setEventPosition(e->position(), e->modifiers());
  const int delta = e->angleDelta().y();
  if (delta > 0) window_->interactor->InvokeEvent(vtkCommand::MouseWheelForwardEvent);
  else if (delta < 0) window_->interactor->InvokeEvent(vtkCommand::MouseWheelBackwardEvent);
  e->accept();
  requestRender();
}

void VtkView::keyPressEvent(QKeyEvent* e) {
  if (!initialised_) return QWidget::keyPressEvent(e);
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
  requestRender();
}

void VtkView::keyReleaseEvent(QKeyEvent* e) {
  if (initialised_) window_->interactor->InvokeEvent(vtkCommand::KeyReleaseEvent);
  QWidget::keyReleaseEvent(e);
}

void VtkView::enterEvent(QEnterEvent* e) {
  if (initialised_) window_->interactor->InvokeEvent(vtkCommand::EnterEvent);
  QWidget::enterEvent(e);
}

void VtkView::leaveEvent(QEvent* e) {
  if (initialised_) window_->interactor->InvokeEvent(vtkCommand::LeaveEvent);
  QWidget::leaveEvent(e);
}

}  // namespace hew::widgets
