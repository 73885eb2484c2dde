// Framebuffer: the colour buffer the fragment stage writes and the Image render() returns.
//
// Consumes: shaded quads (float colours per pixel of a 2×2 quad, GL window coordinates,
//           y up) and the clear colour.
// Produces: the RGBA8 Image, row 0 = top: toUnorm8 (clamp, round to nearest even) of the
//           colour, alpha 255 on covered pixels, the background elsewhere — each pixel
//           written once, so the Image needs no clearing first. The flip from GL
//           window rows to image rows happens as each quad is stored (row H − 1 − y), which
//           is what the gl back end's flip after glReadPixels does, without a second pass.
#pragma once

#include "soft/simd.hpp"

#include <phong/image.hpp>

#include <glm/glm.hpp>

#include <cstdint>

namespace phong::soft {

struct Framebuffer {
    Image* image = nullptr;
    std::uint8_t background[4] = {0, 0, 0, 0};
};

Framebuffer makeFramebuffer(Image& image, glm::vec4 background);

// Fills the w × h pixels from (x, y) (GL window coordinates, clipped to the image) with the
// background: tiles nothing covers, and the row pairs of a tile that no triangle touches.
void fillBackground(const Framebuffer& fb, int x, int y, int w, int h);

struct QuadColour {
    simd::F4 r, g, b;
};

// Stores the lanes of `laneMask` (bit i = quad pixel i: (x,y), (x+1,y), (x,y+1), (x+1,y+1)).
void storeQuad(const Framebuffer& fb, int x, int y, unsigned laneMask, const QuadColour& c);
// Stores the background in the lanes of `laneMask` (the quad's pixels no triangle won).
void storeBackground(const Framebuffer& fb, int x, int y, unsigned laneMask);
// Stores the background in the `pixels` pixels from x of rows y and y + 1 (GL window rows; the
// second only inside the image), with ordinary stores: part of a row pair that triangles share.
void storeBackgroundRun(const Framebuffer& fb, int x, int y, int pixels);

} // namespace phong::soft
