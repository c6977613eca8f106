#include "widgets/OffscreenRenderer.h"

#include "widgets/OffscreenContext.h"
#include "widgets/detail/PlotBuilder.h"
#include "widgets/detail/SceneBuilder.h"

#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkContextActor.h>
#include <vtkContextScene.h>
#include <vtkFileOutputWindow.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkLogger.h>
#include <vtkNew.h>
#include <vtkOutputWindow.h>
#include <vtkRenderer.h>

namespace hew::widgets {

struct OffscreenRenderer::Impl {
  std::unique_ptr<OffscreenContext> context;
};

OffscreenRenderer::OffscreenRenderer() : impl_(std::make_unique<Impl>()) {}
OffscreenRenderer::~OffscreenRenderer() = default;

std::unique_ptr<OffscreenRenderer> OffscreenRenderer::create(std::string* why) {
  auto ctx = OffscreenContext::create(why);
  if (!ctx) return nullptr;
  std::unique_ptr<OffscreenRenderer> r(new OffscreenRenderer());
  r->impl_->context = std::move(ctx);
  return r;
}

std::string OffscreenRenderer::rendererName() const { return impl_->context->rendererName(); }

std::string OffscreenRenderer::rendererDescription() {
  return impl_->context->rendererDescription();
}

namespace {

// A generic render window on the EGL context: it is always current (we make it so) and
// blits its result into the FBO bound before Render().
vtkSmartPointer<vtkGenericOpenGLRenderWindow> makeWindow(OffscreenContext* ctx, int w, int h) {
  auto window = vtkSmartPointer<vtkGenericOpenGLRenderWindow>::New();
  window->SetOwnContext(false);
  window->SetFrameBlitModeToBlitToCurrent();
  window->SetMultiSamples(0);
  window->SetIsDirect(true);
  window->SetSupportsOpenGL(true);
  window->SetIsCurrent(true);
  window->SetMapped(1);
  window->SetSize(w, h);
  vtkNew<vtkCallbackCommand> makeCurrent;
  makeCurrent->SetClientData(ctx);
  makeCurrent->SetCallback([](vtkObject*, unsigned long, void* clientData, void*) {
    static_cast<OffscreenContext*>(clientData)->makeCurrent();
  });
  window->AddObserver(vtkCommand::WindowMakeCurrentEvent, makeCurrent);
  return window;
}

QImage renderWindow(OffscreenContext* ctx, vtkGenericOpenGLRenderWindow* window, int w, int h) {
  ctx->bindFramebuffer(w, h);
  window->SetReadyForRendering(true);
  window->Render();
  ctx->bindFramebuffer(w, h);
  QImage image = ctx->readFramebuffer();
  window->Finalize();  // release VTK's GL objects; the context outlives the window
  return image;
}

}  // namespace

Expected<QImage> OffscreenRenderer::renderScene(const SceneSnapshot& snapshot, int width,
                                                int height) {
  if (width <= 0 || height <= 0 || width > 8192 || height > 8192)
    return Status::invalidInput("image size must be between 1 and 8192 pixels");
  auto window = makeWindow(impl_->context.get(), width, height);
  vtkNew<vtkRenderer> renderer;
  window->AddRenderer(renderer);
  detail::SceneProps props;
  detail::buildScene(renderer, snapshot, &props, true);
  QImage image = renderWindow(impl_->context.get(), window, width, height);
  if (image.isNull()) return Status::internal("offscreen rendering produced no image");
  return image;
}

Expected<QImage> OffscreenRenderer::renderPlot(PlotKind kind, const SceneSnapshot& snapshot,
                                               int width, int height) {
  if (width <= 0 || height <= 0 || width > 8192 || height > 8192)
    return Status::invalidInput("image size must be between 1 and 8192 pixels");
  auto window = makeWindow(impl_->context.get(), width, height);
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(1, 1, 1);
  window->AddRenderer(renderer);
  vtkNew<vtkContextActor> actor;
  actor->GetScene()->SetRenderer(renderer);
  detail::buildPlot(actor->GetScene(), kind, snapshot);
  renderer->AddActor(actor);
  QImage image = renderWindow(impl_->context.get(), window, width, height);
  if (image.isNull()) return Status::internal("offscreen rendering produced no image");
  return image;
}

void quietVtkOutput(const std::string& logPath) {
  vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
  if (!logPath.empty()) {
    vtkNew<vtkFileOutputWindow> file;
    file->SetFileName(logPath.c_str());
    file->AppendOn();
    vtkOutputWindow::SetInstance(file);
  } else {
    vtkOutputWindow::GetInstance()->SetDisplayModeToNever();
  }
  vtkObject::GlobalWarningDisplayOff();
}

}  // namespace hew::widgets
