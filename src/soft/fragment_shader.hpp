// The fragment shader (shaders/phong.frag's main()), written once for a vector of quads:
// F4 holds one 2×2 quad (the SSE2 build, fragment_stage.cpp), F8 two (the AVX2 + FMA build,
// fragment_stage_avx2.cpp), F16 four (the AVX-512 build, fragment_stage_avx512.cpp). Each quad
// brings its own triangle's interpolants; all quads of one call belong to one object, so they
// share its material, maps and lights.
//
// Consumes: per quad its Interpolants and pixel position (x, y even, GL window coordinates).
// Produces: per quad the colours of its 4 pixels (QuadColour, or the vectors themselves:
//           shadeColour), unclamped.
#pragma once

#include "soft/fragment_stage.hpp"
#include "soft/phong_quad.hpp"
#include "soft/sampler.hpp"

#include <cstring>
#include <type_traits>

namespace phong::soft {

namespace fragment {
inline namespace PHONG_SIMD_ISA {

using namespace simd;
using Interpolants = FragmentStage::Interpolants;

// Quad q's pixel position (x, y even) is lane q of x and y; lanes past kQuads repeat quad 0.
// Built in registers by the caller from wherever its quads wait (not from a scalar array,
// whose vector reload would stall store forwarding).
template <class F> struct QuadBatch {
    const Interpolants* in[kQuads<F>];
    __m128i x, y;
    bool oneTriangle = false; // every in[q] is in[0]: planes are broadcast, not gathered per quad
};

// The pixel centres of the batch's quads, and 1/(1/w) there.
template <class F> struct Pixels { F xs, ys, w; };

// A value per quad (value(interpolants) picks it) in each quad's 4 lanes, built in registers.
template <class F, class Value> inline F perQuadOf(const QuadBatch<F>& b, Value value) {
    if constexpr (kQuads<F> == 1) {
        return lanes<F>(value(*b.in[0]));
    } else {
        float v[4];
        for (int q = 0; q < 4; ++q) v[q] = value(*b.in[q < kQuads<F> ? q : 0]);
        return perQuadLanes(F4(_mm_setr_ps(v[0], v[1], v[2], v[3])), F{});
    }
}

// A plane per quad (get(interpolants) picks it), evaluated at that quad's 4 pixel centres.
// Quads of several triangles: each plane's a0, dadx, dady (and the float after it, which
// Interpolants always has: another plane, flatNormal or tail) loaded as one vector and transposed.
template <class F, class Get> PHONG_ALWAYS_INLINE F planeAt(const QuadBatch<F>& b, const Pixels<F>& p, Get get) {
    if (b.oneTriangle || kQuads<F> == 1) {
        const Plane& plane = get(*b.in[0]);
        return lanes<F>(plane.a0) + lanes<F>(plane.dadx) * p.xs + lanes<F>(plane.dady) * p.ys;
    }
#if defined(PHONG_SIMD_AVX512)
    if constexpr (kQuads<F> == 4) {
        // Quad q's plane into 128-bit lane q, then each term broadcast within its lane: 3 inserts
        // and 3 in-lane shuffles instead of a transpose (8) and 3 cross-lane permutes.
        __m512 r = _mm512_castps128_ps512(_mm_loadu_ps(&get(*b.in[0]).a0));
        r = _mm512_insertf32x4(r, _mm_loadu_ps(&get(*b.in[1]).a0), 1);
        r = _mm512_insertf32x4(r, _mm_loadu_ps(&get(*b.in[2]).a0), 2);
        r = _mm512_insertf32x4(r, _mm_loadu_ps(&get(*b.in[3]).a0), 3);
        return F(_mm512_permute_ps(r, 0x00)) + F(_mm512_permute_ps(r, 0x55)) * p.xs +
               F(_mm512_permute_ps(r, 0xAA)) * p.ys;
    }
#endif
    __m128 r[4];
    for (int q = 0; q < 4; ++q) r[q] = _mm_loadu_ps(&get(*b.in[q < kQuads<F> ? q : 0]).a0);
    _MM_TRANSPOSE4_PS(r[0], r[1], r[2], r[3]); // r[0]: each quad's a0, r[1]: dadx, r[2]: dady
    return perQuadLanes(F4(r[0]), F{}) + perQuadLanes(F4(r[1]), F{}) * p.xs + perQuadLanes(F4(r[2]), F{}) * p.ys;
}

// A varying, perspective-correct: (a/w)(x, y) · w.
template <class F> PHONG_ALWAYS_INLINE F varyingAt(const QuadBatch<F>& b, const Pixels<F>& p, int at) {
    return planeAt(b, p, [at](const Interpolants& in) -> const Plane& { return in.attribute[at]; }) * p.w;
}

template <class F> PHONG_ALWAYS_INLINE Vec3<F> vec3At(const QuadBatch<F>& b, const Pixels<F>& p, int at) {
    return {varyingAt(b, p, at), varyingAt(b, p, at + 1), varyingAt(b, p, at + 2)};
}

// Vertex lighting's v_d or v_s — or, on a back face with twoSided, v_dBack or v_sBack.
template <class F>
inline Vec3<F> sideVec3At(const QuadBatch<F>& b, const Pixels<F>& p, bool twoSided, int front, int back) {
    Vec3<F> r;
    F* out[3] = {&r.x, &r.y, &r.z};
    for (int k = 0; k < 3; ++k)
        *out[k] = planeAt(b, p,
                          [&](const Interpolants& in) -> const Plane& {
                              return in.attribute[(twoSided && !in.front ? back : front) + k];
                          }) *
                  p.w;
    return r;
}

// Pixel i of a quad at (x + (i & 1), y + (i >> 1)); float(x) + 1 = float(x + 1) exactly.
inline constexpr float kQuadDx[16] = {0, 1, 0, 1, 0, 1, 0, 1, 0, 1, 0, 1, 0, 1, 0, 1};
inline constexpr float kQuadDy[16] = {0, 0, 1, 1, 0, 0, 1, 1, 0, 0, 1, 1, 0, 0, 1, 1};

template <class F> PHONG_ALWAYS_INLINE Pixels<F> pixelsOf(const QuadBatch<F>& b) {
    Pixels<F> p;
    p.xs = perQuadLanes(F4(_mm_cvtepi32_ps(b.x)), F{}) + load(kQuadDx, F{});
    p.ys = perQuadLanes(F4(_mm_cvtepi32_ps(b.y)), F{}) + load(kQuadDy, F{});
    p.w = lanes<F>(1.0f) / planeAt(b, p, [](const Interpolants& in) -> const Plane& { return in.oneOverW; });
    return p;
}

// texture(map, v_texCoord).rgb: each quad sampled on its own (its own LOD, from the map's size).
template <class F> inline Vec3<F> texel(const MapShading& map, F s, F t) {
    if (!map.texture) return lanes3<F>(map.constant);
    float ss[4 * kQuads<F>], ts[4 * kQuads<F>], r[4 * kQuads<F>], g[4 * kQuads<F>], bl[4 * kQuads<F>];
    store(ss, s);
    store(ts, t);
    for (int q = 0; q < kQuads<F>; ++q) {
        QuadCoords coords;
        std::memcpy(coords.s, ss + 4 * q, sizeof coords.s);
        std::memcpy(coords.t, ts + 4 * q, sizeof coords.t);
#if defined(PHONG_SIMD_AVX2)
        QuadColours c = detail::sampleQuadAvx2(*map.texture, coords);
#else
        QuadColours c = sampleQuad(*map.texture, coords);
#endif
        std::memcpy(r + 4 * q, c.r, sizeof c.r);
        std::memcpy(g + 4 * q, c.g, sizeof c.g);
        std::memcpy(bl + 4 * q, c.b, sizeof c.b);
    }
    return {load(r, F{}), load(g, F{}), load(bl, F{})};
}

#if defined(PHONG_SIMD_AVX512)
// Four quads in one AVX-512 pass: 4 sampleQuadAvx2 calls' texels (sampler_avx512.cpp).
inline Vec3<F16> texel(const MapShading& map, F16 s, F16 t) {
    if (!map.texture) return lanes3<F16>(map.constant);
    alignas(64) float ss[16], ts[16];
    store(ss, s);
    store(ts, t);
    detail::QuadsRgb c;
    detail::sampleQuadsAvx512(*map.texture, ss, ts, c);
    return {load(c.r, F16{}), load(c.g, F16{}), load(c.b, F16{})};
}
#endif

#if defined(PHONG_SIMD_AVX512)
// RGBA8 texels → red, green, blue v · (1/255), as the sampler makes them (sampler.cpp).
PHONG_ALWAYS_INLINE Vec3<F16> texelChannels(__m512i rgba) {
    const __m512 scale = _mm512_set1_ps(static_cast<float>(1.0 / 255.0));
    const __m512i byte = _mm512_set1_epi32(255);
    return {F16(_mm512_mul_ps(_mm512_cvtepi32_ps(_mm512_and_si512(rgba, byte)), scale)),
            F16(_mm512_mul_ps(_mm512_cvtepi32_ps(_mm512_and_si512(_mm512_srli_epi32(rgba, 8), byte)), scale)),
            F16(_mm512_mul_ps(_mm512_cvtepi32_ps(_mm512_and_si512(_mm512_srli_epi32(rgba, 16), byte)), scale))};
}
#endif

// ±1 per quad: −1 where twoSided flips a back face's normal toward the viewer.
template <class F> inline F normalSign(const QuadBatch<F>& b, bool twoSided) {
    if (!twoSided) return lanes<F>(1.0f);
    return perQuadOf(b, [](const Interpolants& in) { return in.front ? 1.0f : -1.0f; });
}

template <class F> inline Vec3<F> flatNormalOf(const QuadBatch<F>& b) {
    return {perQuadOf(b, [](const Interpolants& in) { return in.flatNormal.x; }),
            perQuadOf(b, [](const Interpolants& in) { return in.flatNormal.y; }),
            perQuadOf(b, [](const Interpolants& in) { return in.flatNormal.z; })};
}

// md from the colour map's texel: texel × diffuse (× v_colour, at the pixels `p`, or where null
// at pixelsOf(b) again: bit for bit the same, and cheaper than keeping them).
template <class F>
PHONG_ALWAYS_INLINE Vec3<F> diffuseOf(const ObjectShading& o, const QuadBatch<F>& b, const Pixels<F>* p,
                                      Vec3<F> texel) {
    Vec3<F> md = texel * lanes3<F>(o.material.diffuse);
    if (o.vertexColours) md = md * vec3At(b, p ? *p : pixelsOf(b), varying::colour); // phong.frag: × v_colour
    return md;
}

// md: texture(colourMap, v_texCoord).rgb × diffuse (× v_colour).
template <class F>
PHONG_ALWAYS_INLINE Vec3<F> diffuseColour(const ObjectShading& o, const QuadBatch<F>& b, const Pixels<F>* p, F uvS,
                                          F uvT) {
    return diffuseOf(o, b, p, texel(o.colourMap, uvS, uvT));
}

// Whether a light reads worldPos: a point or spot light, or one that casts a shadow.
inline bool readsWorldPos(const FrameShading& frame) {
    for (const ShadingLight& l : frame.lights)
        if (l.light.type != LightType::Directional || l.shadow) return true;
    return false;
}

// Fragment and Flat shading of N batches of one object, phase by phase: the lights' factors
// that need no map first (the first light's, lightFactors, before any texel), for every batch,
// then the maps and the sums. Their chains of dependent operations (normalize, pow) are then
// side by side in the core's window, each overlapping the others' and the sampler's work,
// instead of one batch's waiting on the next one's sampler. What crosses into the lighting
// model goes through opaque(), as it went through memory when phongTerms was a call of its
// own: no a·b + c contracts across that boundary, and the images stay byte-identical.
template <class F, int N>
PHONG_ALWAYS_INLINE void litColours(const FrameShading& frame, const ObjectShading& o, const QuadBatch<F> (&b)[N],
                                    Vec3<F> (&out)[N]) {
    const Material& mat = o.material;
    const bool any = !frame.lights.empty();
    // One light without a shadow (the chapter's sun): its factors are all the sums need, and
    // n, v and worldPos are not kept from one phase to the next (a store and a load each).
    const bool firstOnly = frame.lights.size() == 1 && !frame.lights[0].shadow;
    const bool world = readsWorldPos(frame);
    Vec3<F> n[N], v[N], worldPos[N];
    quad::LightFactors<F> first[N];
#if defined(PHONG_SIMD_AVX512)
    // With AVX-512 the N batches' texels come from one sampler call (their LOD chains side by
    // side), which reads the coordinates from memory and leaves RGBA8 there: they are stored
    // there once, and each batch's texels read back when its sums need them.
    constexpr bool kPresample = std::is_same_v<F, F16> && N >= 2;
#else
    constexpr bool kPresample = false;
#endif
    alignas(64) float uvMemory[2][kPresample ? 16 * N : 1];
    F uvS[N], uvT[N];
    for (int k = 0; k < N; ++k) {
        const Pixels<F> pk = pixelsOf(b[k]);
        const F s = varyingAt(b[k], pk, varying::uv), t = varyingAt(b[k], pk, varying::uv + 1);
        if constexpr (kPresample)
            store(uvMemory[0] + 16 * k, s), store(uvMemory[1] + 16 * k, t);
        else
            uvS[k] = s, uvT[k] = t;
        Vec3<F> nk = frame.shading == Shading::Flat ? flatNormalOf(b[k]) : normalize(vec3At(b[k], pk, varying::normal));
        nk = opaque(normalSign(b[k], o.twoSided) * nk);
        const Vec3<F> vk = opaque(normalize(vec3At(b[k], pk, varying::view)));
        const Vec3<F> worldPosK = world ? opaque(vec3At(b[k], pk, varying::worldPos)) : lanes3<F>(glm::vec3(0.0f));
        if (any) first[k] = quad::lightFactors(frame.lights[0], nk, vk, worldPosK, mat.shininess, frame.blinn);
        if (!firstOnly) n[k] = nk, v[k] = vk, worldPos[k] = worldPosK;
    }
    [[maybe_unused]] alignas(64) std::uint32_t rgba[kPresample ? 16 * N : 1];
    const bool presampled = kPresample && o.colourMap.texture;
#if defined(PHONG_SIMD_AVX512)
    if constexpr (kPresample)
        if (presampled) detail::sampleSpansRgba8Avx512(*o.colourMap.texture, uvMemory[0], uvMemory[1], N, rgba);
#endif
    for (int k = 0; k < N; ++k) {
        F sk, tk;
        if constexpr (kPresample)
            sk = load(uvMemory[0] + 16 * k, F{}), tk = load(uvMemory[1] + 16 * k, F{});
        else
            sk = uvS[k], tk = uvT[k];
        Vec3<F> md;
#if defined(PHONG_SIMD_AVX512)
        if constexpr (kPresample)
            if (presampled) md = opaque(diffuseOf<F>(o, b[k], nullptr, texelChannels(_mm512_load_si512(rgba + 16 * k))));
#endif
        if (!presampled) md = opaque(diffuseColour<F>(o, b[k], nullptr, sk, tk));
        // The specular and emissive maps are read here only: vertex lighting ignores them.
        const Vec3<F> ms = opaque(texel(o.specularMap, sk, tk).x * lanes3<F>(mat.specular));
        const Vec3<F> me = opaque(texel(o.emissiveMap, sk, tk) * lanes3<F>(mat.emissive));
        quad::SurfaceColours<F> m{md, ms, mat.ambient, me, mat.shininess, frame.blinn};
        quad::Terms<F> t = firstOnly
                               ? quad::firstLightTerms(first[k], m, frame.lights[0])
                               : quad::sumTerms(any ? &first[k] : nullptr, n[k], v[k], worldPos[k], m, frame.lights);
        out[k] = opaque(t.diffuse) + opaque(t.specular) + lanes3<F>(t.ambient) + opaque(t.emissive); // Terms::colour
    }
}

// Vertex and None shading of one batch.
template <class F>
PHONG_ALWAYS_INLINE Vec3<F> unlitColour(const FrameShading& frame, const ObjectShading& o, const QuadBatch<F>& b,
                                        const Pixels<F>& p, F uvS, F uvT) {
    const Vec3<F> md = diffuseColour(o, b, &p, uvS, uvT);
    if (frame.shading == Shading::None) return md;
    Vec3<F> d = sideVec3At(b, p, o.twoSided, varying::d, varying::dBack);
    Vec3<F> s = sideVec3At(b, p, o.twoSided, varying::s, varying::sBack);
#if defined(PHONG_SIMD_AVX512) // GCC fuses d·md + s here as it does in the AVX2 build only when told
    return {_mm512_fmadd_ps(d.x, md.x, s.x), _mm512_fmadd_ps(d.y, md.y, s.y), _mm512_fmadd_ps(d.z, md.z, s.z)};
#else
    return d * md + s; // vertexLitColour
#endif
}

// phong.frag's main() for N batches of quads of one object: the colour of every lane.
template <class F, int N>
PHONG_ALWAYS_INLINE void shadeColours(const FrameShading& frame, const QuadBatch<F> (&b)[N], Vec3<F> (&out)[N]) {
    const ObjectShading& o = frame.objects[b[0].in[0]->object];
    if (frame.shading == Shading::Fragment || frame.shading == Shading::Flat) return litColours(frame, o, b, out);
    for (int k = 0; k < N; ++k) {
        const Pixels<F> p = pixelsOf(b[k]);
        out[k] = unlitColour(frame, o, b[k], p, varyingAt(b[k], p, varying::uv), varyingAt(b[k], p, varying::uv + 1));
    }
}

template <class F> inline Vec3<F> shadeColour(const FrameShading& frame, const QuadBatch<F>& b) {
    const QuadBatch<F> one[1] = {b};
    Vec3<F> out[1];
    shadeColours(frame, one, out);
    return out[0];
}

// The same, per quad.
template <class F> inline void shadeQuads(const FrameShading& frame, const QuadBatch<F>& b, QuadColour out[kQuads<F>]) {
    const Vec3<F> colour = shadeColour(frame, b);
    float r[4 * kQuads<F>], g[4 * kQuads<F>], bl[4 * kQuads<F>];
    store(r, colour.x);
    store(g, colour.y);
    store(bl, colour.z);
    for (int q = 0; q < kQuads<F>; ++q)
        out[q] = {_mm_loadu_ps(r + 4 * q), _mm_loadu_ps(g + 4 * q), _mm_loadu_ps(bl + 4 * q)};
}

} // namespace PHONG_SIMD_ISA
} // namespace fragment

// fragment_stage_avx2.cpp: shadeQuads for two quads of one object with AVX2 and FMA. Call only
// where avx2Available().
void shadeQuadPairAvx2(const FrameShading& frame, const FragmentStage::Interpolants* const in[2], const int x[2],
                       const int y[2], QuadColour out[2]);

// fragment_stage_avx512.cpp: shadeQuads for the first `count` (1 to 8) quads of `jobs`, all of
// one object, with AVX-512 in batches of 4 (a short batch repeats its first quad; two batches
// shaded side by side, shadeColours), stored straight into the framebuffer in the pixels of
// each job's lane mask (framebuffer.hpp's storeQuad, with the same float → unorm8
// conversion). Call only where avx512Available().
void shadeStoreQuadsAvx512(const FrameShading& frame, const FragmentStage::QuadJob jobs[8], int count,
                           const Framebuffer& fb);
// Packed fragments (PackedFragments, fragment_stage.hpp), AVX-512 only. packsAvx512: whether the
// object's quads go that way (Fragment, Flat or None shading, every map a texture the packed
// sampler serves or none). packQuadsAvx512: interpolates the first `count` (1 to 8) jobs, all of
// that object, packs their covered pixels and shades and stores every full pair of 16-lane rows,
// into the image, or with `msaaList` (--msaa 4) into that colour list at 4 · job.pair + pixel;
// pixels of another object or for another target still waiting are shaded first. drainPackedAvx512: shades and stores
// what is left (at the end of a tile, or of an --msaa 4 list).
bool packsAvx512(const FrameShading& frame, std::uint16_t object);
void packQuadsAvx512(const FrameShading& frame, const FragmentStage::QuadJob jobs[8], int count,
                     PackedFragments& packed, const Framebuffer& fb, std::uint32_t* msaaList = nullptr);
void drainPackedAvx512(const FrameShading& frame, PackedFragments& packed);
// The same colours returned instead of stored (issue 17, MSAA's quad list): rgba[4q + i] =
// pixel i of quad q (storeQuad's lane order), RGBA8 with alpha 255, all 4 pixels of each quad.
void shadeQuadsAvx512(const FrameShading& frame, const FragmentStage::QuadJob jobs[4], int count,
                      std::uint32_t rgba[16]);
// The 8·count × 2 pixels from (x, y) (x, y even), all of them covered by `in`'s triangle:
// spans of 8×2, each shaded as 4 quads by shadeStoreQuadsAvx512's code, up to kSpansAtOnce
// of them together (shadeColours), and stored straight into the framebuffer.
inline constexpr int kSpansAtOnce = 4;
// The first `quads` (1 to 32) quads of the row pair (row0, row1: a tile's id rows) into `out`.
void classifyRowPairAvx512(const std::uint32_t* row0, const std::uint32_t* row1, int quads, RowPairQuads& out);
void shadeSpansAvx512(const FrameShading& frame, const FragmentStage::Interpolants& in, int x, int y, int count,
                      const Framebuffer& fb);

} // namespace phong::soft
