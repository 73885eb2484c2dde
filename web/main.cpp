// The viewer in the browser: consumes the page's canvas (WebGL 2 through Emscripten's GLFW)
// and calls from the page's HTML controls; produces the same frames as `phong view` — the
// gl back end drawing the scene with the same GLSL ES 3.00 shaders — with the same camera
// controls (web/../src/viewer/input.cpp). The page's panel is built from controls.hpp's list.
#include "viewer/controls.hpp"
#include "viewer/frame.hpp"
#include "viewer/input.hpp"
#include "viewer/orbit.hpp"

#include <phong/error.hpp>

#include <GLFW/glfw3.h>
#include <cstdio>
#include <cstring>
#include <emscripten.h>
#include <emscripten/html5.h>
#include <memory>

namespace {

using namespace phong;
using namespace phong::viewer;

struct Page {
    GLFWwindow* window = nullptr;
    ViewerState state;
    std::unique_ptr<FramePainter> painter;
    Image capture;
    std::string text; // the last string handed to the page
    double last = 0.0;
};

Page& page() {
    static Page instance;
    return instance;
}

const char* handOut(std::string text) {
    page().text = std::move(text);
    return page().text.c_str();
}

void drawFrame() {
    Page& p = page();
    double now = emscripten_get_now();
    float seconds = p.last > 0.0 ? float((now - p.last) / 1000.0) : 0.0f;
    p.last = now;
    if (p.state.spin) spin(p.state.scene.camera, seconds);
    int w = 0, h = 0;
    glfwGetFramebufferSize(p.window, &w, &h);
    double start = emscripten_get_now();
    try {
        if (w > 0 && h > 0) p.painter->paint(p.state, w, h);
    } catch (const Error& e) {
        p.state.status = e.what();
    }
    p.state.frameMs = p.state.frameMs * 0.9f + float(emscripten_get_now() - start) * 0.1f;
}

// The wheel, in the DOM's own units (GLFW's callback gets raw deltaY without its deltaMode):
// one notch dollies as far as one desktop notch does (input.hpp's wheelSteps). Returning
// true keeps the page from scrolling under the canvas.
EM_BOOL onWheel(int, const EmscriptenWheelEvent* event, void*) {
    dolly(page().state.scene.camera, wheelSteps(event->deltaY, int(event->deltaMode)));
    return EM_TRUE;
}

// `--size WxH` from the page's URL (?size=WxH), else the chapter's 800×600.
void parseSize(int argc, char** argv, int& w, int& h) {
    for (int i = 1; i + 1 < argc; ++i)
        if (std::strcmp(argv[i], "--size") == 0 && std::sscanf(argv[i + 1], "%dx%d", &w, &h) != 2) w = 800, h = 600;
    if (w < 1 || h < 1 || w > 4096 || h > 4096) w = 800, h = 600;
}

} // namespace

extern "C" {

// The controls as JSON (controls.hpp's controlsJson); valid until the next call.
EMSCRIPTEN_KEEPALIVE const char* phong_controls() { return handOut(controlsJson(page().state)); }

// Sets control `id` (x only for scalars and choices); 0 for an unknown id.
EMSCRIPTEN_KEEPALIVE int phong_set(const char* id, float x, float y, float z) {
    float v[3] = {x, y, z};
    return setControl(page().state, id, v, 3) ? 1 : 0;
}

EMSCRIPTEN_KEEPALIVE int phong_add_light() { return addLight(page().state) ? 1 : 0; }
EMSCRIPTEN_KEEPALIVE int phong_remove_light() { return removeLight(page().state) ? 1 : 0; }
EMSCRIPTEN_KEEPALIVE void phong_set_spin(int on) { page().state.spin = on != 0; }
EMSCRIPTEN_KEEPALIVE float phong_frame_ms() { return page().state.frameMs; }

// Loads a mesh the page wrote into MEMFS (or builtin:NAME) with the project's loaders;
// returns "" or the loader's one-line error.
EMSCRIPTEN_KEEPALIVE const char* phong_load(const char* spec) {
    try {
        loadObjects(page().state, spec);
        return handOut("");
    } catch (const Error& e) {
        return handOut(e.what());
    }
}

// Draws a frame now and returns the canvas's pixels, RGBA, top row first (tests, saving).
EMSCRIPTEN_KEEPALIVE const unsigned char* phong_capture() {
    Page& p = page();
    drawFrame();
    p.capture = p.painter->readWindow(p.state.options.width, p.state.options.height);
    return p.capture.pixels.data();
}
EMSCRIPTEN_KEEPALIVE int phong_capture_width() { return page().capture.width; }
EMSCRIPTEN_KEEPALIVE int phong_capture_height() { return page().capture.height; }

} // extern "C"

int main(int argc, char** argv) {
    int w = 800, h = 600;
    parseSize(argc, argv, w, h);
    if (!glfwInit()) return 4;
    glfwWindowHint(GLFW_CLIENT_API, GLFW_OPENGL_ES_API);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_SAMPLES, 0); // no antialiasing: the pixels must match the back ends'
    Page& p = page();
    p.window = glfwCreateWindow(w, h, "phong", nullptr, nullptr);
    if (!p.window) return 4;
    glfwMakeContextCurrent(p.window);
    p.state = chapterState(w, h);
    p.state.softAvailable = false;
    p.painter = std::make_unique<FramePainter>(nullptr); // no soft back end: no threads here
    installInput(p.window, &p.state);
    emscripten_set_wheel_callback("#canvas", nullptr, EM_TRUE, onWheel);
    EM_ASM({ if (Module.onPhongReady) Module.onPhongReady(); });
    emscripten_set_main_loop(drawFrame, 0, false);
    return 0;
}
