// The probes of `phong doctor` (doctor_report.hpp): consumes the machine (EGL, GL, the CPU,
// the libraries linked in, the environment); produces a DoctorReport. Each probe that can fail
// adds a problem that says what to install (Debian's package) or set.
#include "cli/doctor_report.hpp"

#include "cli/backend.hpp"
#include "cli/find_program.hpp"
#include "gl/egl_platform.hpp"
#include "gl/probe.hpp"
#include "image/text.hpp"
#include "image/texture_formats.hpp"
#include "soft/fragment_stage.hpp" // avx2Available

#include <phong/error.hpp>
#include <phong/renderer.hpp>

#include <EGL/egl.h>
#include <GLES3/gl3.h>

#include <GLFW/glfw3.h>
#include <OpenEXR/OpenEXRConfig.h>
#include <ft2build.h>
#include FT_FREETYPE_H
#include <glm/glm.hpp>
#include <jpeglib.h>
#include <png.h>

#include <cstdlib>
#include <filesystem>
#include <gif_lib.h>
#include <imgui.h>

namespace phong::cli {

namespace {

using Section = DoctorReport::Section;

std::string orNone(const char* s) { return s && *s ? s : "(none)"; }
std::string glString(GLenum name) { return orNone(reinterpret_cast<const char*>(glGetString(name))); }
std::string dotted(int a, int b, int c) {
    return std::to_string(a) + "." + std::to_string(b) + "." + std::to_string(c);
}

Section eglSection(const gl::Probe& probe) {
    Section s{"egl", {}};
    // Client extensions name the platforms this libEGL offers (EGL_MESA_platform_surfaceless, ...).
    s.add("client extensions", orNone(eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS)));
    if (probe.attempts.empty()) s.add("tried", "nothing (EGL reported no display to try)");
    for (std::size_t i = 0; i < probe.attempts.size(); ++i) s.add("tried " + std::to_string(i + 1), probe.attempts[i]);
    return s;
}

Section glSection(DoctorReport& report) {
    Section s{"gl", {}};
    try {
        gl::EglPlatform platform;
        platform.makeCurrent();
        EGLDisplay display = eglGetCurrentDisplay();
        s.add("EGL_VERSION", orNone(eglQueryString(display, EGL_VERSION)));
        s.add("EGL_VENDOR", orNone(eglQueryString(display, EGL_VENDOR)));
        s.add("EGL_CLIENT_APIS", orNone(eglQueryString(display, EGL_CLIENT_APIS)));
        s.add("GL_VENDOR", glString(GL_VENDOR));
        s.add("GL_RENDERER", glString(GL_RENDERER));
        s.add("GL_VERSION", glString(GL_VERSION));
        s.add("GL_SHADING_LANGUAGE_VERSION", glString(GL_SHADING_LANGUAGE_VERSION));
        GLint maxSize = 0, maxTexture = 0;
        glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &maxSize);
        glGetIntegerv(GL_MAX_TEXTURE_SIZE, &maxTexture);
        s.add("GL_MAX_RENDERBUFFER_SIZE", std::to_string(maxSize));
        s.add("GL_MAX_TEXTURE_SIZE", std::to_string(maxTexture));
        platform.release();
    } catch (const Error& e) {
        s.add("unavailable", e.what());
        report.problems.push_back({std::string("no OpenGL ES 3 context through EGL: ") + e.what(),
                                   "install Mesa's EGL and drivers (Debian: apt-get install libegl-mesa0 "
                                   "libgl1-mesa-dri); until then --backend soft renders the same pictures"});
    }
    return s;
}

Section backendSection(const gl::Probe& probe) {
    AutoChoice choice = explainAutoChoice(probe);
    Section s{"backend", {}};
    s.add("auto chooses", choice.backend);
    s.add("why", choice.why);
    s.add("soft", makeSoftRenderer()->description());
    return s;
}

Section cpuSection() {
    Section s{"cpu", {}};
    __builtin_cpu_init();
    auto feature = [&](const char* name, bool has) { s.add(name, has ? "yes" : "no"); };
    // __builtin_cpu_supports needs string literals, hence no loop.
    feature("sse2", __builtin_cpu_supports("sse2"));
    feature("sse4.1", __builtin_cpu_supports("sse4.1"));
    feature("avx2", __builtin_cpu_supports("avx2"));
    feature("fma", __builtin_cpu_supports("fma"));
    feature("avx512f", __builtin_cpu_supports("avx512f"));
    s.add("soft uses",
          std::string(soft::avx2Available() ? "avx2 + fma (vertex stage, setup, small-triangle rasterizer, sampler, "
                                              "fragment shader), sse2 for the rest"
                                            : "sse2 everywhere (no avx2 + fma on this cpu)") +
              (soft::avx512Available() ? "; avx-512 f/dq/bw/vl (fragment shader 4 quads wide, 8x2 spans, 4-quad "
                                         "sampler, covered-block depth test)"
                                       : ""));
    return s;
}

