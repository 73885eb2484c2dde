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

} // namespace

void runVertexStageAvx2(const Mesh& mesh, const VertexUniforms& u, std::size_t begin, std::size_t end,
                        VertexBuffer& out) {
    const bool hasUv = mesh.uvs.size() == mesh.positions.size();
    for (std::size_t i = begin; i + 8 <= end; i += 8) {
        alignas(32) float in[8][8] = {}; // position xyz, normal xyz, uv
        for (int t = 0; t < 8; ++t) {
            const glm::vec3& p = mesh.positions[i + std::size_t(t)];
            const glm::vec3& n = mesh.normals[i + std::size_t(t)];
            in[0][t] = p.x, in[1][t] = p.y, in[2][t] = p.z, in[3][t] = n.x, in[4][t] = n.y, in[5][t] = n.z;
            if (hasUv) in[6][t] = mesh.uvs[i + std::size_t(t)].x, in[7][t] = mesh.uvs[i + std::size_t(t)].y;
        }
        const V4 position{_mm256_load_ps(in[0]), _mm256_load_ps(in[1]), _mm256_load_ps(in[2]), splat(1.0f)};
        const V4 world = mul(u.worldMat, position);
        const V4 clip = mul(u.projMat, mul(u.viewMat, world));
        const V3 normal = mul(u.normalMat, V3{_mm256_load_ps(in[3]), _mm256_load_ps(in[4]), _mm256_load_ps(in[5])});
        const V3 view =
            normalize(V3{_mm256_sub_ps(splat(u.eyePos.x), world.x), _mm256_sub_ps(splat(u.eyePos.y), world.y),
                         _mm256_sub_ps(splat(u.eyePos.z), world.z)});
        const __m256i mask = clipMask(clip);
        const __m256 inside = _mm256_castsi256_ps(_mm256_cmpeq_epi32(mask, _mm256_setzero_si256()));
        const V4 vp = viewport(clip, u.width, u.height);
        // Where clipMask ≠ 0 the window coordinates are (0, 0, 0, 0), as in the scalar loop.
        const V4 window{_mm256_and_ps(inside, vp.x), _mm256_and_ps(inside, vp.y), _mm256_and_ps(inside, vp.z),
                        _mm256_and_ps(inside, vp.w)};

        // Back to one vertex at a time: gl_Position and window (8 floats), then the varyings
        // in their order (v_worldPos, v_normal, v_view, v_texCoord).
        alignas(32) float o[19][8];
        const V4* fours[2] = {&clip, &window};
        for (int k = 0; k < 2; ++k) {
            _mm256_store_ps(o[4 * k], fours[k]->x), _mm256_store_ps(o[4 * k + 1], fours[k]->y);
            _mm256_store_ps(o[4 * k + 2], fours[k]->z), _mm256_store_ps(o[4 * k + 3], fours[k]->w);
        }
        const V3 threes[3] = {{world.x, world.y, world.z}, normal, view};
        for (int k = 0; k < 3; ++k) {
            _mm256_store_ps(o[8 + 3 * k], threes[k].x), _mm256_store_ps(o[9 + 3 * k], threes[k].y);
            _mm256_store_ps(o[10 + 3 * k], threes[k].z);
        }
        _mm256_store_ps(o[17], _mm256_load_ps(in[6])), _mm256_store_ps(o[18], _mm256_load_ps(in[7]));
        alignas(32) std::uint32_t masks[8];
        _mm256_store_si256(reinterpret_cast<__m256i*>(masks), mask);
        for (int t = 0; t < 8; ++t) {
            VertexPosition& p = out.positions[i + std::size_t(t)];
            p.clip = {o[0][t], o[1][t], o[2][t], o[3][t]};
            p.window = {o[4][t], o[5][t], o[6][t], o[7][t]};
            p.clipMask = masks[t];
            float* v = out.varyingsOf(i + std::size_t(t));
            for (int k = 0; k < 11; ++k) v[k] = o[8 + k][t]; // worldPos, normal, view, uv: varying order
        }
    }
}

} // namespace phong::soft
