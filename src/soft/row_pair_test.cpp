// The AVX-512 row-pair classification (fragment_stage_avx512.cpp: classifyRowPairAvx512) against
// the quads' ids pixel by pixel: empty where all 4 are 0, uniform (and its id) where all 4 are one
// non-zero id, neither otherwise — over every mix of a few ids in each pixel, and quad counts that
// end inside a group of 8.
#include "soft/fragment_shader.hpp"

#include <gtest/gtest.h>

#include <random>

namespace phong::soft {
namespace {

TEST(RowPairQuads, EmptyUniformAndMixedAsThePixelsSay) {
    if (!avx512Available()) GTEST_SKIP() << "no AVX-512 on this CPU";
    std::mt19937 random(7);
    std::uint32_t row0[kTileSize], row1[kTileSize];
    for (int round = 0; round < 2000; ++round) {
        // Few distinct ids, so that uniform and empty quads are common; 0xFFFFFFFF and ids that
        // differ only in their high bits, where 64-bit lanes could confuse halves.
        const std::uint32_t choices[4] = {0, 1 + std::uint32_t(round % 3), 0x10000u | 1u, 0xFFFFFFFFu};
        const int spread = 1 + round % 4;
        for (int i = 0; i < kTileSize; ++i) {
            row0[i] = choices[random() % unsigned(spread)];
            row1[i] = choices[random() % unsigned(spread)];
        }
        const int quads = 1 + int(random() % 32);
        RowPairQuads q;
        q.uniform = q.empty = 0xDEADBEEFu; // overwritten, never or'ed into
        classifyRowPairAvx512(row0, row1, quads, q);
        for (int k = 0; k < quads; ++k) {
            const std::uint32_t ids[4] = {row0[2 * k], row0[2 * k + 1], row1[2 * k], row1[2 * k + 1]};
            const bool empty = !ids[0] && !ids[1] && !ids[2] && !ids[3];
            const bool uniform = ids[0] && ids[0] == ids[1] && ids[0] == ids[2] && ids[0] == ids[3];
            EXPECT_EQ(bool(q.empty >> k & 1u), empty) << "round " << round << " quad " << k;
            EXPECT_EQ(bool(q.uniform >> k & 1u), uniform) << "round " << round << " quad " << k;
            EXPECT_EQ(q.id[k], uniform ? ids[0] : 0u) << "round " << round << " quad " << k;
        }
        if (quads < 32) { // no quad past the count is either
            EXPECT_EQ(q.empty >> quads, 0u) << "round " << round;
            EXPECT_EQ(q.uniform >> quads, 0u) << "round " << round;
        }
    }
}

} // namespace
} // namespace phong::soft