std::string freetypeVersion() {
    FT_Library library = nullptr;
    if (FT_Init_FreeType(&library) != 0) return "cannot initialise";
    FT_Int major = 0, minor = 0, patch = 0;
    FT_Library_Version(library, &major, &minor, &patch);
    FT_Done_FreeType(library);
    return dotted(major, minor, patch);
}

Section librarySection(DoctorReport& report) {
    Section s{"libraries", {}};
    s.add("phong", PHONG_VERSION);
    s.add("libpng", std::string(png_get_libpng_ver(nullptr)) + " (built against " + PNG_LIBPNG_VER_STRING + ")");
#ifdef LIBJPEG_TURBO_VERSION_NUMBER
    constexpr int jpeg = LIBJPEG_TURBO_VERSION_NUMBER; // MMMmmmppp
    s.add("libjpeg-turbo", dotted(jpeg / 1000000, jpeg / 1000 % 1000, jpeg % 1000) + " (libjpeg API " +
                               std::to_string(JPEG_LIB_VERSION) + ")");
#else
    s.add("libjpeg", "API " + std::to_string(JPEG_LIB_VERSION));
#endif
    s.add("libwebp", webpVersion());
    s.add("giflib",
          dotted(GIFLIB_MAJOR, GIFLIB_MINOR, GIFLIB_RELEASE) + " (built against; giflib has no run-time query)");
    s.add("OpenEXR", std::string(OPENEXR_VERSION_STRING) + " (built against)");
    s.add("FreeType", freetypeVersion());
    s.add("GLFW", glfwGetVersionString());
    s.add("Dear ImGui", ImGui::GetVersion());
    s.add("GLM",
          dotted(GLM_VERSION_MAJOR, GLM_VERSION_MINOR, GLM_VERSION_PATCH) + "." + std::to_string(GLM_VERSION_REVISION));
#if defined(__clang__)
    s.add("compiler", std::string("clang ") + __clang_version__);
#elif defined(__GNUC__)
    s.add("compiler", std::string("gcc ") + __VERSION__);
#endif
    bool font = std::filesystem::exists(kDefaultFont);
    s.add("label font", font ? kDefaultFont : std::string("missing: ") + kDefaultFont);
    if (!font)
        report.problems.push_back(
            {std::string("the label font ") + kDefaultFont + " is missing (phong compare's labels)",
             "Debian: apt-get install fonts-dejavu-core"});
    return s;
}

std::string& glfwMessage() {
    static std::string message;
    return message;
}

// Whether GLFW can open the display `phong view` would use (glfwInit connects to it).
Section displaySection(DoctorReport& report) {
    Section s{"display", {}};
    const char* x11 = std::getenv("DISPLAY");
    const char* wayland = std::getenv("WAYLAND_DISPLAY");
    s.add("DISPLAY", orNone(x11));
    s.add("WAYLAND_DISPLAY", orNone(wayland));
    glfwSetErrorCallback([](int, const char* description) { glfwMessage() = description ? description : "unknown"; });
    bool ok = glfwInit() == GLFW_TRUE;
    if (ok) glfwTerminate();
    glfwSetErrorCallback(nullptr);
    s.add("phong view", ok ? "can open a window" : "cannot open a window (" + glfwMessage() + ")");
    if (!ok) {
        std::string xvfb = findProgram("xvfb-run").empty() ? " (Debian: apt-get install xvfb xauth)" : "";
        report.problems.push_back({"no display for phong view: " + glfwMessage(),
                                   "set DISPLAY to a running X server, or run it under Xvfb: xvfb-run -a phong view" +
                                       xvfb + "; render, compare and turntable need no display"});
    }
    return s;
}

Section programSection(DoctorReport& report) {
    Section s{"programs", {}};
    std::string ffmpeg = findProgram("ffmpeg");
    s.add("ffmpeg", ffmpeg.empty() ? "not on PATH" : ffmpeg);
    if (ffmpeg.empty())
        report.problems.push_back({"ffmpeg is not on PATH (phong turntable -o out.mp4 needs it)",
                                   "Debian: apt-get install ffmpeg; out.gif and frame_%04d.png work without it"});
    std::string xvfb = findProgram("xvfb-run");
    s.add("xvfb-run", xvfb.empty() ? "not on PATH" : xvfb);
    return s;
}

} // namespace

DoctorReport examineMachine() {
    DoctorReport report;
    gl::Probe probe = gl::probe();
    report.sections.push_back(eglSection(probe));
    report.sections.push_back(glSection(report));
    report.sections.push_back(backendSection(probe));
    report.sections.push_back(cpuSection());
    report.sections.push_back(librarySection(report));
    report.sections.push_back(displaySection(report));
    report.sections.push_back(programSection(report));
    return report;
}

} // namespace phong::cli
