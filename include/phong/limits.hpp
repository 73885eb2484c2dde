// Limits: how much a hostile file or option may make phong read, allocate or draw. Each is
// checked where the size is read, before anything that big is allocated, and a hit is a
// one-line error naming the limit and its value: exit 3 for a file, 2 for an option
// (docs/robustness.md lists every limit and the command that checks it).
//
// Limits kept beside the code they guard: --size sides (cli/parse.hpp kMaxImageSide, 16384),
// texture sides and texels (image/png.hpp kMaxTextureSide 16384, kMaxTexturePixels 64 Mi),
// JSON nesting (scene/json_value.hpp kMaxDepth 128), lights (shading/light_block.hpp
// kMaxLights 8), built-in tessellation levels (scene/mesh_loader.cpp).
#pragma once

#include <phong/error.hpp>

#include <cstddef>
#include <cstdint>
#include <string>

namespace phong {

// Any file phong reads whole: OBJ, MTL, glTF (.gltf/.glb and its .bin buffers), scene JSON.
inline constexpr std::uint64_t kMaxFileBytes = std::uint64_t(1) << 30; // 1 GiB
// width·height·(4 bytes RGBA8 + 4 bytes depth): what the gl back end allocates for one frame.
inline constexpr std::uint64_t kMaxFramebufferBytes = std::uint64_t(1) << 30; // 1 GiB
inline constexpr std::uint64_t kFramebufferBytesPerPixel = 8;
// Triangles one scene may draw (every object counted, instances included), and the indices
// and vertices one mesh may hold: 32 Mi triangles are ~1 GiB of indices + positions.
inline constexpr std::size_t kMaxTriangles = std::size_t(1) << 25;
inline constexpr std::size_t kMaxIndices = 3 * kMaxTriangles;
inline constexpr std::size_t kMaxVertices = kMaxIndices;

// The framebuffer of a width×height frame (≥ 1×1), checked without overflow; `what` names the option
// or file in the message (usageError, exit 2).
inline void checkFramebufferSize(const std::string& what, long long width, long long height) {
    if (width < 1 || height < 1) return; // each back end refuses an empty frame in its own words
    // Each side is checked first so that the product cannot overflow 64 bits.
    const long long side = 1LL << 20;
    if (width > side || height > side ||
        std::uint64_t(width) * std::uint64_t(height) * kFramebufferBytesPerPixel > kMaxFramebufferBytes)
        throw usageError(what + ": " + std::to_string(width) + "x" + std::to_string(height) +
                         " needs more than the framebuffer limit of " + std::to_string(kMaxFramebufferBytes) +
                         " bytes (kMaxFramebufferBytes: RGBA8 + depth, 8 bytes per pixel)");
}

// The triangles a scene draws, checked against kMaxTriangles (usageError: a file over the
// limit is refused by its loader first, with exit 3; built-ins and library callers get here).
template <class Objects> void checkTriangleCount(const Objects& objects) {
    std::size_t triangles = 0;
    for (const auto& object : objects) {
        if (!object.mesh) continue;
        triangles += object.mesh->indices.size() / 3;
        if (triangles > kMaxTriangles)
            throw usageError("the scene draws more than the limit of " + std::to_string(kMaxTriangles) +
                             " triangles (kMaxTriangles)");
    }
}

} // namespace phong
