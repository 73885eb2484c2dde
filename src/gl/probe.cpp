// probe(): consumes the machine's EGL; produces what the gl back end could use — whether a
// context can be made, its GL_RENDERER and GL_VERSION, whether that is a hardware GPU, and
// every display tried. Never throws: a failure is an answer here.
#include "gl/probe.hpp"

#include "gl/egl_platform.hpp"

#include <phong/error.hpp>

#include <GLES3/gl3.h>

#include <algorithm>
#include <cctype>

namespace phong::gl {

namespace {

std::string lower(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    return s;
}

// Mesa's and Google's CPU rasterizers name themselves in GL_RENDERER.
bool isSoftwareRenderer(const std::string& renderer) {
    std::string r = lower(renderer);
    for (const char* name : {"llvmpipe", "softpipe", "swiftshader", "swrast"})
        if (r.find(name) != std::string::npos) return true;
    return false;
}

std::string glString(GLenum name) {
    const GLubyte* s = glGetString(name);
    return s ? reinterpret_cast<const char*>(s) : "";
}

} // namespace

Probe probe() {
    Probe result;
    try {
        EglPlatform platform;
        result.attempts = platform.attempts();
        platform.makeCurrent();
        result.renderer = glString(GL_RENDERER) + ", " + glString(GL_VERSION);
        result.available = true;
        result.hardware = !isSoftwareRenderer(glString(GL_RENDERER));
    } catch (const EglUnavailable& e) {
        result.attempts = e.attempts();
    } catch (const Error& e) {
        result.attempts.push_back(e.what());
    }
    return result;
}

} // namespace phong::gl
