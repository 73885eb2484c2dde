// Loading what to draw: mesh files, scene files and the built-ins, as `phong render` reads them
// (DESIGN.md §3), plus the image files textures come from and PNGs go to.
#pragma once

#include <phong/image.hpp>
#include <phong/scene.hpp>

#include <string>

namespace phong {

// `builtin:NAME[:LEVEL]`, an .obj (+ .mtl), .gltf/.glb or scene .json file → the Scene that
// `phong render SPEC` draws with no other option: the built-ins with the chapter's camera and
// their default material (the teapot: the brick texture); a mesh file framed automatically for
// `aspect` (width / height) with the sun, or the glTF's own lights; a scene file as it says,
// framed likewise when it has no camera. Throws inputError (exit 3) for a bad file and
// usageError (exit 2) for a bad spec. allowAnyPath: glTF buffers and images may lie outside
// the asset's folder.
Scene loadScene(const std::string& spec, float aspect = 4.0f / 3.0f, bool allowAnyPath = false);

// A built-in by name ("teapot", "sphere", "cube", "plane"); level 0 = its default tessellation.
Scene builtinScene(const std::string& name, int level = 0);

// PNG or JPEG (picked by the file's signature) → RGBA8, top row first. Throws inputError.
Image readImage(const std::string& path);
// Writes a PNG atomically (temporary file + rename). Throws backendError (exit 4).
void writePng(const Image& image, const std::string& path);

} // namespace phong
