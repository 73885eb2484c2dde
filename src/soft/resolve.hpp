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
// Most of a tile's quads hold one triangle (or none) at all 4 samples of each pixel: those go
// through the single-sample fragment stage as they are, from a merged id buffer (mergeSamples),
// spans and packed fragments included, straight into the image — exactly their resolve, since
// 4 · u/255 · ¼ rounds back to u for every u, and a triangle's colour at a pixel depends only on
// the pixel, its quad's place and the triangle. In the other quads ("mixed": silhouettes and
// shared edges) the distinct triangles their 16 samples hold make one (quad, triangle) pair
// each — shaded once, as in a GPU's quad, by the fragment stage's list (shadeQuadList) into a
// colour per pair and pixel; the resolve gives each sample the colour of its pair (or the
// background) and averages them.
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

// Pass 2's split of a 4× tile's first `h` rows by quads: the quads whose pixels' samples agree
// go into `merged`, a single-sample tile, as the id every sample of each pixel holds (0: none),
// the mixed quads as id 0; rowCovered where any id is not 0 or any quad is mixed (so that the
// single-sample pass stores their background with the rest of the row pair, cached, not
// streamed, before the resolve writes them); mixed[pair] (row pair), the mixed quads' columns
// (both of a quad's columns). Row pairs the rasterizer did not mark are not read, nor written but for
// rowCovered and mixed (0).
void mergeSamples(const MsaaTileBuffers& b, int h, TileBuffers& merged, std::uint64_t mixed[kTileSize / 2]);

// A mixed quad: tile-local position and its (quad, triangle) pairs' range in the tile's list.
struct MixedQuad {
    std::uint8_t lx, ly;
    std::uint16_t count;
    std::uint32_t first;
};

// The tile's mixed quads (mixed, from mergeSamples) in row order, and their pairs: the distinct
// triangles each quad's 16 samples hold, by first appearance (sample by sample, pixel by pixel).
void listMixedQuads(const MsaaTileBuffers& b, const std::uint64_t mixed[kTileSize / 2], int tileX, int tileY,
                    std::vector<MixedQuad>& quads, std::vector<FragmentStage::MsaaQuad>& pairs);
// Each sample of the mixed quads takes its pair's colour at its pixel (colours[4j + i]: pair j,
// pixel i) or the background, and the 4 average (resolveQuad), into `fb`.
void resolveMixedQuads(const MsaaTileBuffers& b, std::span<const MixedQuad> quads,
                       std::span<const FragmentStage::MsaaQuad> pairs, const std::uint32_t* colours, int tileX,
                       int tileY, const Framebuffer& fb);

namespace detail { // The same with AVX-512 (resolve_avx512.cpp): call only where avx512Available().
void mergeSamplesAvx512(const MsaaTileBuffers& b, int h, TileBuffers& merged, std::uint64_t mixed[kTileSize / 2]);
void listMixedQuadsAvx512(const MsaaTileBuffers& b, const std::uint64_t mixed[kTileSize / 2], int tileX, int tileY,
                          std::vector<MixedQuad>& quads, std::vector<FragmentStage::MsaaQuad>& pairs);
void resolveMixedQuadsAvx512(const MsaaTileBuffers& b, std::span<const MixedQuad> quads,
                             std::span<const FragmentStage::MsaaQuad> pairs, const std::uint32_t* colours, int tileX,
                             int tileY, const Framebuffer& fb);
// The quad's 4 pixels (lane i = pixel i) into the image, those inside it.
void storeQuadPixels(const Framebuffer& fb, int x, int y, __m128i pixels);
} // namespace detail

// Per-thread scratch of the 4× tile pass.
class MsaaTile {
  public:
    MsaaTileBuffers samples;

    // Shades the tile's pixels and resolves them into `fb`; returns the fragments shaded (a
    // pixel once per triangle its samples hold).
    std::uint32_t shadeAndResolve(FragmentStage& fragments, const FrameShading& frame,
                                  std::span<const TileTriangle> triangles, int tileX, int tileY, const Framebuffer& fb);

  private:
    TileBuffers merged_; // the quads whose samples agree (mergeSamples); depth unused
    std::uint64_t mixed_[kTileSize / 2];
    std::vector<MixedQuad> quads_;
    std::vector<FragmentStage::MsaaQuad> pairs_;
    std::vector<std::uint32_t> colours_; // pair j's pixel i: colours_[4j + i]
};

} // namespace phong::soft
