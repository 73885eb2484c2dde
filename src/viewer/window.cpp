// The desktop viewer's window and loop (see window.hpp): GLFW + OpenGL ES 3.0, the frame
// of frame.hpp, then the ImGui panel over it. Screenshots read the view before the panel
// is drawn, so they show what a `phong render` of the same scene shows.
#include "viewer/window.hpp"

#include "image/image_writer.hpp"
#include "image/png.hpp"
#include "viewer/frame.hpp"
#include "viewer/imgui_gles3.hpp"
#include "viewer/input.hpp"
#include "viewer/orbit.hpp"
#include "viewer/panel.hpp"

#include <phong/error.hpp>

#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <chrono>
#include <imgui.h>
#include <memory>

namespace phong::viewer {
namespace {

std::string& glfwMessage() {
    static std::string message;
    return message;
}

void onGlfwError(int, const char* description) { glfwMessage() = description ? description : "unknown"; }

// GLFW's native context API first (GLX under X11), then EGL, which some drivers need for ES.
GLFWwindow* openWindow(int width, int height) {
    glfwSetErrorCallback(onGlfwError);
    if (!glfwInit())
        throw backendError("view: no display to open a window on (" + glfwMessage() +
                           "); `phong render` draws the same scene to a PNG without one");
    glfwWindowHint(GLFW_CLIENT_API, GLFW_OPENGL_ES_API);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 0);
    glfwWindowHint(GLFW_SAMPLES, 0); // no multisampling: the pixels must match the back ends'
    for (int api : {GLFW_NATIVE_CONTEXT_API, GLFW_EGL_CONTEXT_API}) {
        glfwWindowHint(GLFW_CONTEXT_CREATION_API, api);
        if (GLFWwindow* window = glfwCreateWindow(width, height, "phong view", nullptr, nullptr)) return window;
    }
    std::string why = glfwMessage();
    glfwTerminate();
    throw backendError("view: no OpenGL ES 3.0 window (" + why + "); `phong render` draws without one");
}

bool imguiWantsMouse() { return ImGui::GetIO().WantCaptureMouse; }
bool imguiWantsKeyboard() { return ImGui::GetIO().WantCaptureKeyboard; }

// The window and ImGui's context, torn down in reverse order however the loop ends.
struct Platform {
    GLFWwindow* window;
    Platform(ViewerState& state, const WindowOptions& options) : window(openWindow(state.options.width, state.options.height)) {
        glfwMakeContextCurrent(window);
        glfwSwapInterval(options.frames > 0 ? 0 : 1); // tests need not wait for vertical blank
        installInput(window, &state, {imguiWantsMouse, imguiWantsKeyboard});
        IMGUI_CHECKVERSION();
        ImGui::CreateContext();
        ImGui::GetIO().IniFilename = nullptr; // no imgui.ini left in the user's folder
        ImGui_ImplGlfw_InitForOpenGL(window, true);
    }
    ~Platform() {
        ImGui_ImplGlfw_Shutdown();
        ImGui::DestroyContext();
        glfwDestroyWindow(window);
        glfwTerminate();
    }
    Platform(const Platform&) = delete;
    Platform& operator=(const Platform&) = delete;
};

// Everything that needs the context, destroyed before the window.
struct Session {
    FramePainter painter{[] { return makeSoftRenderer(); }};
    ImGuiGles3 imgui;
};

} // namespace

void runWindow(ViewerState state, const WindowOptions& options) {
    Platform platform(state, options);
    GLFWwindow* window = platform.window;
    Session session;
    int shots = 0;
    auto last = std::chrono::steady_clock::now();
    for (int frame = 1; !glfwWindowShouldClose(window); ++frame) {
        glfwPollEvents();
        auto now = std::chrono::steady_clock::now();
        float seconds = std::chrono::duration<float>(now - last).count();
        last = now;
        state.frameMs = state.frameMs * 0.9f + seconds * 100.0f; // ms, smoothed over ~10 frames
        if (state.spin) spin(state.scene.camera, seconds);
        int w = 0, h = 0;
        glfwGetFramebufferSize(window, &w, &h);
        if (w > 0 && h > 0) session.painter.paint(state, w, h);
        bool finalFrame = options.frames > 0 && frame >= options.frames;
        if (finalFrame && !options.screenshot.empty()) {
            constexpr ImageFormat kFormats[] = {ImageFormat::Png, ImageFormat::Jpeg};
            ImageFormat format = imageFormatFor("--screenshot", options.screenshot, kFormats);
            writeImage(session.painter.readWindow(w, h), options.screenshot, format, {});
        }
        if (state.screenshotRequested) {
            std::string path = options.screenshotPrefix + "-" + std::to_string(++shots) + ".png";
            writePng(session.painter.readWindow(w, h), path);
            state.status = "wrote " + path;
            state.screenshotRequested = false;
        }
        ImGui_ImplGlfw_NewFrame();
        ImGui::NewFrame();
        drawPanel(state, session.painter.description(state.backend));
        ImGui::Render();
        session.imgui.render(ImGui::GetDrawData());
        glfwSwapBuffers(window);
        if (finalFrame) break;
    }
}

} // namespace phong::viewer
