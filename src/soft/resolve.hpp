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
// The fragment stage is reused as it is, on layers of id buffers: in each 2×2 quad the
// triangles its 16 samples hold are taken in order of first appearance, and each goes to the
// first layer where none of the quad's pixels it holds a sample of is taken — so each (quad,
// triangle) pair is shaded exactly once, as in a GPU's quad. Layer 0 is shaded straight into
// the image, the others into one scratch image. A pixel whose 4 samples hold its layer-0
// triangle (or none) keeps that colour, which is exactly its resolve (4 · u/255 · ¼ rounds
// back to u); only the others ("edge pixels") are resolved from the samples' colours.
#pragma once

#include "soft/fragment_stage.hpp"
#include "soft/rasterizer_msaa.hpp"

#include <memory>
#include <vector>

namespace phong::soft {

// llvmpipe's resolve of one channel's 4 unorm8 samples.
std::uint8_t resolveSamples(const std::uint8_t v[kMsaaSamples]);
// The same for the 4 channels of 4 RGBA8 samples at once: the resolved RGBA8 pixel.
std::uint32_t resolvePixel(const std::uint8_t rgba[kMsaaSamples][4]);

// At most one layer per sample of a quad.
constexpr int kMaxLayers = 4 * kMsaaSamples;

// Per-thread scratch of the 4× tile pass.
class MsaaTile {
  public:
    MsaaTileBuffers samples;

    // Shades the tile's layers and resolves its edge pixels into `fb`; `scratch` (the size of
    // fb's image) receives the layers after the first.
    void shadeAndResolve(FragmentStage& fragments, const FrameShading& frame, std::span<const TileTriangle> triangles,
                         int tileX, int tileY, const Framebuffer& fb, Image& scratch);

  private:
    // A pixel whose samples need the resolve: where it is in the image (y · width + x, top row
    // first), each sample's layer (kNone: the background) and colour.
    struct EdgePixel {
        std::uint32_t pixel;
        std::uint8_t layer[kMsaaSamples];
        std::uint8_t rgba[kMsaaSamples][4];
    };
    static constexpr std::uint8_t kNone = 0xFF;

    void buildLayers();
    void buildQuad(int pair, int lx);
    void useLayers(int n, int pair);
    void capture(int layer, const Image& from);

    std::vector<std::unique_ptr<TileBuffers>> layers_; // id and rowCovered only
    int used_ = 0;                                     // layers holding a pixel in this tile
    std::uint8_t held_[kTileSize / 2] = {};            // per row pair: layers 0.. that hold it
    std::vector<EdgePixel> edges_;
    std::vector<std::uint16_t> byLayer_[kMaxLayers]; // the edge pixels a sample of layer k covers
    // This tile's origin and the image's size (for EdgePixel::pixel), and the background.
    int tileX_ = 0, tileY_ = 0, width_ = 0, height_ = 0;
    std::uint8_t background_[4] = {};
};

} // namespace phong::soft
