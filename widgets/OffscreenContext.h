#pragma once
// A software OpenGL context with no window system: EGL on Mesa's surfaceless platform
// (EGL_PLATFORM_SURFACELESS_MESA, llvmpipe), no pbuffer, drawing into a framebuffer object.
// The headless report renders its 3D scene and plots through it with DISPLAY unset.
// (OSMesa does not work with Debian's GLX-built VTK, and recent Mesa removed it.)

#include <QImage>

#include <memory>
#include <string>

namespace hew::widgets {

class OffscreenContext {
 public:
  // nullptr with `why` filled when EGL or the surfaceless platform is unavailable.
  static std::unique_ptr<OffscreenContext> create(std::string* why);
  ~OffscreenContext();
  OffscreenContext(const OffscreenContext&) = delete;
  OffscreenContext& operator=(const OffscreenContext&) = delete;

  bool makeCurrent();
  bool isCurrent() const;
  // Makes the context current and binds a colour+depth FBO of this size (re-created when
  // the size changes). Returns the GL name of the FBO.
  unsigned int bindFramebuffer(int width, int height);
  // Reads the bound FBO (top row first).
  QImage readFramebuffer() const;
  // Reads width × height pixels of the currently bound read framebuffer into `image`
  // (Format_RGB32, top row first; reused when the size matches): the views' path.
  void readPixelsInto(QImage* image, int width, int height) const;
  std::string rendererName() const;  // GL_RENDERER, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)"
  // GL_RENDERER of this context and the platform: "llvmpipe (...) via EGL surfaceless", the
  // line the report and `--version` print. Makes the context current.
  std::string rendererDescription();

 private:
  OffscreenContext();
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// `--version`'s line: creates a context (a few milliseconds, no display needed) and describes
// it, or says in words why there is none ("unavailable: EGL has no Mesa surfaceless ...").
std::string probeSoftwareRenderer();

}  // namespace hew::widgets
