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

// The bounding box of every object's mesh (object space: world matrices are identity here).
Bounds bounds(const std::vector<Object>& objects);

// The automatic framing of DESIGN.md §3 for a loaded mesh: at = the box's centre, eye along
// (1,1,1) from it where the bounding sphere fills the narrower field of view, near/far
// around the sphere.
Camera frameBounds(const Bounds& box, float fovyDegrees, float aspect);

// `builtin:teapot|sphere|cube|plane` or a path to a mesh file → the objects to draw.
// Built-ins get their default material (the teapot: the brick texture).
std::vector<Object> loadMesh(const std::string& spec);

} // namespace phong
