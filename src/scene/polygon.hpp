// Polygons → triangles, for the loaders. Consumes the corners of one planar polygon (OBJ `f`
// with more than three corners); produces triangles as corner numbers, wound like the polygon.
// Convex polygons become the fan (0, i, i+1) they always were; concave ones are ear-clipped
// in the polygon's plane, so that no triangle covers the notch.
#pragma once

#include <glm/glm.hpp>

#include <array>
#include <cstdint>
#include <vector>

namespace phong {

// Above this many corners a concave polygon is drawn as a fan (ear clipping is quadratic).
inline constexpr std::size_t kMaxEarClippedCorners = 256;

// Appends the triangles of the polygon `corners` to `out`; false when the polygon is concave
// and too large to clip (it is then a fan, and the caller warns).
bool triangulate(const std::vector<glm::vec3>& corners, std::vector<std::array<std::uint32_t, 3>>& out);

} // namespace phong
