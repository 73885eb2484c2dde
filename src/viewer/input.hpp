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

// Installs the callbacks; `state` must outlive the window. Install before Dear ImGui's
// backend, which chains to callbacks it finds installed.
void installInput(GLFWwindow* window, ViewerState* state, InputFilter filter = {});

} // namespace phong::viewer
