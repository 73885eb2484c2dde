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
// In each 2×2 quad the distinct triangles its 16 samples hold make one (quad, triangle) pair
// each — shaded once, as in a GPU's quad, by the fragment stage's list (shadeQuadList) into a
// colour per pair and pixel. The resolve then gives each sample the colour of its pair (or the
// background) and averages them. A quad whose 16 samples hold one triangle takes its colours
// as they are, which is exactly their resolve (4 · u/255 · ¼ rounds back to u for every u).
#pragma once

#include "soft/fragment_stage.hpp"
#include "soft/rasterizer_msaa.hpp"

#include <emmintrin.h>
#include <vector>

namespace phong::soft {

// llvmpipe's resolve of one channel's 4 unorm8 samples.
std::uint8_t resolveSamples(const std::uint8_t v[kMsaaSamples]);
// The same for the 4 channels of a quad's 4 pixels at once: bySample[s] holds sample s of each
// pixel (RGBA8, a 32-bit lane per pixel); the result, the resolved pixels in the same lanes.
__m128i resolveQuad(const __m128i bySample[kMsaaSamples]);

// Per-thread scratch of the 4× tile pass.
class MsaaTile {
  public:
    MsaaTileBuffers samples;

    // Shades the tile's (quad, triangle) pairs and resolves its pixels into `fb`.
    void shadeAndResolve(FragmentStage& fragments, const FrameShading& frame, std::span<const TileTriangle> triangles,
                         int tileX, int tileY, const Framebuffer& fb);

  private:
    // A quad some sample of which is covered: tile-local position, its pairs' range in pairs_,
    // and whether one triangle holds all 16 samples.
    struct Quad {
        std::uint8_t lx, ly;
        bool whole;
        std::uint8_t count;
        std::uint32_t first;
    };

    void listQuad(int lx, int ly, const Framebuffer& fb);
    void resolve(const Quad& q, const Framebuffer& fb) const;

    std::vector<Quad> quads_;
    std::vector<FragmentStage::MsaaQuad> pairs_;
    std::vector<std::uint32_t> colours_; // pair j's pixel i: colours_[4j + i]
    int tileX_ = 0, tileY_ = 0;
};

} // namespace phong::soft
