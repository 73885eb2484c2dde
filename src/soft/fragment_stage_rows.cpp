// Fragment stage, the row pairs of a tile: its id buffer scanned quad by quad into jobs — one
// per triangle present in each 2×2 quad, or whole 8×2 spans of one triangle — and the jobs
// queued by object into batches for the shaders (fragment_stage.cpp has the rest of the
// stage: the interpolants, the tile's order of work).
//
// Consumes: a tile's ids (rasterizer.hpp) row pair by row pair, the triangles' interpolants.
// Produces: shader calls in scan order, and the background in the pixels no triangle won.
#include "soft/fragment_shader.hpp"
#include "soft/fragment_stage.hpp"

#include <algorithm>

namespace phong::soft {

// With AVX2 or AVX-512, quads wait in `pending_` for partners of the same object and are
// shaded 2 or 4 at a time; a batch left short is filled with copies of its first quad, so
// that every quad of the frame is shaded by the same code and rounds the same way.
[[gnu::always_inline]] inline void FragmentStage::shade(const FrameShading& frame, const Framebuffer& fb,
                                                        const QuadJob& job) {
    if (batch_ == 1) {
        storeQuad(fb, job.x, job.y, job.lanes, shadeQuad(frame, *job.in, job.x, job.y));
        return;
    }
    if (pendingCount_ > 0 && pending_[0].in->object != job.in->object) flushPending(frame, fb);
    pending_[pendingCount_++] = job;
    // AVX-512 shades two batches side by side (shadeStoreQuadsAvx512): 8 quads.
    if (pendingCount_ == (batch_ == 4 ? 8 : batch_)) flushPending(frame, fb);
}

void FragmentStage::flushPending(const FrameShading& frame, const Framebuffer& fb) {
    if (pendingCount_ == 0) return;
    if (batch_ == 4) {
        if (packsAvx512(frame, pending_[0].in->object)) {
            if (!packed_) packed_ = std::make_unique<PackedFragments>();
            packQuadsAvx512(frame, pending_, pendingCount_, *packed_, fb);
        } else {
            shadeStoreQuadsAvx512(frame, pending_, pendingCount_, fb);
        }
        pendingCount_ = 0;
        return;
    }
    const QuadJob& second = pending_[pendingCount_ > 1 ? 1 : 0];
    const Interpolants* in[2] = {pending_[0].in, second.in};
    const int x[2] = {pending_[0].x, second.x}, y[2] = {pending_[0].y, second.y};
    QuadColour c[2];
    shadeQuadPairAvx2(frame, in, x, y, c);
    for (int q = 0; q < pendingCount_; ++q) storeQuad(fb, pending_[q].x, pending_[q].y, pending_[q].lanes, c[q]);
    pendingCount_ = 0;
}

std::uint32_t FragmentStage::spanId(const TileBuffers& buffers, int lx, int ly) {
    const std::uint32_t* row0 = &buffers.id[ly * kTileSize + lx];
    const std::uint32_t id = row0[0];
    const __m128i v = _mm_set1_epi32(std::int32_t(id));
    __m128i same = _mm_and_si128(_mm_cmpeq_epi32(_mm_loadu_si128(reinterpret_cast<const __m128i*>(row0)), v),
                                 _mm_cmpeq_epi32(_mm_loadu_si128(reinterpret_cast<const __m128i*>(row0 + 4)), v));
    same = _mm_and_si128(same, _mm_cmpeq_epi32(_mm_loadu_si128(reinterpret_cast<const __m128i*>(row0 + kTileSize)), v));
    same = _mm_and_si128(same,
                         _mm_cmpeq_epi32(_mm_loadu_si128(reinterpret_cast<const __m128i*>(row0 + kTileSize + 4)), v));
    return _mm_movemask_epi8(same) == 0xFFFF ? id : 0;
}

// The quads of one tile row pair [ly, ly + 2): one job per triangle present in each quad, or
// spans where a triangle covers 8×2 pixels whole (up to kSpansAtOnce of them shaded together).
// Returns the pixels it shaded.
std::uint32_t FragmentStage::shadeRowPair(const FrameShading& frame, std::span<const TileTriangle> triangles,
                                          const TileBuffers& buffers, int ly, int w, int tileX, int tileY,
                                          const Framebuffer& fb) {
    const std::uint32_t* row0 = &buffers.id[ly * kTileSize];
    const std::uint32_t* row1 = row0 + kTileSize;
    // Spans only inside the image: both rows and all 8 columns (a 4×4 block may mark a row
    // past an odd-height image's last one).
    const bool spans = batch_ == 4 && tileY + ly + 1 < fb.image->height;
    std::uint32_t shaded = 0;
    for (int lx = 0; lx < w; lx += 2) {
        // A span starts with a quad one triangle covers whole: most quads of small triangles
        // fail that, by their first and last pixels, before the 16 ids are compared.
        if (spans && lx + 8 <= w && row0[lx] && row0[lx] == row1[lx + 1] && row0[lx] == row1[lx + 7])
            if (std::uint32_t id = spanId(buffers, lx, ly)) {
                int count = 1; // spans side by side shade faster together (fragment_shader.hpp: shadeColours)
                while (count < kSpansAtOnce && lx + 8 * (count + 1) <= w && spanId(buffers, lx + 8 * count, ly) == id)
                    ++count;
                const Interpolants& in = interpolants(frame, triangles[id - 1], id - 1);
                shaded += 16u * unsigned(count);
                shadeSpansAvx512(frame, in, tileX + lx, tileY + ly, count, fb);
                lx += 8 * count - 2;
                continue;
            }
        const std::uint32_t ids[4] = {row0[lx], row0[lx + 1], row1[lx], row1[lx + 1]};
        shaded += shadeMixedQuad(frame, triangles, ids, tileX + lx, tileY + ly, fb);
    }
    return shaded;
}

[[gnu::always_inline]] inline std::uint32_t FragmentStage::shadeMixedQuad(const FrameShading& frame,
                                                                          std::span<const TileTriangle> triangles,
                                                                          const std::uint32_t ids[4], int x, int y,
                                                                          const Framebuffer& fb) {
    unsigned todo = (ids[0] ? 1u : 0u) | (ids[1] ? 2u : 0u) | (ids[2] ? 4u : 0u) | (ids[3] ? 8u : 0u);
    constexpr std::uint8_t kPixels[16] = {0, 1, 1, 2, 1, 2, 2, 3, 1, 2, 2, 3, 2, 3, 3, 4}; // bits of todo
    const std::uint32_t shaded = kPixels[todo];
    if (todo != 0xF) storeBackground(fb, x, y, ~todo & 0xF);
    while (todo) {
        std::uint32_t id = ids[__builtin_ctz(todo)];
        unsigned lanes = 0;
        for (unsigned i = 0; i < 4; ++i) lanes |= (ids[i] == id ? 1u : 0u) << i;
        shade(frame, fb, {&interpolants(frame, triangles[id - 1], id - 1), x, y, lanes});
        todo &= ~lanes;
    }
    return shaded;
}

// As shadeRowPair, quad by quad in the same order, so the same jobs in the same order: the quads
// that one triangle covers whole (most of a 20-pixel triangle's) and the empty ones come from the
// row pair's classification, only the others pixel by pixel.
std::uint32_t FragmentStage::shadeRowPairAvx512(const FrameShading& frame, std::span<const TileTriangle> triangles,
                                                const TileBuffers& buffers, int ly, int w, int tileX, int tileY,
                                                const Framebuffer& fb) {
    const std::uint32_t* row0 = &buffers.id[ly * kTileSize];
    const std::uint32_t* row1 = row0 + kTileSize;
    const int quads = (w + 1) / 2;
    RowPairQuads& q = rowPair_;
    classifyRowPairAvx512(row0, row1, quads, q);
    const bool spans = tileY + ly + 1 < fb.image->height; // as shadeRowPair's
    std::uint32_t shaded = 0;
    for (int k = 0; k < quads;) {
        const int x = tileX + 2 * k, y = tileY + ly;
        if (q.empty >> k & 1u) { // the run of empty quads from k
            const int run = std::min(quads - k, int(__builtin_ctzll(~(std::uint64_t(q.empty) >> k))));
            storeBackgroundRun(fb, x, y, std::min(2 * run, w - 2 * k));
            k += run;
            continue;
        }
        const std::uint32_t id = q.id[k];
        if (!id) {
            const std::uint32_t ids[4] = {row0[2 * k], row0[2 * k + 1], row1[2 * k], row1[2 * k + 1]};
            shaded += shadeMixedQuad(frame, triangles, ids, x, y, fb);
            ++k;
            continue;
        }
        const Interpolants& in = interpolants(frame, triangles[id - 1], id - 1);
        // A span: 4 quads of one triangle, within the row pair's first w columns.
        auto spanAt = [&](int first) {
            return 2 * first + 8 <= w && q.id[first + 1] == id && q.id[first + 2] == id && q.id[first + 3] == id &&
                   q.id[first] == id;
        };
        if (spans && spanAt(k)) {
            int count = 1;
            while (count < kSpansAtOnce && spanAt(k + 4 * count)) ++count;
            shaded += 16u * unsigned(count);
            shadeSpansAvx512(frame, in, x, y, count, fb);
            k += 4 * count;
            continue;
        }
        shaded += 4;
        shade(frame, fb, {&in, x, y, 0xFu});
        ++k;
    }
    return shaded;
}

} // namespace phong::soft
