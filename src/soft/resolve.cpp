// Multisample shading by layers, and llvmpipe's resolve (see resolve.hpp).
#include "soft/resolve.hpp"

#include <algorithm>
#include <cstring>
#include <emmintrin.h>

namespace phong::soft {

std::uint8_t resolveSamples(const std::uint8_t v[kMsaaSamples]) {
    const float toFloat = float(1.0 / 255.0); // lp_build_unsigned_norm_to_float's scale, a float constant
    float sum = 0.0f;
    for (int s = 0; s < kMsaaSamples; ++s) sum += float(v[s]) * toFloat;
    const float average = sum * (1.0f / float(kMsaaSamples));
    return std::uint8_t(_mm_cvtss_si32(_mm_set_ss(std::clamp(average, 0.0f, 1.0f) * 255.0f)));
}

namespace {

// Whether any sample's rasterizer marked row pair `pair` (a superset of where ids are set).
bool anySampleCovers(const MsaaTileBuffers& b, int pair) {
    for (const TileBuffers& s : b.sample)
        if (s.rowCovered[pair]) return true;
    return false;
}

// The pixel (x, y) (GL window coordinates) of an image, top row first.
const std::uint8_t* pixel(const Image& img, int x, int y) { return img.at(x, img.height - 1 - y); }

} // namespace

// A layer's ids are valid only in the row pairs it marks: a pair is cleared when first marked.
void MsaaTile::setLayer(int layer, int pair, std::size_t at, std::uint32_t id) {
    while (int(layers_.size()) <= layer) {
        layers_.push_back(std::make_unique<TileBuffers>());
        std::fill(std::begin(layers_.back()->rowCovered), std::end(layers_.back()->rowCovered), std::uint8_t(0));
    }
    TileBuffers& b = *layers_[std::size_t(layer)];
    if (!b.rowCovered[pair]) {
        std::fill_n(&b.id[std::size_t(pair) * 2 * kTileSize], 2 * kTileSize, 0u);
        b.rowCovered[pair] = 1;
    }
    b.id[at] = id;
    used_ = std::max(used_, layer + 1);
}

// The 4 sample ids of each pixel of the quad at (lx, ly), pixel i in the fragment stage's
// lane order, as one vector per sample; true when all 16 are the same id.
bool quadIds(const MsaaTileBuffers& b, int lx, int ly, __m128i ids[kMsaaSamples]) {
    const std::size_t at = std::size_t(ly * kTileSize + lx);
    __m128i same = _mm_set1_epi32(-1);
    for (int s = 0; s < kMsaaSamples; ++s) {
        const __m128i row0 = _mm_loadl_epi64(reinterpret_cast<const __m128i*>(&b.sample[s].id[at]));
        const __m128i row1 = _mm_loadl_epi64(reinterpret_cast<const __m128i*>(&b.sample[s].id[at + kTileSize]));
        ids[s] = _mm_unpacklo_epi64(row0, row1);
        same = _mm_and_si128(same, _mm_cmpeq_epi32(ids[s], _mm_shuffle_epi32(ids[0], 0)));
    }
    return _mm_movemask_epi8(same) == 0xFFFF;
}

// The quad at (lx, 2·pair): its pixels in the fragment stage's lane order, 4 samples each.
void MsaaTile::buildQuad(int pair, int lx) {
    const int ly = 2 * pair;
    const std::size_t at[4] = {std::size_t(ly * kTileSize + lx), std::size_t(ly * kTileSize + lx + 1),
                               std::size_t((ly + 1) * kTileSize + lx), std::size_t((ly + 1) * kTileSize + lx + 1)};
    __m128i lanes[kMsaaSamples];
    if (quadIds(samples, lx, ly, lanes)) { // inside one triangle, or background: layer 0 is the resolve
        if (const std::uint32_t id = std::uint32_t(_mm_cvtsi128_si32(lanes[0])))
            for (int i = 0; i < 4; ++i) setLayer(0, pair, at[i], id);
        return;
    }
    alignas(16) std::uint32_t bySample[kMsaaSamples][4];
    for (int s = 0; s < kMsaaSamples; ++s) _mm_store_si128(reinterpret_cast<__m128i*>(bySample[s]), lanes[s]);
    std::uint32_t rank[kMaxLayers];
    int n = 0;
    for (int i = 0; i < 4; ++i)
        for (int s = 0; s < kMsaaSamples; ++s)
            if (const std::uint32_t id = bySample[s][i]; id && std::find(rank, rank + n, id) == rank + n)
                rank[n++] = id;
    for (int i = 0; i < 4; ++i) {
        EdgePixel e{std::uint16_t(at[i]), 0, {}, {}};
        bool resolved = true; // all 4 samples hold the triangle layer 0 shows there (rank 0), or none
        for (int s = 0; s < kMsaaSamples; ++s) {
            const std::uint32_t id = bySample[s][i];
            const int r = id ? int(std::find(rank, rank + n, id) - rank) : -1;
            e.layer[s] = r < 0 ? kNone : std::uint8_t(r);
            if (r >= 0 && !(e.layers & (1u << r))) setLayer(r, pair, at[i], id);
            if (r >= 0) e.layers |= std::uint16_t(1u << r);
            resolved &= id == bySample[0][i] && (id == 0 || r == 0);
        }
        if (!resolved) edges_.push_back(e);
    }
}

void MsaaTile::buildLayers() {
    for (int k = 0; k < used_; ++k)
        std::fill(std::begin(layers_[std::size_t(k)]->rowCovered), std::end(layers_[std::size_t(k)]->rowCovered),
                  std::uint8_t(0));
    used_ = 0;
    edges_.clear();
    for (int pair = 0; pair < kTileSize / 2; ++pair)
        if (anySampleCovers(samples, pair))
            for (int lx = 0; lx < kTileSize; lx += 2) buildQuad(pair, lx);
}

void MsaaTile::capture(int layer, const Image& from, int tileX, int tileY) {
    for (EdgePixel& e : edges_) {
        if (!(e.layers & (1u << layer))) continue;
        for (int s = 0; s < kMsaaSamples; ++s)
            if (e.layer[s] == layer)
                std::memcpy(e.rgba[s], pixel(from, tileX + e.at % kTileSize, tileY + e.at / kTileSize), 4);
    }
}

void MsaaTile::shadeAndResolve(FragmentStage& fragments, const FrameShading& frame,
                               std::span<const TileTriangle> triangles, int tileX, int tileY, const Framebuffer& fb,
                               Image& scratch) {
    buildLayers();
    if (used_ == 0) {
        const Image& img = *fb.image;
        return fillBackground(fb, tileX, tileY, std::min(kTileSize, img.width - tileX),
                              std::min(kTileSize, img.height - tileY));
    }
    fragments.shadeTile(frame, triangles, *layers_[0], tileX, tileY, fb);
    if (edges_.empty()) return;
    capture(0, *fb.image, tileX, tileY);
    const Framebuffer layerFb{&scratch, {}};
    for (int k = 1; k < used_; ++k) {
        fragments.shadeTile(frame, triangles, *layers_[std::size_t(k)], tileX, tileY, layerFb);
        capture(k, scratch, tileX, tileY);
    }
    Image& img = *fb.image;
    for (EdgePixel& e : edges_) {
        std::uint8_t* out = img.at(tileX + e.at % kTileSize, img.height - 1 - (tileY + e.at / kTileSize));
        for (int c = 0; c < 4; ++c) {
            std::uint8_t v[kMsaaSamples];
            for (int s = 0; s < kMsaaSamples; ++s) v[s] = e.layer[s] == kNone ? fb.background[c] : e.rgba[s][c];
            out[c] = resolveSamples(v);
        }
    }
}

} // namespace phong::soft
