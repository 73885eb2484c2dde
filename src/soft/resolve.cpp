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

// resolveSamples for the 4 channels at once: the same float operations, lane by lane.
std::uint32_t resolvePixel(const std::uint8_t rgba[kMsaaSamples][4]) {
    const __m128i zero = _mm_setzero_si128();
    __m128 sum = _mm_setzero_ps();
    for (int s = 0; s < kMsaaSamples; ++s) {
        std::int32_t packed;
        std::memcpy(&packed, rgba[s], 4);
        const __m128i u = _mm_unpacklo_epi16(_mm_unpacklo_epi8(_mm_cvtsi32_si128(packed), zero), zero);
        sum = _mm_add_ps(sum, _mm_mul_ps(_mm_cvtepi32_ps(u), _mm_set1_ps(float(1.0 / 255.0))));
    }
    __m128 average = _mm_mul_ps(sum, _mm_set1_ps(1.0f / float(kMsaaSamples)));
    average = _mm_min_ps(_mm_max_ps(average, _mm_setzero_ps()), _mm_set1_ps(1.0f));
    const __m128i v = _mm_cvtps_epi32(_mm_mul_ps(average, _mm_set1_ps(255.0f)));
    return std::uint32_t(_mm_cvtsi128_si32(_mm_packus_epi16(_mm_packs_epi32(v, zero), zero)));
}

namespace {

// Whether any sample's rasterizer marked row pair `pair` (a superset of where ids are set).
bool anySampleCovers(const MsaaTileBuffers& b, int pair) {
    for (const TileBuffers& s : b.sample)
        if (s.rowCovered[pair]) return true;
    return false;
}

} // namespace

// Layers 0..n−1 exist and hold row pair `pair`: a layer's ids are valid only in the row pairs
// it marks, and a pair is cleared when first marked (layers 0..held_[pair]−1 already are).
void MsaaTile::useLayers(int n, int pair) {
    if (n <= held_[pair]) return;
    while (int(layers_.size()) < n) {
        layers_.push_back(std::make_unique<TileBuffers>());
        std::fill(std::begin(layers_.back()->rowCovered), std::end(layers_.back()->rowCovered), std::uint8_t(0));
    }
    for (int k = held_[pair]; k < n; ++k) {
        TileBuffers& b = *layers_[std::size_t(k)];
        std::fill_n(&b.id[std::size_t(pair) * 2 * kTileSize], 2 * kTileSize, 0u);
        b.rowCovered[pair] = 1;
    }
    held_[pair] = std::uint8_t(n);
    used_ = std::max(used_, n);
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
        if (const std::uint32_t id = std::uint32_t(_mm_cvtsi128_si32(lanes[0]))) {
            useLayers(1, pair);
            for (int i = 0; i < 4; ++i) layers_[0]->id[at[i]] = id;
        }
        return;
    }
    alignas(16) std::uint32_t bySample[kMsaaSamples][4];
    for (int s = 0; s < kMsaaSamples; ++s) _mm_store_si128(reinterpret_cast<__m128i*>(bySample[s]), lanes[s]);
    // Bit i: pixel i's 4 samples hold one id.
    const __m128i same =
        _mm_and_si128(_mm_and_si128(_mm_cmpeq_epi32(lanes[1], lanes[0]), _mm_cmpeq_epi32(lanes[2], lanes[0])),
                      _mm_cmpeq_epi32(lanes[3], lanes[0]));
    const unsigned pure = unsigned(_mm_movemask_ps(_mm_castsi128_ps(same)));
    // The quad's triangles by first appearance (pixel by pixel, sample by sample), the pixels
    // each holds a sample of, and which one each sample holds.
    std::uint32_t triangle[kMaxLayers];
    unsigned holds[kMaxLayers];
    std::uint8_t which[4][kMsaaSamples];
    int n = 0;
    for (int i = 0; i < 4; ++i)
        for (int s = 0, distinct = (pure >> i) & 1 ? 1 : kMsaaSamples; s < distinct; ++s) {
            const std::uint32_t id = bySample[s][i];
            int r = 0;
            while (r < n && triangle[r] != id) ++r;
            if (r == n && id) triangle[n] = id, holds[n++] = 0;
            which[i][s] = id ? std::uint8_t(r) : kNone;
            if (id) holds[r] |= 1u << i;
        }
    // Each triangle goes to the first layer where none of its pixels is taken: it is shaded once,
    // in that layer, at every pixel it holds a sample of (the colour a (quad, triangle) pair
    // gets does not depend on the layer). A quad whose pixels each hold one triangle needs layer
    // 0 alone, and none of its pixels a resolve.
    std::uint8_t layerOf[kMaxLayers];
    unsigned taken[kMaxLayers] = {};
    int used = 0;
    for (int r = 0; r < n; ++r) {
        int k = 0;
        while (taken[k] & holds[r]) ++k;
        taken[k] |= holds[r];
        layerOf[r] = std::uint8_t(k);
        used = std::max(used, k + 1);
    }
    useLayers(used, pair);
    const std::uint32_t row =
        std::uint32_t(height_ - 1 - (tileY_ + ly)) * std::uint32_t(width_) + std::uint32_t(tileX_ + lx);
    const std::uint32_t pixelOf[4] = {row, row + 1, row - std::uint32_t(width_), row + 1 - std::uint32_t(width_)};
    for (int i = 0; i < 4; ++i) {
        EdgePixel e{pixelOf[i], {}, {}};
        if ((pure >> i) & 1) { // one triangle or none: layer 0's colour is the resolve
            const std::uint8_t w = which[i][0];
            if (w == kNone) continue;
            const std::uint8_t k = layerOf[w];
            layers_[k]->id[at[i]] = triangle[w];
            if (k == 0) continue;
            std::fill(std::begin(e.layer), std::end(e.layer), k);
            byLayer_[k].push_back(std::uint16_t(edges_.size()));
            edges_.push_back(e);
            continue;
        }
        unsigned layers = 0; // bit k: a sample is in layer k
        for (int s = 0; s < kMsaaSamples; ++s) {
            const std::uint8_t w = which[i][s];
            e.layer[s] = w == kNone ? kNone : layerOf[w];
            if (w == kNone) continue;
            layers |= 1u << e.layer[s];
            layers_[e.layer[s]]->id[at[i]] = triangle[w];
        }
        const std::uint16_t index = std::uint16_t(edges_.size());
        for (unsigned todo = layers; todo; todo &= todo - 1) byLayer_[__builtin_ctz(todo)].push_back(index);
        for (int s = 0; s < kMsaaSamples; ++s)
            if (e.layer[s] == kNone) std::memcpy(e.rgba[s], background_, 4);
        edges_.push_back(e);
    }
}

