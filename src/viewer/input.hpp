// Mouse and keys of the viewer, on the desktop and in the browser alike (Emscripten's GLFW):
// consumes GLFW's pointer, scroll and key events; produces edits of the ViewerState — left
// drag orbits (arcball), right or middle drag pans, scroll dollies, keys 1-4 pick the shading
// mode (fragment, vertex, none, flat), P asks for a screenshot, space toggles --spin.
#pragma once

#include "viewer/viewer_state.hpp"

struct GLFWwindow;

namespace phong::viewer {

// Whether the panel is using the pointer or the keyboard now (events then go to it alone).
struct InputFilter {
    bool (*panelWantsMouse)() = nullptr;
    bool (*panelWantsKeyboard)() = nullptr;
};

// Scroll in desktop GLFW's unit, one wheel notch = ±1 (positive: wheel up, towards the
// scene), from a DOM wheel event — what the browser build gets, since Emscripten's GLFW hands
// its scroll callback the raw `deltaY` (±100 per notch in pixels, ±3 in lines, down positive).
// `deltaMode`: 0 pixels, 1 lines, 2 pages. A notch is 100 pixels, 3 lines or a page; one
// event moves at most 5 notches, so a fast flick cannot throw the camera past the scene.
float wheelSteps(double deltaY, int deltaMode);

// Installs the callbacks (the browser build takes the wheel itself, with wheelSteps); `state` must outlive the window.
// Install before Dear ImGui's backend, which chains to callbacks it finds installed.
void installInput(GLFWwindow* window, ViewerState* state, InputFilter filter = {});

} // namespace phong::viewer
