// The platform half of the gl back end (Filament's split): EGL display, config and an
// OpenGL ES 3.0 context with no surface. Consumes nothing but the machine; produces a context
// that the driver (gl_renderer.cpp) makes current before each frame. Knows nothing of GL.
#pragma once

#include <phong/error.hpp>

#include <EGL/egl.h>

#include <memory>
#include <string>
#include <vector>

namespace phong::gl {

// One EGL display for the whole process, shared by every EglPlatform alive: eglTerminate
// is not reference-counted, so the last platform to go terminates it.
struct EglConnection;

// What EglPlatform throws when no display works: a backendError whose message lists the
// attempts, which it also keeps one by one for probe().
class EglUnavailable : public Error {
  public:
    explicit EglUnavailable(std::vector<std::string> tried);
    const std::vector<std::string>& attempts() const { return attempts_; }

  private:
    std::vector<std::string> attempts_;
};

class EglPlatform {
  public:
    // Tries, in order, EGL_PLATFORM_SURFACELESS_MESA, each EGL_EXT_device_enumeration device
    // and eglGetDisplay(EGL_DEFAULT_DISPLAY). Throws backendError("EGL: surfaceless: ...;
    // device 0: ...; default: ...") when none gives an OpenGL ES 3 context.
    EglPlatform();
    ~EglPlatform();
    EglPlatform(const EglPlatform&) = delete;
    EglPlatform& operator=(const EglPlatform&) = delete;

    // Makes this platform's context current on the calling thread, with EGL_NO_SURFACE.
    void makeCurrent();
    // Leaves no context current on the calling thread.
    void release();

    // Each display tried and its answer: "surfaceless: ok", "device 0: eglInitialize: ...".
    const std::vector<std::string>& attempts() const;

  private:
    std::shared_ptr<EglConnection> connection_;
    EGLContext context_ = EGL_NO_CONTEXT;
};

} // namespace phong::gl
