// The viewer's knobs, listed once for both panels: consumes a ViewerState; produces the
// controls that edit it — every parameter of the chapter's model (sd, ss, sa per light, md
// factor, ms, ma, me, sh), each light's type, position, direction, attenuation and cone,
// the shading mode and the back end. The desktop panel (Dear ImGui) draws this list; the web
// page builds its HTML inputs from the same list as JSON.
#pragma once

#include "viewer/viewer_state.hpp"

#include <string>
#include <vector>

namespace phong::viewer {

enum class ControlKind { Colour, Vector, Scalar, Choice };

struct Control {
    std::string id;      // stable key: "sh", "md", "light0.sd", "light1.position", "shading"
    std::string label;   // what the panel shows
    std::string group;   // "Material", "Light 0", "View"
    ControlKind kind = ControlKind::Scalar;
    float* value = nullptr;     // 3 floats (Colour, Vector) or 1 (Scalar); null for Choice
    int choice = 0;             // Choice: the current index
    std::vector<std::string> choices;
    float min = 0.0f, max = 1.0f; // slider range (colours may exceed 1 by typing, as lights can)
};

// The controls for `state` as it is now (the list changes when lights are added or removed).
// Pointers are valid until the scene's lights or objects change.
std::vector<Control> controls(ViewerState& state);

// Sets control `id` to `values` (Choice: values[0] is the index). Returns false for an
// unknown id. Values the model forbids (sh ≤ 0, a zero direction, negative colours) are
// clamped to the nearest allowed value rather than rejected, so a slider cannot break a frame.
bool setControl(ViewerState& state, const std::string& id, const float* values, int count);

// Adds a point light (up to the shader's limit) or removes the last light (one stays).
bool addLight(ViewerState& state);
bool removeLight(ViewerState& state);

// The list as JSON for the web page: [{"id","label","group","kind","value":[..],"choices",
// "min","max"}].
std::string controlsJson(ViewerState& state);

} // namespace phong::viewer
