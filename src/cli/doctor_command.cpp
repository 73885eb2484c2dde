// `phong doctor`: why phong renders the way it does on this machine. Consumes the machine
// (EGL, GL, the CPU, the libraries linked in); produces a report on stdout in sections:
//
//   [egl]       every EGL platform and device tried, and what each answered
//   [gl]        GL_VENDOR, GL_RENDERER, GL_VERSION, GL_SHADING_LANGUAGE_VERSION, EGL version
//   [backend]   what `--backend auto` will choose, and why (chooseBackend's own reasoning)
//   [cpu]       the x86 features the soft back end can dispatch to, and what it uses
//   [libraries] libpng, libjpeg-turbo, GLM, the compiler
//
// An EGL failure is an answer, not an error: doctor exits 0 whatever it finds, so that it
// can be run exactly where rendering fails (headless servers, containers).
#include "cli/backend.hpp"
#include "cli/commands.hpp"
#include "gl/egl_platform.hpp"
#include "gl/probe.hpp"
#include "soft/fragment_stage.hpp" // avx2Available

#include <phong/renderer.hpp>

#include <EGL/egl.h>
#include <GLES3/gl3.h>
#include <glm/glm.hpp>
#include <jpeglib.h>
#include <png.h>

#include <iostream>
#include <string>

namespace phong::cli {

namespace {

std::string orNone(const char* s) { return s && *s ? s : "(none)"; }

std::string glString(GLenum name) { return orNone(reinterpret_cast<const char*>(glGetString(name))); }

void eglSection(std::ostream& out, const gl::Probe& probe) {
    out << "[egl]\n";
    // Client extensions name the platforms this libEGL offers (EGL_MESA_platform_surfaceless, ...).
    out << "  client extensions: " << orNone(eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS)) << "\n";
    if (probe.attempts.empty()) out << "  tried: nothing (EGL reported no display to try)\n";
    for (const std::string& attempt : probe.attempts) out << "  tried " << attempt << "\n";
}

void glSection(std::ostream& out) {
    out << "[gl]\n";
    try {
        gl::EglPlatform platform;
        platform.makeCurrent();
        EGLDisplay display = eglGetCurrentDisplay();
        out << "  EGL_VERSION: " << orNone(eglQueryString(display, EGL_VERSION)) << "\n";
        out << "  EGL_VENDOR: " << orNone(eglQueryString(display, EGL_VENDOR)) << "\n";
        out << "  EGL_CLIENT_APIS: " << orNone(eglQueryString(display, EGL_CLIENT_APIS)) << "\n";
        out << "  GL_VENDOR: " << glString(GL_VENDOR) << "\n";
        out << "  GL_RENDERER: " << glString(GL_RENDERER) << "\n";
        out << "  GL_VERSION: " << glString(GL_VERSION) << "\n";
        out << "  GL_SHADING_LANGUAGE_VERSION: " << glString(GL_SHADING_LANGUAGE_VERSION) << "\n";
        GLint maxSize = 0, maxTexture = 0;
        glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &maxSize);
        glGetIntegerv(GL_MAX_TEXTURE_SIZE, &maxTexture);
        out << "  GL_MAX_RENDERBUFFER_SIZE: " << maxSize << ", GL_MAX_TEXTURE_SIZE: " << maxTexture << "\n";
        platform.release();
    } catch (const Error& e) {
        out << "  unavailable: " << e.what() << "\n";
    }
}

void backendSection(std::ostream& out, const gl::Probe& probe) {
    AutoChoice choice = explainAutoChoice(probe);
    out << "[backend]\n";
    out << "  auto chooses: " << choice.backend << "\n";
    out << "  why: " << choice.why << "\n";
    out << "  " << makeSoftRenderer()->description() << "\n";
}

void cpuSection(std::ostream& out) {
    out << "[cpu]\n";
    __builtin_cpu_init();
    auto feature = [&](const char* name, bool has) { out << "  " << name << ": " << (has ? "yes" : "no") << "\n"; };
    // __builtin_cpu_supports needs string literals, hence no loop.
    feature("sse2", __builtin_cpu_supports("sse2"));
    feature("sse4.1", __builtin_cpu_supports("sse4.1"));
    feature("avx2", __builtin_cpu_supports("avx2"));
    feature("fma", __builtin_cpu_supports("fma"));
    feature("avx512f", __builtin_cpu_supports("avx512f"));
    out << "  soft uses: "
        << (soft::avx2Available() ? "avx2 + fma (vertex stage, setup, small-triangle rasterizer, sampler, fragment "
                                    "shader), sse2 for the rest"
                                  : "sse2 everywhere (no avx2 + fma on this cpu)")
        << (soft::avx512Available() ? "; avx-512 f/dq/bw/vl (fragment shader 4 quads wide, 8x2 spans, 4-quad sampler, "
                                      "covered-block depth test)"
                                    : "")
        << "\n";
}

void librarySection(std::ostream& out) {
    out << "[libraries]\n";
    out << "  phong: " << PHONG_VERSION << "\n";
    out << "  libpng: " << png_get_libpng_ver(nullptr) << " (built against " << PNG_LIBPNG_VER_STRING << ")\n";
#ifdef LIBJPEG_TURBO_VERSION_NUMBER
    constexpr int jpeg = LIBJPEG_TURBO_VERSION_NUMBER; // MMMmmmppp
    out << "  libjpeg-turbo: " << jpeg / 1000000 << "." << jpeg / 1000 % 1000 << "." << jpeg % 1000
        << " (libjpeg API " << JPEG_LIB_VERSION << ")\n";
#else
    out << "  libjpeg: API " << JPEG_LIB_VERSION << "\n";
#endif
    out << "  GLM: " << GLM_VERSION_MAJOR << "." << GLM_VERSION_MINOR << "." << GLM_VERSION_PATCH << "."
        << GLM_VERSION_REVISION << "\n";
#if defined(__clang__)
    out << "  compiler: clang " << __clang_version__ << "\n";
#elif defined(__GNUC__)
    out << "  compiler: gcc " << __VERSION__ << "\n";
#endif
}

} // namespace

DoctorCommand::DoctorCommand(CLI::App& app) {
    command_ = app.add_subcommand("doctor", "Report EGL/GL, the back end auto picks and why, CPU features, libraries");
}

int DoctorCommand::run() {
    gl::Probe probe = gl::probe();
    eglSection(std::cout, probe);
    glSection(std::cout);
    backendSection(std::cout, probe);
    cpuSection(std::cout);
    librarySection(std::cout);
    return 0;
}

} // namespace phong::cli
