// The layout of makeTeapot()'s mesh, for the code and tests that need to find one patch in it.
#pragma once

#include "scene/teapot_patches.hpp"

#include <cstddef>

namespace phong {

inline constexpr int kTeapotPatchCount = teapot_data::kPatchCount;
inline constexpr int kTeapotDefaultLevel = 16;
inline constexpr int kTeapotMaxLevel = 256; // 32·256²·2 ≈ 4.2 M triangles: a sane ceiling

// Patch p owns vertices [p·n, (p+1)·n) with n = (level+1)²; within a patch, vertex
// (row, column) = (v step, u step) is at row·(level+1) + column.
inline constexpr std::size_t teapotVerticesPerPatch(int level) {
    return std::size_t(level + 1) * std::size_t(level + 1);
}
inline constexpr std::size_t teapotVertex(int level, int patch, int row, int column) {
    return std::size_t(patch) * teapotVerticesPerPatch(level) + std::size_t(row) * std::size_t(level + 1) +
           std::size_t(column);
}

} // namespace phong
