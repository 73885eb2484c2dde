// What the viewer shows and how, shared by the desktop window and the web page: consumes a
// Scene and RenderOptions (from the command line, or the built-in teapot) and the user's
// edits; produces the frame's Scene and RenderOptions for whichever back end is chosen.
#pragma once

#include <phong/renderer.hpp>
#include <phong/scene.hpp>

#include <string>

namespace phong::viewer {

enum class Backend { Gl, Soft };

struct ViewerState {
    Scene scene;
    RenderOptions options;
    Backend backend = Backend::Gl;
    bool softAvailable = true; // false in the browser, which gives a page no threads
    bool spin = false;
    int object = 0;            // the object whose material the panel edits
    float frameMs = 0.0f;      // the last frame's time, smoothed
    std::string status;        // one line for the panel: what was loaded, the last error
    bool screenshotRequested = false;

    Material& material() { return scene.objects.at(std::size_t(object)).material; }
};

// The chapter's scene: builtin:teapot, eye (30,30,30) → origin, fovy 60, one sun.
ViewerState chapterState(int width, int height);

// Replaces the scene's objects with those of `spec` (a path or builtin:NAME) and frames a
// loaded file as `phong render` does; keeps lights and options. Throws phong::Error.
void loadObjects(ViewerState& state, const std::string& spec);

} // namespace phong::viewer
