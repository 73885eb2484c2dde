// Multisample shading by (quad, triangle) pairs, and llvmpipe's resolve (see resolve.hpp).
#include "soft/resolve.hpp"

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

// resolveSamples for the 4 channels of 4 pixels: the same float operations, lane by lane, with
// a pixel's 4 channels in one vector.
__m128i resolveQuad(const __m128i bySample[kMsaaSamples]) {
    const __m128i zero = _mm_setzero_si128();
    const __m128 toFloat = _mm_set1_ps(float(1.0 / 255.0));
    __m128 sum[4] = {_mm_setzero_ps(), _mm_setzero_ps(), _mm_setzero_ps(), _mm_setzero_ps()};
    for (int s = 0; s < kMsaaSamples; ++s) {
        const __m128i lo = _mm_unpacklo_epi8(bySample[s], zero), hi = _mm_unpackhi_epi8(bySample[s], zero);
        const __m128i pixel[4] = {_mm_unpacklo_epi16(lo, zero), _mm_unpackhi_epi16(lo, zero),
                                  _mm_unpacklo_epi16(hi, zero), _mm_unpackhi_epi16(hi, zero)};
        for (int p = 0; p < 4; ++p) sum[p] = _mm_add_ps(sum[p], _mm_mul_ps(_mm_cvtepi32_ps(pixel[p]), toFloat));
    }
    __m128i v[4];
    for (int p = 0; p < 4; ++p) {
        __m128 average = _mm_mul_ps(sum[p], _mm_set1_ps(1.0f / float(kMsaaSamples)));
        average = _mm_min_ps(_mm_max_ps(average, _mm_setzero_ps()), _mm_set1_ps(1.0f));
        v[p] = _mm_cvtps_epi32(_mm_mul_ps(average, _mm_set1_ps(255.0f)));
    }
    return _mm_packus_epi16(_mm_packs_epi32(v[0], v[1]), _mm_packs_epi32(v[2], v[3]));
}

