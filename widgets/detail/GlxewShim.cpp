// GLEW 2.2 (Debian's, which VTK 9.1 links) makes glewInit() fail when no GLX display is
// current: glewInit = glewContextInit + glxewInit, and glxewInit returns
// GLEW_ERROR_NO_GLX_DISPLAY on an EGL context. VTK then refuses to initialise
// ("GLEW could not be initialized: Unknown error") and renders nothing. VTK only needs the
// GL entry points, not GLX's, so this definition (which the executable exports and libGLEW
// reaches through its PLT) skips GLX when there is no X display and forwards to GLEW's own
// glxewInit otherwise (the Qt window under X11/GLX).
#include <GL/glx.h>
#include <dlfcn.h>

extern "C" __attribute__((visibility("default"))) unsigned int glxewInit() {
  if (glXGetCurrentDisplay() != nullptr) {
    using Fn = unsigned int (*)();
    static const Fn real = reinterpret_cast<Fn>(dlsym(RTLD_NEXT, "glxewInit"));
    return real != nullptr ? real() : 0u;
  }
  return 0u;  // GLEW_OK: the GL entry points were loaded by glewContextInit
}
