// The desktop viewer: consumes a ViewerState (the scene and options of `phong view`) and a
// display; produces a GLFW window with an OpenGL ES 3.0 context showing the scene, the ImGui
// panel, and PNG screenshots. Returns when the window closes or after `frames` frames.
#pragma once

#include "viewer/viewer_state.hpp"

#include <string>

namespace phong::viewer {

struct WindowOptions {
    int frames = 0;            // > 0: draw this many frames, then close (tests)
    std::string screenshot;    // with frames: write the last frame's view here
    std::string screenshotPrefix = "phong-view"; // P writes PREFIX-N.png in the working folder
};

// Throws backendError (exit 4) when there is no display or no OpenGL ES 3 context — the
// message suggests `phong render`, which needs neither — and phong::Error from back ends.
void runWindow(ViewerState state, const WindowOptions& options);

} // namespace phong::viewer
