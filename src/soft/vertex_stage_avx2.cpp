// Vertex stage, AVX2 part: phong.vert for 8 vertices at once, one per lane, for every
// shading but Shading::Vertex (whose per-vertex lighting stays in vertex_stage.cpp).
// Compiled alone with -mavx2 -mfma -ffp-contract=off: nothing is fused except where the
// scalar code fuses too (the viewport's fma on an FMA host); vertex_stage.cpp calls it only
// where avx2Available().
//
// Consumes: vertices [begin, end) of a mesh (positions, normals, uvs) and the uniforms.
// Produces: the same VertexPositions and varyings as the scalar loop, bit for bit: each lane
//           runs the same float operations in the same order — mat × vec as a left fold of
//           columns, normalize as v · (1 / sqrt(dot(v, v))) with dot summed left to right.
#include "soft/vertex_stage.hpp"

#if !defined(__AVX2__) || !defined(__FMA__)
#error "vertex_stage_avx2.cpp must be compiled with -mavx2 -mfma"
#endif

#include <immintrin.h>

#include <cstddef>

namespace phong::soft {

namespace {

struct V4 {
    __m256 x, y, z, w;
};
struct V3 {
    __m256 x, y, z;
};

__m256 splat(float v) { return _mm256_set1_ps(v); }

// ((c0·x + c1·y) + c2·z) + c3·w, per row: the scalar mul's left fold of columns.
V4 mul(const glm::mat4& m, const V4& v) {
    __m256 r[4];
    for (int row = 0; row < 4; ++row) {
        __m256 acc = _mm256_mul_ps(splat(m[0][row]), v.x);
        acc = _mm256_add_ps(acc, _mm256_mul_ps(splat(m[1][row]), v.y));
        acc = _mm256_add_ps(acc, _mm256_mul_ps(splat(m[2][row]), v.z));
        r[row] = _mm256_add_ps(acc, _mm256_mul_ps(splat(m[3][row]), v.w));
    }
    return {r[0], r[1], r[2], r[3]};
}

V3 mul(const glm::mat3& m, const V3& v) {
    __m256 r[3];
    for (int row = 0; row < 3; ++row) {
        __m256 acc = _mm256_mul_ps(splat(m[0][row]), v.x);
        acc = _mm256_add_ps(acc, _mm256_mul_ps(splat(m[1][row]), v.y));
        r[row] = _mm256_add_ps(acc, _mm256_mul_ps(splat(m[2][row]), v.z));
    }
    return {r[0], r[1], r[2]};
}

// glm::normalize: v · inversesqrt(dot(v, v)), inversesqrt(x) = 1 / sqrt(x).
V3 normalize(const V3& v) {
    const __m256 dot =
        _mm256_add_ps(_mm256_add_ps(_mm256_mul_ps(v.x, v.x), _mm256_mul_ps(v.y, v.y)), _mm256_mul_ps(v.z, v.z));
    const __m256 inv = _mm256_div_ps(splat(1.0f), _mm256_sqrt_ps(dot));
    return {_mm256_mul_ps(v.x, inv), _mm256_mul_ps(v.y, inv), _mm256_mul_ps(v.z, inv)};
}

__m256 greater(__m256 a, __m256 b) { return _mm256_cmp_ps(a, b, _CMP_GT_OQ); }
__m256 negate(__m256 a) { return _mm256_xor_ps(a, splat(-0.0f)); }
__m256i bit(__m256 mask, int shift) {
    return _mm256_and_si256(_mm256_castps_si256(mask), _mm256_set1_epi32(std::int32_t(1u << shift)));
}
__m256 isFinite(__m256 a) { return _mm256_cmp_ps(_mm256_andnot_ps(splat(-0.0f), a), splat(INFINITY), _CMP_LT_OQ); }

// clipMask (vertex_stage.cpp) per lane, kNonFinite included.
__m256i clipMask(const V4& c) {
    __m256i m = _mm256_or_si256(bit(greater(c.x, c.w), 0), bit(greater(negate(c.x), c.w), 1));
    m = _mm256_or_si256(m, _mm256_or_si256(bit(greater(c.y, c.w), 2), bit(greater(negate(c.y), c.w), 3)));
    m = _mm256_or_si256(m, _mm256_or_si256(bit(greater(negate(c.z), c.w), 4), bit(greater(c.z, c.w), 5)));
    const __m256 finite =
        _mm256_and_ps(_mm256_and_ps(isFinite(c.x), isFinite(c.y)), _mm256_and_ps(isFinite(c.z), isFinite(c.w)));
    return _mm256_or_si256(
        m, _mm256_andnot_si256(_mm256_castps_si256(finite), _mm256_set1_epi32(std::int32_t(kNonFinite))));
}

// viewport (vertex_stage.cpp) on an FMA host: fma(coord · (1/w), scale, translate).
V4 viewport(const V4& c, int width, int height) {
    const __m256 sx = splat(float(width) * 0.5f), sy = splat(float(height) * 0.5f), half = splat(0.5f);
    const __m256 oow = _mm256_div_ps(splat(1.0f), c.w);
    return {_mm256_fmadd_ps(_mm256_mul_ps(c.x, oow), sx, sx), _mm256_fmadd_ps(_mm256_mul_ps(c.y, oow), sy, sy),
            _mm256_fmadd_ps(_mm256_mul_ps(c.z, oow), half, half), oow};
}

// 8 glm::vec3 from `p` (24 floats) as x, y and z of 8 lanes: two-source shuffles of the
// 128-bit pieces, none of the scalar loads and stores of a copy through an array.
V3 loadVec3s(const float* p) {
    const __m256 m03 = _mm256_insertf128_ps(_mm256_castps128_ps256(_mm_loadu_ps(p)), _mm_loadu_ps(p + 12), 1);
    const __m256 m14 = _mm256_insertf128_ps(_mm256_castps128_ps256(_mm_loadu_ps(p + 4)), _mm_loadu_ps(p + 16), 1);
    const __m256 m25 = _mm256_insertf128_ps(_mm256_castps128_ps256(_mm_loadu_ps(p + 8)), _mm_loadu_ps(p + 20), 1);
    const __m256 xy = _mm256_shuffle_ps(m14, m25, _MM_SHUFFLE(2, 1, 3, 2));
    const __m256 yz = _mm256_shuffle_ps(m03, m14, _MM_SHUFFLE(1, 0, 2, 1));
    return {_mm256_shuffle_ps(m03, xy, _MM_SHUFFLE(2, 0, 3, 0)), _mm256_shuffle_ps(yz, xy, _MM_SHUFFLE(3, 1, 2, 0)),
            _mm256_shuffle_ps(yz, m25, _MM_SHUFFLE(3, 0, 3, 1))};
}

// 8 glm::vec2 from `p` (16 floats) as the x and y of 8 lanes.
void loadVec2s(const float* p, __m256& x, __m256& y) {
    const __m256 lo = _mm256_loadu_ps(p), hi = _mm256_loadu_ps(p + 8);
    // Within each 128-bit half: lanes 0, 1 from lo, 2, 3 from hi; then the 64-bit pieces in order.
    x = _mm256_castpd_ps(_mm256_permute4x64_pd(_mm256_castps_pd(_mm256_shuffle_ps(lo, hi, _MM_SHUFFLE(2, 0, 2, 0))),
                                               _MM_SHUFFLE(3, 1, 2, 0)));
    y = _mm256_castpd_ps(_mm256_permute4x64_pd(_mm256_castps_pd(_mm256_shuffle_ps(lo, hi, _MM_SHUFFLE(3, 1, 3, 1))),
                                               _MM_SHUFFLE(3, 1, 2, 0)));
}

// rows[k] lane t → rows[t] lane k: 8 values of 8 lanes, one vector per lane after.
void transpose8(__m256 rows[8]) {
    __m256 t[8], u[8];
    for (int k = 0; k < 8; k += 2) {
        t[k] = _mm256_unpacklo_ps(rows[k], rows[k + 1]);
        t[k + 1] = _mm256_unpackhi_ps(rows[k], rows[k + 1]);
    }
    for (int k = 0; k < 8; k += 4) {
        u[k] = _mm256_shuffle_ps(t[k], t[k + 2], _MM_SHUFFLE(1, 0, 1, 0));
        u[k + 1] = _mm256_shuffle_ps(t[k], t[k + 2], _MM_SHUFFLE(3, 2, 3, 2));
        u[k + 2] = _mm256_shuffle_ps(t[k + 1], t[k + 3], _MM_SHUFFLE(1, 0, 1, 0));
        u[k + 3] = _mm256_shuffle_ps(t[k + 1], t[k + 3], _MM_SHUFFLE(3, 2, 3, 2));
    }
    for (int k = 0; k < 4; ++k) {
        rows[k] = _mm256_permute2f128_ps(u[k], u[k + 4], 0x20);
        rows[k + 4] = _mm256_permute2f128_ps(u[k], u[k + 4], 0x31);
    }
}

// rows[k] lane t for k < 3 → the first 3 lanes of quads[t]: the last 3 varyings of 8 vertices.
void transpose3(const __m256 rows[3], __m128 quads[8]) {
    const __m256 zero = _mm256_setzero_ps();
    const __m256 t0 = _mm256_unpacklo_ps(rows[0], rows[1]), t1 = _mm256_unpackhi_ps(rows[0], rows[1]);
    const __m256 t2 = _mm256_unpacklo_ps(rows[2], zero), t3 = _mm256_unpackhi_ps(rows[2], zero);
    const __m256 c[4] = {_mm256_shuffle_ps(t0, t2, _MM_SHUFFLE(1, 0, 1, 0)),
                         _mm256_shuffle_ps(t0, t2, _MM_SHUFFLE(3, 2, 3, 2)),
                         _mm256_shuffle_ps(t1, t3, _MM_SHUFFLE(1, 0, 1, 0)),
                         _mm256_shuffle_ps(t1, t3, _MM_SHUFFLE(3, 2, 3, 2))};
    for (int k = 0; k < 4; ++k) quads[k] = _mm256_castps256_ps128(c[k]), quads[k + 4] = _mm256_extractf128_ps(c[k], 1);
}

} // namespace

void runVertexStageAvx2(const Mesh& mesh, const VertexUniforms& u, std::size_t begin, std::size_t end,
                        VertexBuffer& out) {
    static_assert(sizeof(glm::vec3) == 12 && sizeof(glm::vec2) == 8 && sizeof(VertexPosition) == 36 &&
                  offsetof(VertexPosition, window) == 16);
    const bool hasUv = mesh.uvs.size() == mesh.positions.size();
    const __m128i firstThree = _mm_setr_epi32(-1, -1, -1, 0);
    for (std::size_t i = begin; i + 8 <= end; i += 8) {
        const V3 p = loadVec3s(&mesh.positions[i].x), n = loadVec3s(&mesh.normals[i].x);
        __m256 uvS = _mm256_setzero_ps(), uvT = _mm256_setzero_ps();
        if (hasUv) loadVec2s(&mesh.uvs[i].x, uvS, uvT);
        const V4 position{p.x, p.y, p.z, splat(1.0f)};
        const V4 world = mul(u.worldMat, position);
        const V4 clip = mul(u.projMat, mul(u.viewMat, world));
        const V3 normal = mul(u.normalMat, n);
        const V3 view =
            normalize(V3{_mm256_sub_ps(splat(u.eyePos.x), world.x), _mm256_sub_ps(splat(u.eyePos.y), world.y),
                         _mm256_sub_ps(splat(u.eyePos.z), world.z)});
        const __m256i mask = clipMask(clip);
        const __m256 inside = _mm256_castsi256_ps(_mm256_cmpeq_epi32(mask, _mm256_setzero_si256()));
        const V4 vp = viewport(clip, u.width, u.height);
        // Where clipMask ≠ 0 the window coordinates are (0, 0, 0, 0), as in the scalar loop.
        const V4 window{_mm256_and_ps(inside, vp.x), _mm256_and_ps(inside, vp.y), _mm256_and_ps(inside, vp.z),
                        _mm256_and_ps(inside, vp.w)};

        // Back to one vertex at a time, transposed in registers: gl_Position and window (8
        // floats, then clipMask), and the varyings in their order (v_worldPos, v_normal,
        // v_view, v_texCoord: 8, then 3 through a mask that leaves the next ones alone).
        __m256 positions[8] = {clip.x, clip.y, clip.z, clip.w, window.x, window.y, window.z, window.w};
        __m256 varyings[8] = {world.x, world.y, world.z, normal.x, normal.y, normal.z, view.x, view.y};
        const __m256 rest[3] = {view.z, uvS, uvT};
        __m128 last[8];
        transpose8(positions);
        transpose8(varyings);
        transpose3(rest, last);
        alignas(32) std::uint32_t masks[8];
        _mm256_store_si256(reinterpret_cast<__m256i*>(masks), mask);
        for (int t = 0; t < 8; ++t) {
            VertexPosition& record = out.positions[i + std::size_t(t)];
            _mm256_storeu_ps(&record.clip.x, positions[t]); // clip, then window: the struct's first 32 bytes
            record.clipMask = masks[t];
            float* v = out.varyingsOf(i + std::size_t(t));
            _mm256_storeu_ps(v, varyings[t]);
            _mm_maskstore_ps(v + 8, firstThree, last[t]);
        }
    }
}

} // namespace phong::soft
