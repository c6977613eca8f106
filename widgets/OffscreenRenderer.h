#pragma once
// Renders the 3D scene and the plots of a SceneSnapshot to images with no display: the
// EGL surfaceless context of OffscreenContext (Mesa llvmpipe) and a
// vtkGenericOpenGLRenderWindow drawing into its framebuffer object. Used by the headless
// report and by the image tests, so that both see exactly what the GUI draws.

#include "base/Status.h"
#include "widgets/PlotKind.h"
#include "widgets/SceneSnapshot.h"

#include <QImage>

#include <memory>
#include <string>

namespace hew::widgets {

class OffscreenRenderer {
 public:
  // nullptr with `why` when no software EGL context can be created.
  static std::unique_ptr<OffscreenRenderer> create(std::string* why);
  ~OffscreenRenderer();

  Expected<QImage> renderScene(const SceneSnapshot& snapshot, int width, int height);
  Expected<QImage> renderPlot(PlotKind kind, const SceneSnapshot& snapshot, int width, int height);
  std::string rendererName() const;
  // "llvmpipe (LLVM 15.0.6, 256 bits) via EGL surfaceless": what the figures are drawn with.
  std::string rendererDescription();

 private:
  OffscreenRenderer();
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Silences VTK's console output (its GLEW/GLX messages on a display-less EGL context and
// warnings meant for developers) so that a technician sees only the workbench's messages.
// Messages go to `logPath` when non-empty.
void quietVtkOutput(const std::string& logPath = {});

}  // namespace hew::widgets
