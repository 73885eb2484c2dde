// Multisample shading by layers, and llvmpipe's resolve (see resolve.hpp).
#include "soft/resolve.hpp"

#include <emmintrin.h>

#include <algorithm>
#include <cstring>

namespace phong::soft {

std::uint8_t resolveSamples(const std::uint8_t v[kMsaaSamples]) {
    const float toFloat = float(1.0 / 255.0); // lp_build_unsigned_norm_to_float's scale, a float constant
    float sum = 0.0f;
    for (int s = 0; s < kMsaaSamples; ++s) sum += float(v[s]) * toFloat;
    const float average = sum * (1.0f / float(kMsaaSamples));
    return std::uint8_t(_mm_cvtss_si32(_mm_set_ss(std::clamp(average, 0.0f, 1.0f) * 255.0f)));
}

namespace {

// Splits the pixel's sample ids into layers; returns the number of distinct winners.
int layerIds(const MsaaTile& t, std::size_t at, std::uint32_t out[kMsaaSamples]) {
    int n = 0;
    for (int s = 0; s < kMsaaSamples; ++s) {
        const std::uint32_t id = t.samples.sample[s].id[at];
        if (id == 0 || std::find(out, out + n, id) != out + n) continue;
        out[n++] = id;
    }
    return n;
}

bool oneWinner(const MsaaTile& t, std::size_t at) {
    const std::uint32_t s0 = t.samples.sample[0].id[at];
    return s0 == t.samples.sample[1].id[at] && s0 == t.samples.sample[2].id[at] && s0 == t.samples.sample[3].id[at];
}

// The pixel (x, y) (GL window coordinates) of an image, top row first.
std::uint8_t* pixel(Image& img, int x, int y) { return img.at(x, img.height - 1 - y); }

// Whether any sample's rasterizer marked row pair `pair` (a superset of where ids are set).
bool anySampleCovers(const MsaaTile& t, int pair) {
    for (const TileBuffers& b : t.samples.sample)
        if (b.rowCovered[pair]) return true;
    return false;
}

} // namespace

// Layers: only row pairs some sample covers are written (the fragment stage reads a layer's
// ids only where its rowCovered is set), every column of them, zero past the image's edge.
bool MsaaTile::buildLayers(int w, int h, bool used[kMsaaSamples]) {
    bool anyEdge = false;
    for (TileBuffers& layer : layers) std::fill(std::begin(layer.rowCovered), std::end(layer.rowCovered), std::uint8_t(0));
    for (int pair = 0; pair < kTileSize / 2; ++pair) {
        if (!anySampleCovers(*this, pair)) continue;
        for (int ly = 2 * pair; ly < 2 * pair + 2; ++ly)
            for (int lx = 0; lx < kTileSize; ++lx) {
                const std::size_t at = std::size_t(ly * kTileSize + lx);
                std::uint32_t ids[kMsaaSamples] = {};
                const int n = lx < w && ly < h ? layerIds(*this, at, ids) : 0;
                for (int k = 0; k < kMsaaSamples; ++k) {
                    layers[std::size_t(k)].id[at] = ids[k];
                    if (k < n) layers[std::size_t(k)].rowCovered[pair] = 1, used[k] = true;
                }
                anyEdge |= n > 0 && !oneWinner(*this, at);
            }
    }
    return anyEdge;
}

void MsaaTile::shadeAndResolve(FragmentStage& fragments, const FrameShading& frame,
                               std::span<const TileTriangle> triangles, int tileX, int tileY, const Framebuffer& fb,
                               std::span<Image> scratch) {
    Image& img = *fb.image;
    const int w = std::min(kTileSize, img.width - tileX), h = std::min(kTileSize, img.height - tileY);
    bool used[kMsaaSamples] = {};
    const bool anyEdge = buildLayers(w, h, used);
    fragments.shadeTile(frame, triangles, layers[0], tileX, tileY, fb);
    if (!anyEdge) return;
    for (std::size_t k = 1; k < layers.size(); ++k)
        if (used[k]) fragments.shadeTile(frame, triangles, layers[k], tileX, tileY, Framebuffer{&scratch[k - 1], {}});
    for (int ly = 0; ly < h; ++ly) {
        if (!layers[0].rowCovered[ly >> 1]) continue;
        for (int lx = 0; lx < w; ++lx) {
            const std::size_t at = std::size_t(ly * kTileSize + lx);
            if (oneWinner(*this, at)) continue; // the same winner (or none) at every sample: layer 0 is the resolve
            resolvePixel(at, tileX + lx, tileY + ly, fb, scratch);
        }
    }
}

void MsaaTile::resolvePixel(std::size_t at, int x, int y, const Framebuffer& fb, std::span<Image> scratch) const {
    Image& img = *fb.image;
    std::uint8_t colours[kMsaaSamples][4];
    for (int s = 0; s < kMsaaSamples; ++s) {
        const std::uint32_t id = samples.sample[s].id[at];
        std::size_t k = 0;
        while (k < layers.size() && layers[k].id[at] != id) ++k;
        const std::uint8_t* c = id == 0 ? fb.background : k == 0 ? pixel(img, x, y) : pixel(scratch[k - 1], x, y);
        std::memcpy(colours[s], c, 4);
    }
    std::uint8_t* out = pixel(img, x, y);
    for (int c = 0; c < 4; ++c) {
        const std::uint8_t v[kMsaaSamples] = {colours[0][c], colours[1][c], colours[2][c], colours[3][c]};
        out[c] = resolveSamples(v);
    }
}

} // namespace phong::soft
