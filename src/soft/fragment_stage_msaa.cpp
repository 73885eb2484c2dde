// Fragment stage for --msaa 4 (issue 17): consumes a tile's list of (quad, triangle) pairs
// (resolve.hpp builds it from the samples' ids); produces each pair's 4 pixel colours as RGBA8
// in a buffer, not in the image, for the resolve to pick from per sample. Batches of one
// object, as shadeTile makes them: every quad is shaded by the same code as at 1×, with the
// same interpolants, and its colours do not depend on the quads it is batched with.
#include "soft/fragment_shader.hpp"
#include "soft/fragment_stage.hpp"

#include <cstring>

namespace phong::soft {

namespace {

// The framebuffer's float → RGBA8 conversion of a quad's 4 pixels: storeQuad into a 2×2 image.
void packQuadColour(const QuadColour& c, std::uint32_t rgba[4]) {
    thread_local Image quad;
    quad.resize(2, 2);
    Framebuffer fb;
    fb.image = &quad;
    storeQuad(fb, 0, 0, 0xF, c);
    std::memcpy(rgba, quad.at(0, 1), 8); // pixels (0, 0), (1, 0): the image's bottom row
    std::memcpy(rgba + 2, quad.at(0, 0), 8);
}

} // namespace

void FragmentStage::flushList(const FrameShading& frame, std::uint32_t* list, std::uint32_t* rgba) {
    if (pendingCount_ == 0) return;
    bool whole = true; // every pixel of every pending quad wanted: nothing to pack away
    for (int q = 0; q < pendingCount_; ++q) whole = whole && pending_[q].lanes == 0xF;
    if (batch_ == 4 && !whole && packsAvx512(frame, pending_[0].in->object)) {
        // Only the pixels whose samples hold the triangle: the resolve reads no other.
        if (!packed_) packed_ = std::make_unique<PackedFragments>();
        packQuadsAvx512(frame, pending_, pendingCount_, *packed_, Framebuffer{}, list);
    } else if (batch_ == 4) {
        shadeQuadsAvx512(frame, pending_, pendingCount_, rgba); // a short batch writes 4 quads too
    } else if (batch_ == 2) {
        const QuadJob& second = pending_[pendingCount_ > 1 ? 1 : 0];
        const Interpolants* in[2] = {pending_[0].in, second.in};
        const int x[2] = {pending_[0].x, second.x}, y[2] = {pending_[0].y, second.y};
        QuadColour c[2];
        shadeQuadPairAvx2(frame, in, x, y, c);
        for (int q = 0; q < pendingCount_; ++q) packQuadColour(c[q], rgba + 4 * q);
    } else {
        packQuadColour(shadeQuad(frame, *pending_[0].in, pending_[0].x, pending_[0].y), rgba);
    }
    pendingCount_ = 0;
}

void FragmentStage::shadeQuadList(const FrameShading& frame, std::span<const TileTriangle> triangles,
                                  std::span<const MsaaQuad> quads, std::uint32_t* rgba) {
    pendingCount_ = 0;
    std::size_t first = 0; // the first pending quad's index in `quads`
    for (std::size_t j = 0; j < quads.size(); ++j) {
        const MsaaQuad& q = quads[j];
        const Interpolants& in = interpolants(frame, triangles[q.id - 1], q.id - 1);
        if (pendingCount_ > 0 && pending_[0].in->object != in.object) {
            flushList(frame, rgba, rgba + 4 * first);
            first = j;
        }
        if (pendingCount_ == 0) first = j;
        pending_[pendingCount_++] = {&in, q.x, q.y, q.lanes, std::int32_t(j)};
        if (pendingCount_ == batch_) flushList(frame, rgba, rgba + 4 * first);
    }
    flushList(frame, rgba, rgba + 4 * first);
    if (packed_) drainPackedAvx512(frame, *packed_);
}

} // namespace phong::soft
