// Per-object rules both back ends share, so that they cannot drift apart: consumes an
// Object's material and mesh and the frame's RenderOptions; produces whether the object is
// lit two-sided, which faces it culls, and whether its vertex colours multiply md.
#pragma once

#include <phong/error.hpp>
#include <phong/renderer.hpp>
#include <phong/scene.hpp>

#include <string>

namespace phong::shading {

// --two-sided lights every object two-sided; glTF doubleSided lights its own material so.
inline bool litTwoSided(const Material& m, const RenderOptions& o) { return o.twoSided || m.doubleSided; }

// glTF 2.0 (material.doubleSided): "When this value is true, back-face culling is disabled".
// phong disables --cull front too for such a material: both faces are meant to be seen.
inline Cull cullFor(const Material& m, const RenderOptions& o) { return m.doubleSided ? Cull::None : o.cull; }

// Whether the mesh has vertex colours (md's third factor). Some, but not one per position, is
// the caller's bug: a backendError naming the back end (`who`: "gl" or "soft") and the mesh.
inline bool hasVertexColours(const Mesh& mesh, const char* who) {
    if (!mesh.hasColours()) return false;
    if (mesh.colours.size() != mesh.positions.size())
        throw backendError(std::string(who) + ": mesh '" + mesh.name + "': " + std::to_string(mesh.colours.size()) +
                           " colours for " + std::to_string(mesh.positions.size()) + " positions");
    return true;
}

} // namespace phong::shading
