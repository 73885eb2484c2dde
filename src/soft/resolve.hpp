// Multisample shading and resolve (issue 17), pass 2 of a 4× tile: consumes the per-sample
// triangle ids (rasterizer_msaa.hpp); produces the tile's resolved pixels in the framebuffer.
//
// As a GPU does without sample shading, each triangle is shaded once per pixel, at the pixel
// centre (phong.frag's varyings are not `centroid`), whichever of the pixel's samples it won;
// every sample it won takes that colour, stored as unorm8. The resolve is llvmpipe's
// glBlitFramebuffer: u_blitter's msaa_resolve shader fetches the 4 samples (unorm8 → float as
// u · float(1/255)), adds them in sample order to 0, multiplies by 1/4 and is written like any
// fragment (clamp, · 255, round to nearest even).
//
// The fragment stage is reused as it is: a pixel's distinct winners (in sample order) form up
// to 4 layers of id buffers, and each layer is shaded by FragmentStage::shadeTile — layer 0
// straight into the image, the rest into scratch images. A pixel whose 4 samples hold one
// triangle (or none) keeps layer 0's colour, which is exactly its resolve; only the others
// are resolved from the layers.
#pragma once

#include "soft/fragment_stage.hpp"
#include "soft/rasterizer_msaa.hpp"

#include <array>

namespace phong::soft {

// llvmpipe's resolve of one channel's 4 unorm8 samples.
std::uint8_t resolveSamples(const std::uint8_t v[kMsaaSamples]);

// Per-thread scratch of the 4× tile pass.
struct MsaaTile {
    MsaaTileBuffers samples;
    std::array<TileBuffers, kMsaaSamples> layers; // id and rowCovered only

    // Shades the tile's layers and resolves its edge pixels into `fb`; `scratch[k]` (the size of
    // fb's image) receives layer k + 1.
    void shadeAndResolve(FragmentStage& fragments, const FrameShading& frame, std::span<const TileTriangle> triangles,
                         int tileX, int tileY, const Framebuffer& fb, std::span<Image> scratch);

  private:
    // Fills the layers from the sample ids; `used[k]`: layer k holds a pixel. True when some
    // pixel's samples disagree (it needs the resolve).
    bool buildLayers(int w, int h, bool used[kMsaaSamples]);
    void resolvePixel(std::size_t at, int x, int y, const Framebuffer& fb, std::span<Image> scratch) const;
};

} // namespace phong::soft
