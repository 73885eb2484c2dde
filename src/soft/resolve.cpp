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

void mergeSamples(const MsaaTileBuffers& b, int h, TileBuffers& merged, std::uint64_t mixed[kTileSize / 2]) {
    if (avx512Available()) return detail::mergeSamplesAvx512(b, h, merged, mixed);
    for (int pair = 0; pair < kTileSize / 2; ++pair) {
        mixed[pair] = 0;
        merged.rowCovered[pair] = 0;
        if (2 * pair >= h || !b.rowCovered[pair]) continue;
        bool any = false;
        for (int lx = 0; lx < kTileSize; lx += 2) {
            const std::uint32_t* quad = &b.id[MsaaTileBuffers::quadAt(lx, 2 * pair)];
            bool agree = true;
            for (int s = 1; s < kMsaaSamples; ++s)
                for (int i = 0; i < 4; ++i) agree = agree && quad[4 * s + i] == quad[i];
            if (!agree) mixed[pair] |= std::uint64_t(3) << lx;
            for (int i = 0; i < 4; ++i) {
                const std::uint32_t id = agree ? quad[i] : 0u;
                merged.id[std::size_t((2 * pair + (i >> 1)) * kTileSize + lx + (i & 1))] = id;
                any = any || id != 0;
            }
        }
        merged.rowCovered[pair] = any || mixed[pair] != 0;
    }
}

namespace {

// The 4 sample ids of each pixel of the quad at (lx, ly), pixel i in the fragment stage's
// lane order, as one vector per sample.
void quadIds(const MsaaTileBuffers& b, int lx, int ly, __m128i ids[kMsaaSamples]) {
    const std::uint32_t* quad = &b.id[MsaaTileBuffers::quadAt(lx, ly)];
    for (int s = 0; s < kMsaaSamples; ++s) ids[s] = _mm_load_si128(reinterpret_cast<const __m128i*>(quad + 4 * s));
}

// Bit 4s + i: sample s of pixel i holds `id`.
unsigned samplesHolding(const __m128i ids[kMsaaSamples], __m128i id) {
    unsigned bits = 0;
    for (int s = 0; s < kMsaaSamples; ++s)
        bits |= unsigned(_mm_movemask_ps(_mm_castsi128_ps(_mm_cmpeq_epi32(ids[s], id)))) << (4 * s);
    return bits;
}

} // namespace

void detail::storeQuadPixels(const Framebuffer& fb, int x, int y, __m128i pixels) {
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

void listMixedQuads(const MsaaTileBuffers& b, const std::uint64_t mixed[kTileSize / 2], int tileX, int tileY,
                    std::vector<MixedQuad>& quads, std::vector<FragmentStage::MsaaQuad>& pairs) {
    if (avx512Available()) return detail::listMixedQuadsAvx512(b, mixed, tileX, tileY, quads, pairs);
    for (int pair = 0; pair < kTileSize / 2; ++pair)
        for (std::uint64_t columns = mixed[pair] & 0x5555555555555555u; columns; columns &= columns - 1) {
            const int lx = __builtin_ctzll(columns), ly = 2 * pair, x = tileX + lx, y = tileY + ly;
            const std::size_t first = pairs.size();
            __m128i ids[kMsaaSamples];
            quadIds(b, lx, ly, ids);
            alignas(16) std::uint32_t bySample[kMsaaSamples * 4];
            for (int s = 0; s < kMsaaSamples; ++s)
                _mm_store_si128(reinterpret_cast<__m128i*>(&bySample[4 * s]), ids[s]);
            for (unsigned open = ~samplesHolding(ids, _mm_setzero_si128()) & 0xFFFFu; open;) {
                const std::uint32_t id = bySample[__builtin_ctz(open)];
                const unsigned held = samplesHolding(ids, _mm_set1_epi32(std::int32_t(id)));
                pairs.push_back({id, x, y, (held | held >> 4 | held >> 8 | held >> 12) & 0xFu}); // bit i: pixel i
                open &= ~held;
            }
            quads.push_back({std::uint8_t(lx), std::uint8_t(ly), std::uint16_t(pairs.size() - first),
                             std::uint32_t(first)});
        }
}

void resolveMixedQuads(const MsaaTileBuffers& b, std::span<const MixedQuad> quads,
                       std::span<const FragmentStage::MsaaQuad> pairs, const std::uint32_t* colours, int tileX,
                       int tileY, const Framebuffer& fb) {
    if (avx512Available()) return detail::resolveMixedQuadsAvx512(b, quads, pairs, colours, tileX, tileY, fb);
    std::int32_t background;
    std::memcpy(&background, fb.background, 4);
    for (const MixedQuad& q : quads) {
        __m128i ids[kMsaaSamples], bySample[kMsaaSamples];
        quadIds(b, q.lx, q.ly, ids);
        for (__m128i& c : bySample) c = _mm_set1_epi32(background);
        for (std::uint32_t k = q.first; k < q.first + q.count; ++k) {
            const __m128i id = _mm_set1_epi32(std::int32_t(pairs[k].id));
            const __m128i c = _mm_loadu_si128(reinterpret_cast<const __m128i*>(colours + 4 * std::size_t(k)));
            for (int s = 0; s < kMsaaSamples; ++s) {
                const __m128i mine = _mm_cmpeq_epi32(ids[s], id);
                bySample[s] = _mm_or_si128(_mm_and_si128(mine, c), _mm_andnot_si128(mine, bySample[s]));
            }
        }
        detail::storeQuadPixels(fb, tileX + q.lx, tileY + q.ly, resolveQuad(bySample));
    }
}

std::uint32_t MsaaTile::shadeAndResolve(FragmentStage& fragments, const FrameShading& frame,
                                        std::span<const TileTriangle> triangles, int tileX, int tileY,
                                        const Framebuffer& fb) {
    const int h = std::min(kTileSize, fb.image->height - tileY);
    mergeSamples(samples, h, merged_, mixed_);
    // and the background of mixed quads
    std::uint32_t shaded = fragments.shadeTile(frame, triangles, merged_, tileX, tileY, fb);
    quads_.clear();
    pairs_.clear();
    listMixedQuads(samples, mixed_, tileX, tileY, quads_, pairs_);
    if (pairs_.empty()) return shaded;
    constexpr std::uint8_t kPixels[16] = {0, 1, 1, 2, 1, 2, 2, 3, 1, 2, 2, 3, 2, 3, 3, 4}; // popcount of `lanes`
    for (const FragmentStage::MsaaQuad& p : pairs_) shaded += kPixels[p.lanes];
    colours_.resize(4 * (pairs_.size() + 3)); // shadeQuadList's room for a short last batch
    fragments.shadeQuadList(frame, triangles, pairs_, colours_.data());
    resolveMixedQuads(samples, quads_, pairs_, colours_.data(), tileX, tileY, fb);
    return shaded;
}

} // namespace phong::soft
