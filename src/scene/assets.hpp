// Built-in assets and mesh files: what `MESH` on the command line can name (DESIGN.md §3).
#pragma once

#include <phong/scene.hpp>

#include <memory>
#include <string>
#include <vector>

namespace phong {

// The procedural brick colour map (red-brown bricks in running bond, grey mortar), RGBA8.
Image makeBrickImage(int size = 512);
std::shared_ptr<const Texture> brickTexture(); // built once, shared

// OBJ (+ MTL) → one Object per material used, world = identity. Strict: every malformed
// line throws inputError("FILE", line, what) (exit 3). Textures named by map_Kd are read
// relative to the .mtl's folder.
std::vector<Object> loadObj(const std::string& path);

// The world-space bounding box of every object (each mesh's box through its world matrix).
Bounds bounds(const std::vector<Object>& objects);

// The automatic framing of DESIGN.md §3 for a loaded mesh: at = the box's centre, eye along
// (1,1,1) from it where the bounding sphere fills the narrower field of view, near/far
// around the sphere.
Camera frameBounds(const Bounds& box, float fovyDegrees, float aspect);

struct LoadOptions {
    bool allowAnyPath = false; // glTF: read buffers and images outside the asset's folder too
};

// What a mesh file brings: objects (world = their node matrices) and, for glTF, the
// KHR_lights_punctual lights its nodes place.
struct LoadedAsset {
    std::vector<Object> objects;
    std::vector<Light> lights;
};

// glTF 2.0 (.gltf with external or data: buffers and images, or .glb). Strict: every
// accessor is validated before it is read; errors are `FILE: /json/pointer: what` (exit 3).
LoadedAsset loadGltf(const std::string& path, const LoadOptions& options = {});

// `builtin:teapot|sphere|cube|plane` or a path to a mesh file → the objects to draw.
// Built-ins get their default material (the teapot: the brick texture).
LoadedAsset loadAsset(const std::string& spec, const LoadOptions& options = {});
std::vector<Object> loadMesh(const std::string& spec, const LoadOptions& options = {}); // loadAsset's objects

} // namespace phong
