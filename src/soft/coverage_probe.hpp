// Coverage probe, for tests: runs triangles through primitive assembly, clipping, setup and
// the rasterizer one at a time and counts how often each pixel is covered — the numbers the
// fill-rule and clipping tests reason about. Not part of render().
#pragma once

#include "soft/pipeline.hpp"

#include <phong/renderer.hpp>

#include <vector>

namespace phong::soft {

struct CoverageGrid {
    int width = 0, height = 0;
    std::vector<int> count; // count[y · width + x], GL window coordinates (y up)
    int at(int x, int y) const { return count[std::size_t(y * width + x)]; }
};

// Triangles given as clip-space positions (gl_Position), three per triangle.
CoverageGrid coverageOfClip(const std::vector<glm::vec4>& clip, int width, int height, Cull cull = Cull::None);

// Triangles given in window coordinates (x_w, y_w), three per triangle: gl_Position is
// chosen with w = 1 so that the viewport maps it back to the same place.
CoverageGrid coverageOfWindow(const std::vector<glm::vec2>& window, int width, int height, Cull cull = Cull::None);

} // namespace phong::soft
