#include "widgets/OffscreenContext.h"

#define GL_GLEXT_PROTOTYPES 1
#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/gl.h>
#include <GL/glext.h>
#include <cstdint>
#include <vector>

namespace hew::widgets {

struct OffscreenContext::Impl {
  EGLDisplay display = EGL_NO_DISPLAY;
  EGLContext context = EGL_NO_CONTEXT;
  GLuint fbo = 0, color = 0, depth = 0;
  int width = 0, height = 0;
};

OffscreenContext::OffscreenContext() : impl_(std::make_unique<Impl>()) {}

OffscreenContext::~OffscreenContext() {
  if (impl_->context != EGL_NO_CONTEXT) {
    eglMakeCurrent(impl_->display, EGL_NO_SURFACE, EGL_NO_SURFACE, impl_->context);
    if (impl_->fbo != 0) {
      glDeleteFramebuffers(1, &impl_->fbo);
      glDeleteRenderbuffers(1, &impl_->color);
      glDeleteRenderbuffers(1, &impl_->depth);
    }
    eglMakeCurrent(impl_->display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(impl_->display, impl_->context);
  }
  // The display is shared per process by EGL; eglTerminate would invalidate other users.
}

std::unique_ptr<OffscreenContext> OffscreenContext::create(std::string* why) {
  auto fail = [&](const std::string& m) -> std::unique_ptr<OffscreenContext> {
    if (why) *why = m;
    return nullptr;
  };
  const char* clientExtensions = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  if (clientExtensions == nullptr ||
      std::string(clientExtensions).find("EGL_MESA_platform_surfaceless") == std::string::npos)
    return fail("EGL has no Mesa surfaceless platform (install libegl-mesa0)");
  auto getPlatformDisplay = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
      eglGetProcAddress("eglGetPlatformDisplayEXT"));
  if (getPlatformDisplay == nullptr) return fail("eglGetPlatformDisplayEXT is not available");
  std::unique_ptr<OffscreenContext> ctx(new OffscreenContext());
  Impl& d = *ctx->impl_;
  d.display = getPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  EGLint major = 0, minor = 0;
  if (d.display == EGL_NO_DISPLAY || !eglInitialize(d.display, &major, &minor))
    return fail("cannot initialise the EGL surfaceless display");
  if (!eglBindAPI(EGL_OPENGL_API)) return fail("EGL cannot bind desktop OpenGL");
  const EGLint configAttributes[] = {EGL_RED_SIZE,   8,  EGL_GREEN_SIZE,      8,
                                     EGL_BLUE_SIZE,  8,  EGL_ALPHA_SIZE,      8,
                                     EGL_DEPTH_SIZE, 24, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT,
                                     EGL_NONE};
  EGLConfig config = nullptr;
  EGLint count = 0;
  eglChooseConfig(d.display, configAttributes, &config, 1, &count);
  // VTK 9.1 needs OpenGL 3.2; llvmpipe offers 4.5 in the compatibility profile.
  const EGLint contextAttributes[] = {EGL_CONTEXT_MAJOR_VERSION,
                                      3,
                                      EGL_CONTEXT_MINOR_VERSION,
                                      2,
                                      EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                      EGL_CONTEXT_OPENGL_COMPATIBILITY_PROFILE_BIT,
                                      EGL_NONE};
  d.context = eglCreateContext(d.display, count > 0 ? config : EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT,
                               contextAttributes);
  if (d.context == EGL_NO_CONTEXT) return fail("cannot create an OpenGL 3.2 context on EGL");
  if (!ctx->makeCurrent()) return fail("cannot make the EGL context current without a surface");
  return ctx;
}

bool OffscreenContext::makeCurrent() {
  return eglMakeCurrent(impl_->display, EGL_NO_SURFACE, EGL_NO_SURFACE, impl_->context) == EGL_TRUE;
}

bool OffscreenContext::isCurrent() const { return eglGetCurrentContext() == impl_->context; }

unsigned int OffscreenContext::bindFramebuffer(int width, int height) {
  makeCurrent();
  Impl& d = *impl_;
  if (d.fbo == 0 || d.width != width || d.height != height) {
    if (d.fbo != 0) {
      glDeleteFramebuffers(1, &d.fbo);
      glDeleteRenderbuffers(1, &d.color);
      glDeleteRenderbuffers(1, &d.depth);
    }
    glGenFramebuffers(1, &d.fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, d.fbo);
    glGenRenderbuffers(1, &d.color);
    glBindRenderbuffer(GL_RENDERBUFFER, d.color);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, d.color);
    glGenRenderbuffers(1, &d.depth);
    glBindRenderbuffer(GL_RENDERBUFFER, d.depth);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH24_STENCIL8, width, height);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER,
                              d.depth);
    d.width = width;
    d.height = height;
  }
  glBindFramebuffer(GL_FRAMEBUFFER, d.fbo);
  glViewport(0, 0, width, height);
  return d.fbo;
}

QImage OffscreenContext::readFramebuffer() const {
  const Impl& d = *impl_;
  QImage image;
  if (d.fbo == 0) return QImage(d.width, d.height, QImage::Format_RGB888);
  glBindFramebuffer(GL_FRAMEBUFFER, d.fbo);
  glReadBuffer(GL_COLOR_ATTACHMENT0);
  glFinish();
  readPixelsInto(&image, d.width, d.height);
  // Opaque RGB: the report's PNGs should not inherit the framebuffer's alpha.
  return image.convertToFormat(QImage::Format_RGB888);
}

void OffscreenContext::readPixelsInto(QImage* image, int width, int height) const {
  if (width <= 0 || height <= 0) return;
  if (image->width() != width || image->height() != height ||
      image->format() != QImage::Format_RGB32)
    *image = QImage(width, height, QImage::Format_RGB32);
  thread_local std::vector<unsigned char> pixels;
  pixels.resize(static_cast<size_t>(width) * height * 4);
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  glPixelStorei(GL_PACK_ROW_LENGTH, 0);
  // BGRA bytes are Qt's RGB32 (0xffRRGGBB) on little-endian machines; alpha is forced opaque.
  glReadPixels(0, 0, width, height, GL_BGRA, GL_UNSIGNED_BYTE, pixels.data());
  const size_t row = static_cast<size_t>(width) * 4;
  for (int y = 0; y < height; ++y) {  // GL's first row is the bottom one
    auto* dst = reinterpret_cast<uint32_t*>(image->scanLine(height - 1 - y));
    const auto* src =
        reinterpret_cast<const uint32_t*>(pixels.data() + static_cast<size_t>(y) * row);
    for (int x = 0; x < width; ++x) dst[x] = src[x] | 0xff000000u;
  }
}

std::string OffscreenContext::rendererName() const {
  const auto* s = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  return s ? s : "";
}

std::string OffscreenContext::rendererDescription() {
  if (!makeCurrent()) return "unavailable: the EGL context cannot be made current";
  const std::string name = rendererName();
  return (name.empty() ? std::string("an unnamed renderer") : name) + " via EGL surfaceless";
}

std::string probeSoftwareRenderer() {
  std::string why;
  const auto context = OffscreenContext::create(&why);
  if (!context) return "unavailable: " + why + " (the report gets no figures, the GUI no views)";
  return context->rendererDescription();
}

}  // namespace hew::widgets
