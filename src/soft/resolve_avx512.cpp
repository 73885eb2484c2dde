// MsaaTile's steps (resolve.hpp) with AVX-512: mergeSamples 16 pixels of a row per vector, a
// mixed quad's listing and resolve with its 16 samples in one vector (lane 4s + i: sample s of
// pixel i), the same integer comparisons and float operations, so the same pairs and pixels.
// Compiled alone with the AVX-512 flags and no FMA contraction; resolve.cpp calls it only where
// avx512Available().
#include "soft/resolve.hpp"

#if !defined(__AVX512F__)
#error "resolve_avx512.cpp must be compiled with -mavx512f"
#endif

#include <cstring>
#include <immintrin.h>

namespace phong::soft::detail {

namespace {

__m512i quadIds(const MsaaTileBuffers& b, int lx, int ly) {
    return _mm512_load_si512(&b.id[MsaaTileBuffers::quadAt(lx, ly)]);
}

} // namespace

void mergeSamplesAvx512(const MsaaTileBuffers& b, int h, TileBuffers& merged, std::uint64_t mixed[kTileSize / 2]) {
    static_assert(kTileSize == 64, "a row's pixels are one 64-bit word");
    // Sample 0's ids of 4 quads (lanes 4k + i: quad k's pixel i) as two rows of 8 pixels.
    const __m512i rows = _mm512_setr_epi32(0, 1, 4, 5, 8, 9, 12, 13, 2, 3, 6, 7, 10, 11, 14, 15);
    for (int pair = 0; pair < kTileSize / 2; ++pair) {
        mixed[pair] = 0;
        merged.rowCovered[pair] = 0;
        if (2 * pair >= h || !b.rowCovered[pair]) continue;
        const std::uint32_t* quads = &b.id[MsaaTileBuffers::quadAt(0, 2 * pair)];
        std::uint32_t* row0 = &merged.id[std::size_t(2 * pair * kTileSize)];
        std::uint32_t* row1 = row0 + kTileSize;
        __mmask16 any = 0;
        for (int lx = 0; lx < kTileSize; lx += 8, quads += 64) {
            // Sample s of 4 quads in bySample[s] (lanes 4k + i: quad k's pixel i): a 4 × 4
            // transpose of their 128-bit parts.
            const __m512i q0 = _mm512_load_si512(quads), q1 = _mm512_load_si512(quads + 16);
            const __m512i q2 = _mm512_load_si512(quads + 32), q3 = _mm512_load_si512(quads + 48);
            const __m512i lo01 = _mm512_shuffle_i32x4(q0, q1, 0x44), hi01 = _mm512_shuffle_i32x4(q0, q1, 0xEE);
            const __m512i lo23 = _mm512_shuffle_i32x4(q2, q3, 0x44), hi23 = _mm512_shuffle_i32x4(q2, q3, 0xEE);
            const __m512i sample0 = _mm512_shuffle_i32x4(lo01, lo23, 0x88);
            __mmask16 same = _mm512_cmpeq_epi32_mask(_mm512_shuffle_i32x4(lo01, lo23, 0xDD), sample0);
            same = _mm512_mask_cmpeq_epi32_mask(same, _mm512_shuffle_i32x4(hi01, hi23, 0x88), sample0);
            same = _mm512_mask_cmpeq_epi32_mask(same, _mm512_shuffle_i32x4(hi01, hi23, 0xDD), sample0);
            // Bit 4k: all 4 pixels of quad k agree; keep: that quad's lanes.
            const unsigned agree = same & same >> 1 & same >> 2 & same >> 3 & 0x1111u;
            const __mmask16 keep = __mmask16(agree * 0xFu);
            const unsigned differ = ~agree & 0x1111u; // bit 4k → bits 2k, 2k + 1 (both columns of the quad)
            const unsigned columns = (differ & 1u) | (differ >> 2 & 4u) | (differ >> 4 & 16u) | (differ >> 6 & 64u);
            mixed[pair] |= std::uint64_t(columns * 3u) << lx;
            // The agreeing quads' ids (0 for the mixed ones) as rows.
            const __m512i merged8 = _mm512_permutexvar_epi32(rows, _mm512_maskz_mov_epi32(keep, sample0));
            _mm256_store_si256(reinterpret_cast<__m256i*>(row0 + lx), _mm512_castsi512_si256(merged8));
            _mm256_store_si256(reinterpret_cast<__m256i*>(row1 + lx), _mm512_extracti64x4_epi64(merged8, 1));
            any = __mmask16(any | _mm512_test_epi32_mask(merged8, merged8));
        }
        merged.rowCovered[pair] = any != 0 || mixed[pair] != 0;
    }
}

void listMixedQuadsAvx512(const MsaaTileBuffers& b, const std::uint64_t mixed[kTileSize / 2], int tileX, int tileY,
                          std::vector<MixedQuad>& quads, std::vector<FragmentStage::MsaaQuad>& pairs) {
    for (int pair = 0; pair < kTileSize / 2; ++pair)
        for (std::uint64_t columns = mixed[pair] & 0x5555555555555555u; columns; columns &= columns - 1) {
            const int lx = __builtin_ctzll(columns), ly = 2 * pair, x = tileX + lx, y = tileY + ly;
            const __m512i ids = quadIds(b, lx, ly);
            alignas(64) std::uint32_t bySample[16];
            _mm512_store_si512(bySample, ids);
            // The lanes where a triangle first appears: no earlier lane holds its id (vpconflictd),
            // so each pair's comparison below depends on no other's.
            const __m512i earlier = _mm512_conflict_epi32(ids);
            unsigned first = _mm512_mask_testn_epi32_mask(_mm512_test_epi32_mask(ids, ids), earlier, earlier);
            const std::size_t at = pairs.size();
            for (; first; first &= first - 1) {
                const std::uint32_t id = bySample[__builtin_ctz(first)];
                const unsigned held = _mm512_cmpeq_epi32_mask(ids, _mm512_set1_epi32(std::int32_t(id)));
                pairs.push_back({id, x, y, (held | held >> 4 | held >> 8 | held >> 12) & 0xFu}); // bit i: pixel i
            }
            quads.push_back({std::uint8_t(lx), std::uint8_t(ly), std::uint16_t(pairs.size() - at), std::uint32_t(at)});
        }
}

void resolveMixedQuadsAvx512(const MsaaTileBuffers& b, std::span<const MixedQuad> quads,
                             std::span<const FragmentStage::MsaaQuad> pairs, const std::uint32_t* colours, int tileX,
                             int tileY, const Framebuffer& fb) {
    std::int32_t background;
    std::memcpy(&background, fb.background, 4);
    const __m512 toFloat = _mm512_set1_ps(float(1.0 / 255.0)); // unorm8 → float as the resolve shader converts
    const auto unorm = [&](__m128i channels) {
        return _mm512_mul_ps(_mm512_cvtepi32_ps(_mm512_cvtepu8_epi32(channels)), toFloat);
    };
    for (const MixedQuad& q : quads) {
        const __m512i ids = quadIds(b, q.lx, q.ly);
        __m512i bySample = _mm512_set1_epi32(background);
        for (std::uint32_t k = q.first; k < q.first + q.count; ++k) {
            const __mmask16 mine = _mm512_cmpeq_epi32_mask(ids, _mm512_set1_epi32(std::int32_t(pairs[k].id)));
            const __m128i colour = _mm_loadu_si128(reinterpret_cast<const __m128i*>(colours + 4 * std::size_t(k)));
            bySample = _mm512_mask_mov_epi32(bySample, mine, _mm512_broadcast_i32x4(colour));
        }
        // resolveQuad's sum, lane 4i + c: channel c of pixel i (0 + the first sample is the first sample).
        __m512 sum = unorm(_mm512_castsi512_si128(bySample));
        sum = _mm512_add_ps(sum, unorm(_mm512_extracti32x4_epi32(bySample, 1)));
        sum = _mm512_add_ps(sum, unorm(_mm512_extracti32x4_epi32(bySample, 2)));
        sum = _mm512_add_ps(sum, unorm(_mm512_extracti32x4_epi32(bySample, 3)));
        __m512 average = _mm512_mul_ps(sum, _mm512_set1_ps(1.0f / float(kMsaaSamples)));
        average = _mm512_min_ps(_mm512_max_ps(average, _mm512_setzero_ps()), _mm512_set1_ps(1.0f));
        const __m512i resolved = _mm512_cvtps_epi32(_mm512_mul_ps(average, _mm512_set1_ps(255.0f)));
        storeQuadPixels(fb, tileX + q.lx, tileY + q.ly, _mm512_cvtepi32_epi8(resolved));
    }
}

} // namespace phong::soft::detail
