// Built-in assets and mesh files: what `MESH` on the command line can name (DESIGN.md §3).
#pragma once

#include <phong/scene.hpp>

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace phong {

// The procedural brick colour map (red-brown bricks in running bond, grey mortar), RGBA8.
Image makeBrickImage(int size = 512);
std::shared_ptr<const Texture> brickTexture(); // built once, shared

// How lenient a loader is (README, "What phong loads"): what can be drawn is drawn, and what
// was skipped or replaced (a missing library, material or texture, a BOM, free-form
// statements…) is one warning line per kind; `strict` makes the first such warning the
// exit-3 inputError instead. Structural damage is an error either way.
struct LoadOptions {
    bool allowAnyPath = false;                         // glTF: read buffers and images outside the asset's folder too
    bool strict = false;                               // --strict: every warning is an error
    std::function<void(const std::string&)> onWarning; // each `FILE:LINE: warning: …` line; unset: stderr
    int threads = 0; // OBJ: threads that parse (0 = all cores); the result is the same for any count
};

// OBJ (+ MTL) → one Object per material used, world = identity. Every damaged line throws
// inputError("FILE", line, what) (exit 3); what can be skipped is a warning (LoadOptions). Textures named by map_Kd are
// read relative to the .mtl's folder.
std::vector<Object> loadObj(const std::string& path, const LoadOptions& options = {});

// The world-space bounding box of every object (each mesh's box through its world matrix).
Bounds bounds(const std::vector<Object>& objects);

// The first automatic framing of DESIGN.md §3 (the viewer's, and test scenes'): at = the box's
// centre, eye along (1,1,1) where the bounding sphere fills the narrower field of view.
Camera frameBounds(const Bounds& box, float fovyDegrees, float aspect);

// The camera options a user (or a file's camera) gave; framing derives the others.
struct CameraRequest {
    std::optional<glm::vec3> eye, at, up;
    std::optional<float> fovy, near, far;
    bool any() const { return eye || at || up || fovy || near || far; }
};

// Framing for a loaded mesh (framing.cpp, README "Framing"): what `given` lacks comes from the
// objects' vertices and what it has — at: the box's centre; up: +y; fovy: 60; eye: along
// (1,1,1) turned so that its +y is `up`, at the distance where the model fills most of the
// narrower side of the image; near/far: around the vertices' depths seen from the eye. Works
// in double precision, so that coordinates near float's limit frame without overflow.
Camera frameObjects(const std::vector<Object>& objects, const CameraRequest& given, float aspect);

// The default sun for a framed mesh: above and to the right of the eye, so that faces
// turned differently read apart (the chapter's sun shines from the eye of an auto-framed
// camera, which lights a box's three faces alike).
Light framedSun(const Camera& camera);

// What a mesh file brings: objects (world = their node matrices) and, for glTF, the
// KHR_lights_punctual lights its nodes place.
struct LoadedAsset {
    std::vector<Object> objects;
    std::vector<Light> lights;
    // glTF `cameras[i]` as placed by the first node that uses it (`--camera N`): eye, at, up,
    // fovy, near and (when the file gives zfar) far; nullopt when no node uses it, or it is
    // orthographic (not drawn: phong's camera is perspective).
    std::vector<std::optional<CameraRequest>> cameras;
};

// glTF 2.0 (.gltf with external or data: buffers and images, or .glb). Strict: every
// accessor is validated before it is read; errors are `FILE: /json/pointer: what` (exit 3).
LoadedAsset loadGltf(const std::string& path, const LoadOptions& options = {});

// `builtin:teapot|sphere|cube|plane` or a path to a mesh file → the objects to draw.
// Built-ins get their default material (the teapot: the brick texture).
LoadedAsset loadAsset(const std::string& spec, const LoadOptions& options = {});
std::vector<Object> loadMesh(const std::string& spec, const LoadOptions& options = {}); // loadAsset's objects

} // namespace phong