void MsaaTile::buildLayers() {
    for (int k = 0; k < used_; ++k)
        std::fill(std::begin(layers_[std::size_t(k)]->rowCovered), std::end(layers_[std::size_t(k)]->rowCovered),
                  std::uint8_t(0));
    for (int k = 0; k < used_; ++k) byLayer_[k].clear();
    std::fill(std::begin(held_), std::end(held_), std::uint8_t(0));
    used_ = 0;
    edges_.clear();
    edges_.reserve(kTileSize * kTileSize); // once: a tile has no more pixels
    for (int pair = 0; pair < kTileSize / 2; ++pair)
        if (anySampleCovers(samples, pair))
            for (int lx = 0; lx < kTileSize; lx += 2) buildQuad(pair, lx);
}

// Layer k's colour, from the image it was shaded into, at the samples it covers.
void MsaaTile::capture(int layer, const Image& from) {
    const std::uint8_t* pixels = from.pixels.data();
    for (std::uint16_t index : byLayer_[layer]) {
        EdgePixel& e = edges_[index];
        for (int s = 0; s < kMsaaSamples; ++s)
            if (e.layer[s] == layer) std::memcpy(e.rgba[s], pixels + std::size_t(e.pixel) * 4, 4);
    }
}

void MsaaTile::shadeAndResolve(FragmentStage& fragments, const FrameShading& frame,
                               std::span<const TileTriangle> triangles, int tileX, int tileY, const Framebuffer& fb,
                               Image& scratch) {
    Image& img = *fb.image;
    tileX_ = tileX, tileY_ = tileY, width_ = img.width, height_ = img.height;
    std::memcpy(background_, fb.background, 4);
    buildLayers();
    if (used_ == 0)
        return fillBackground(fb, tileX, tileY, std::min(kTileSize, img.width - tileX),
                              std::min(kTileSize, img.height - tileY));
    fragments.shadeTile(frame, triangles, *layers_[0], tileX, tileY, fb);
    if (edges_.empty()) return;
    capture(0, img);
    const Framebuffer layerFb{&scratch, {}, true};
    for (int k = 1; k < used_; ++k) {
        fragments.shadeTile(frame, triangles, *layers_[std::size_t(k)], tileX, tileY, layerFb, true);
        capture(k, scratch);
    }
    for (const EdgePixel& e : edges_) {
        const std::uint32_t rgba = resolvePixel(e.rgba);
        std::memcpy(img.pixels.data() + std::size_t(e.pixel) * 4, &rgba, 4);
    }
}

} // namespace phong::soft