namespace {

// Whether any sample's rasterizer marked row pair `pair` (a superset of where ids are set).
bool anySampleCovers(const MsaaTileBuffers& b, int pair) {
    for (const TileBuffers& s : b.sample)
        if (s.rowCovered[pair]) return true;
    return false;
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

// Bit 4s + i: sample s of pixel i holds `id`.
unsigned samplesHolding(const __m128i ids[kMsaaSamples], __m128i id) {
    unsigned bits = 0;
    for (int s = 0; s < kMsaaSamples; ++s)
        bits |= unsigned(_mm_movemask_ps(_mm_castsi128_ps(_mm_cmpeq_epi32(ids[s], id)))) << (4 * s);
    return bits;
}

// The quad's 4 pixels (lane i = pixel i) into the image, those inside it.
void storeQuadPixels(const Framebuffer& fb, int x, int y, __m128i pixels) {
    Image& img = *fb.image;
    if (x + 1 < img.width && y + 1 < img.height) {
        _mm_storel_epi64(reinterpret_cast<__m128i*>(img.at(x, img.height - 1 - y)), pixels);
        _mm_storel_epi64(reinterpret_cast<__m128i*>(img.at(x, img.height - 2 - y)), _mm_srli_si128(pixels, 8));
        return;
    }
    alignas(16) std::uint32_t lane[4];
    _mm_store_si128(reinterpret_cast<__m128i*>(lane), pixels);
    for (int i = 0; i < 4; ++i) { // the last column or row of an odd-sized image
        const int px = x + (i & 1), py = y + (i >> 1);
        if (px < img.width && py < img.height) std::memcpy(img.at(px, img.height - 1 - py), &lane[i], 4);
    }
}

} // namespace

// The quad at tile-local (lx, ly): background, or its triangles by first appearance (sample by
// sample, pixel by pixel), one pair each.
void MsaaTile::listQuad(int lx, int ly, const Framebuffer& fb) {
    const int x = tileX_ + lx, y = tileY_ + ly;
    __m128i ids[kMsaaSamples];
    const std::uint32_t first = std::uint32_t(pairs_.size());
    if (quadIds(samples, lx, ly, ids)) {
        const std::uint32_t id = std::uint32_t(_mm_cvtsi128_si32(ids[0]));
        if (id == 0) return storeBackground(fb, x, y, 0xF);
        quads_.push_back({std::uint8_t(lx), std::uint8_t(ly), true, 1, first});
        pairs_.push_back({id, x, y});
        return;
    }
    alignas(16) std::uint32_t bySample[kMsaaSamples * 4];
    for (int s = 0; s < kMsaaSamples; ++s) _mm_store_si128(reinterpret_cast<__m128i*>(&bySample[4 * s]), ids[s]);
    Quad q{std::uint8_t(lx), std::uint8_t(ly), false, 0, first};
    for (unsigned open = ~samplesHolding(ids, _mm_setzero_si128()) & 0xFFFFu; open; ++q.count) {
        const std::uint32_t id = bySample[__builtin_ctz(open)];
        const unsigned held = samplesHolding(ids, _mm_set1_epi32(std::int32_t(id)));
        const unsigned pixels = (held | held >> 4 | held >> 8 | held >> 12) & 0xFu; // bit i: pixel i
        pairs_.push_back({id, x, y, pixels});
        open &= ~held;
    }
    quads_.push_back(q);
}

// Each sample takes its pair's colour at its pixel (or the background), and the 4 average.
void MsaaTile::resolve(const Quad& q, const Framebuffer& fb) const {
    const std::uint32_t* colour = &colours_[4 * std::size_t(q.first)];
    __m128i pixels = _mm_loadu_si128(reinterpret_cast<const __m128i*>(colour));
    if (!q.whole) {
        __m128i ids[kMsaaSamples], bySample[kMsaaSamples];
        quadIds(samples, q.lx, q.ly, ids);
        std::int32_t background;
        std::memcpy(&background, fb.background, 4);
        for (__m128i& c : bySample) c = _mm_set1_epi32(background);
        for (int k = 0; k < q.count; ++k) {
            const __m128i id = _mm_set1_epi32(std::int32_t(pairs_[q.first + std::size_t(k)].id));
            const __m128i c = _mm_loadu_si128(reinterpret_cast<const __m128i*>(colour + 4 * k));
            for (int s = 0; s < kMsaaSamples; ++s) {
                const __m128i mine = _mm_cmpeq_epi32(ids[s], id);
                bySample[s] = _mm_or_si128(_mm_and_si128(mine, c), _mm_andnot_si128(mine, bySample[s]));
            }
        }
        pixels = resolveQuad(bySample);
    }
    storeQuadPixels(fb, tileX_ + q.lx, tileY_ + q.ly, pixels);
}

void MsaaTile::shadeAndResolve(FragmentStage& fragments, const FrameShading& frame,
                               std::span<const TileTriangle> triangles, int tileX, int tileY, const Framebuffer& fb) {
    const Image& img = *fb.image;
    tileX_ = tileX, tileY_ = tileY;
    const int w = std::min(kTileSize, img.width - tileX), h = std::min(kTileSize, img.height - tileY);
    quads_.clear();
    pairs_.clear();
    for (int ly = 0; ly < h; ly += 2) {
        if (!anySampleCovers(samples, ly >> 1)) {
            fillBackground(fb, tileX, tileY + ly, w, 2);
            continue;
        }
        for (int lx = 0; lx < w; lx += 2) listQuad(lx, ly, fb);
    }
    colours_.resize(4 * (pairs_.size() + 3)); // shadeQuadList's room for a short last batch
    fragments.shadeQuadList(frame, triangles, pairs_, colours_.data());
    for (const Quad& q : quads_) resolve(q, fb);
}

} // namespace phong::soft
