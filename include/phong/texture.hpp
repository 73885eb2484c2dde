// Texture: an RGBA8 colour map with the mip chain both back ends use (DESIGN.md §2).
#pragma once

#include <phong/image.hpp>

#include <memory>
#include <string>
#include <vector>

namespace phong {

enum class Wrap { Repeat, ClampToEdge };
enum class Filter { Trilinear, Bilinear, Nearest }; // Trilinear = LINEAR_MIPMAP_LINEAR, mag LINEAR

struct Texture {
    std::vector<Image> levels; // levels[0] is the base image; each next level halves (floor, min 1)
    Wrap wrap = Wrap::Repeat;
    Filter filter = Filter::Trilinear;
    std::string name; // where it came from, for messages

    int width() const { return levels.empty() ? 0 : levels[0].width; }
    int height() const { return levels.empty() ? 0 : levels[0].height; }

    // The mip chain of Mesa's glGenerateMipmap: each texel of level k+1 is a bilinear sample
    // of level k at that texel's centre, edges clamped, 8-bit weights and integer lerps.
    static Texture fromImage(Image base, std::string name = {});
};

// A 1x1 white texture: md = material diffuse factor when a mesh has no colour map.
std::shared_ptr<const Texture> whiteTexture();

} // namespace phong
