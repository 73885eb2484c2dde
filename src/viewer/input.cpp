// The viewer's input (see input.hpp): GLFW callbacks turned into orbit.hpp's camera moves.
#include "viewer/input.hpp"

#include "viewer/orbit.hpp"

#include <GLFW/glfw3.h>
#include <algorithm>

namespace phong::viewer {
namespace {

enum class Drag { None, Orbit, Pan };

struct Input {
    ViewerState* state = nullptr;
    InputFilter filter;
    Drag drag = Drag::None;
    glm::vec2 last{0.0f}; // the pointer at the previous event, normalized
};

Input& input() {
    static Input instance; // one window per process, on the desktop and on the page
    return instance;
}

// Window pixels → [-1, 1]², y up, as orbit.hpp wants.
glm::vec2 normalized(GLFWwindow* window, double x, double y) {
    int w = 1, h = 1;
    glfwGetWindowSize(window, &w, &h);
    return {float(2.0 * x / (w > 0 ? w : 1) - 1.0), float(1.0 - 2.0 * y / (h > 0 ? h : 1))};
}

bool panelHasMouse() { return input().filter.panelWantsMouse && input().filter.panelWantsMouse(); }
bool panelHasKeyboard() { return input().filter.panelWantsKeyboard && input().filter.panelWantsKeyboard(); }

void onButton(GLFWwindow* window, int button, int action, int) {
    Input& in = input();
    if (action == GLFW_RELEASE) {
        in.drag = Drag::None;
        return;
    }
    if (panelHasMouse()) return;
    double x = 0, y = 0;
    glfwGetCursorPos(window, &x, &y);
    in.last = normalized(window, x, y);
    in.drag = button == GLFW_MOUSE_BUTTON_LEFT ? Drag::Orbit : Drag::Pan;
}

void onCursor(GLFWwindow* window, double x, double y) {
    Input& in = input();
    if (in.drag == Drag::None) return;
    glm::vec2 p = normalized(window, x, y);
    Camera& camera = in.state->scene.camera;
    if (in.drag == Drag::Orbit) arcball(camera, in.last, p);
    else pan(camera, in.last, p, float(in.state->options.width) / float(in.state->options.height));
    in.last = p;
}

#ifndef __EMSCRIPTEN__ // the page takes the wheel itself (web/main.cpp)
void onScroll(GLFWwindow*, double, double dy) {
    if (!panelHasMouse()) dolly(input().state->scene.camera, float(dy));
}
#endif

void onKey(GLFWwindow*, int key, int, int action, int) {
    if (action != GLFW_PRESS || panelHasKeyboard()) return;
    ViewerState& s = *input().state;
    if (key >= GLFW_KEY_1 && key <= GLFW_KEY_4) s.options.shading = Shading(key - GLFW_KEY_1);
    if (key == GLFW_KEY_P) s.screenshotRequested = true;
    if (key == GLFW_KEY_SPACE) s.spin = !s.spin;
}

} // namespace

float wheelSteps(double deltaY, int deltaMode) {
    constexpr double kPerNotch[] = {100.0, 3.0, 1.0}; // DOM_DELTA_PIXEL, _LINE, _PAGE
    double notches = -deltaY / kPerNotch[std::clamp(deltaMode, 0, 2)];
    return float(std::clamp(notches, -5.0, 5.0));
}

void installInput(GLFWwindow* window, ViewerState* state, InputFilter filter) {
    input() = Input{state, filter, Drag::None, glm::vec2(0.0f)};
    glfwSetMouseButtonCallback(window, onButton);
    glfwSetCursorPosCallback(window, onCursor);
#ifndef __EMSCRIPTEN__ // web/main.cpp listens to the DOM's wheel events, whose units it knows
    glfwSetScrollCallback(window, onScroll);
#endif
    glfwSetKeyCallback(window, onKey);
}

} // namespace phong::viewer
