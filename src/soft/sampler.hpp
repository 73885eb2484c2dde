// Sampler: texture lookups for one 2×2 fragment quad, as Mesa's llvmpipe performs them —
// one LOD per quad from the quad's coordinate differences, RGBA8 filtering with 8-bit
// weights and integer lerps (so that soft and gl agree exactly, DESIGN.md §2).
//
// Consumes: a Texture (its mip chain) and the texture coordinates of the quad's 4 pixels.
// Produces: 4 RGBA colours in [0, 1] (unorm8 values / 255).
#pragma once

#include <phong/texture.hpp>

namespace phong::soft {

// Pixel order inside a quad: 0 = (x, y), 1 = (x+1, y), 2 = (x, y+1), 3 = (x+1, y+1), in GL
// window coordinates (y up), x and y even. ds/dx = s[1] − s[0], ds/dy = s[2] − s[0].
struct QuadCoords {
    float s[4];
    float t[4];
};

struct QuadColours {
    float r[4], g[4], b[4], a[4];
};

// Samples with the texture's own filter and wrap (Texture::filter, Texture::wrap).
QuadColours sampleQuad(const Texture& texture, const QuadCoords& coords);

} // namespace phong::soft
