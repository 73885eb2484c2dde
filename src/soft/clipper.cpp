// Clipper: Sutherland–Hodgman in homogeneous clip space, plane by plane (draw_pipe_clip.c:
// do_clip_tri), interpolating from the outside vertex toward the inside one so that an edge
// shared by two triangles is cut at the same point whichever way each walks it.
#include "soft/clipper.hpp"

#include "soft/vertex_stage.hpp"

#include <cmath>

namespace phong::soft {

namespace {

// Signed distance to plane i in draw_context.c's order (≥ 0 inside).
float planeDistance(const glm::vec4& c, int plane) {
    switch (plane) {
    case 0: return c.w - c.x;
    case 1: return c.w + c.x;
    case 2: return c.w - c.y;
    case 3: return c.w + c.y;
    case 4: return c.w + c.z;
    default: return c.w - c.z;
    }
}

// draw_pipe_clip.c: interp — dst = out + t·(in − out) for clip position and every varying.
void interpolate(ClipVertex& dst, float t, const ClipVertex& out, const ClipVertex& in, int stride, int w, int h) {
    for (int k = 0; k < 4; ++k)
        dst.position.clip[k] = out.position.clip[k] + t * (in.position.clip[k] - out.position.clip[k]);
    for (int k = 0; k < stride; ++k) dst.varyings[k] = out.varyings[k] + t * (in.varyings[k] - out.varyings[k]);
    dst.position.clipMask = 0;
    dst.position.window = viewportTransformUnfused(dst.position.clip, w, h);
}

// One plane: keeps the inside part of polygon `in` in `out`.
void clipAgainst(int plane, const ClipPolygon& in, ClipPolygon& out, int stride, int w, int h) {
    out.count = 0;
    const ClipVertex* prev = &in.vertices[std::size_t(in.count - 1)];
    float dPrev = planeDistance(prev->position.clip, plane);
    for (int i = 0; i < in.count; ++i) {
        const ClipVertex* cur = &in.vertices[std::size_t(i)];
        float d = planeDistance(cur->position.clip, plane);
        if (dPrev >= 0.0f) out.vertices[std::size_t(out.count++)] = *prev;
        if ((dPrev >= 0.0f) != (d >= 0.0f)) {
            bool leaving = d < 0.0f;
            const ClipVertex& outside = leaving ? *cur : *prev;
            const ClipVertex& inside = leaving ? *prev : *cur;
            float dOut = leaving ? d : dPrev, dIn = leaving ? dPrev : d;
            interpolate(out.vertices[std::size_t(out.count++)], dOut / (dOut - dIn), outside, inside, stride, w, h);
        }
        prev = cur;
        dPrev = d;
    }
}

void load(ClipVertex& dst, const VertexPosition& pos, const float* vary, int stride) {
    dst.position = pos;
    for (int k = 0; k < stride; ++k) dst.varyings[k] = vary[k];
}

} // namespace

bool clipTriangle(const VertexPosition* const pos[3], const float* const vary[3], int stride, std::uint32_t mask,
                  int width, int height, ClipPolygon& out) {
    ClipPolygon scratch;
    ClipPolygon* a = &out;
    ClipPolygon* b = &scratch;
    for (int i = 0; i < 3; ++i) load(a->vertices[std::size_t(i)], *pos[i], vary[i], stride);
    a->count = 3;
    for (int plane = 0; plane < 6 && a->count >= 3; ++plane) {
        if (!(mask & (1u << plane))) continue;
        clipAgainst(plane, *a, *b, stride, width, height);
        std::swap(a, b);
    }
    if (a != &out) {
        out.count = a->count;
        for (int i = 0; i < a->count; ++i) out.vertices[std::size_t(i)] = a->vertices[std::size_t(i)];
    }
    if (out.count < 3) out.count = 0;
    return out.count >= 3;
}

} // namespace phong::soft
