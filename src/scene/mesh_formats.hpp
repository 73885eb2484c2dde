// The scanned- and printed-mesh formats: PLY and STL → Objects (world = identity, the default
// material). Same strictness and limits as the OBJ reader (kMaxFileBytes, kMaxVertices,
// kMaxTriangles; damage is `FILE:LINE: what` or `FILE: what`, exit 3; what is skipped is a
// LoadWarnings line).
#pragma once

#include "scene/assets.hpp"

#include <string>
#include <vector>

namespace phong {

// PLY 1.0, ascii, binary_little_endian or binary_big_endian: element vertex (x y z, optional
// nx ny nz, u v | s t | texture_u texture_v, red green blue), element face (a list of vertex
// indices, polygons triangulated as OBJ's are); other elements and properties are skipped.
std::vector<Object> loadPly(const std::string& path, const LoadOptions& options = {});

// STL, binary (80-byte header, count, 50 bytes a triangle) or ASCII (solid … endsolid).
// Flat normals from each triangle's corners (STL's stored normals are often zero or stale).
std::vector<Object> loadStl(const std::string& path, const LoadOptions& options = {});

} // namespace phong
