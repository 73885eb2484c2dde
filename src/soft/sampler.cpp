// Sampler, portable part: the rules llvmpipe follows for RGBA8 textures, the quad LOD, the mip
// pair selection, and a one-pixel-at-a-time implementation of the filtering.
//
// Consumes: Texture levels (RGBA8, row 0 = t 0), the 4 (s, t) of a quad.
// Produces: QuadColours (unorm8 / 255), bit-identical to what llvmpipe's texture() returns.
//
// [SECTION] What llvmpipe (Mesa 22.3, gallivm) does — read from the source, own words here.
//
// Path. lp_build_sample_soa_code (lp_bld_sample_soa.c) takes the AoS path ("use_aos") when the
// format fits unorm8 (RGBA8 does), the wrap modes are simple (REPEAT, CLAMP_TO_EDGE:
// lp_is_simple_wrap_mode), no shadow compare and no anisotropy. GALLIVM_PERF's defaults
// (lp_bld_init.c, lp_bld_perf_flags) leave "rho_approx" and "brilinear" OFF, so the exact
// rho and the plain linear mip filter are used. Implicit-LOD texture() in a fragment shader
// gets one LOD per 2×2 quad (num_lods = num_quads).
//
// LOD (lp_bld_sample.c: lp_build_rho, lp_build_lod_selector; lp_bld_quad.c:
// lp_build_packed_ddx_ddy_twocoord). Differences inside the quad: ds/dx = s[1] − s[0],
// ds/dy = s[2] − s[0] (same for t). Scaled by the level-0 size (first_level = 0) and squared:
//     rho² = max((w·ds/dx)² + (h·dt/dx)², (w·ds/dy)² + (h·dt/dy)²)      (float32, this order)
// then lod = 0.5 · fast_log2(rho²), where lp_build_fast_log2 is the piece-wise linear
//     fast_log2(x) = (exponent(x) − 1) + mantissa(x),  mantissa in [1, 2)
// (exact at powers of two: 2 texels/pixel → lod 1; rho² = 6 → 1.25, not log2(6)/2 = 1.29).
// No lod bias or min/max lod clamp is applied with GL's default sampler state.
// Mip pair (lp_build_ifloor_fract, lp_build_linear_mip_levels): level0 = floor(lod),
// level1 = level0 + 1, frac = lod − floor(lod); level0 < 0 → both 0, frac 0 (this is the
// magnification case: min and mag filters are both LINEAR, so lp_build_sample_aos never
// switches filters); level0 ≥ last → both last, frac 0. Weight (lp_build_sample_mipmap, AoS):
// trunc(frac·256) (FPToSI); the second level is only fetched when the weight is > 0.
//
// Texel coordinates, linear (lp_bld_sample_aos.c: lp_build_sample_image_linear,
// lp_build_sample_wrap_linear_int, lp_build_coord_repeat_npot_linear_int): in 24.8 fixed point,
//     c = iround(s · float(w << 8)) − 128,  i = c >> 8 (arithmetic),  weight = c & 255
// iround is cvtps2dq (round to nearest even; out-of-range and NaN give INT_MIN, which then
// wraps deterministically). REPEAT with power-of-two level-0 width: i0 = i & (w−1),
// i1 = (i+1) & (w−1). REPEAT otherwise: c = iround(fract(s)·w·256) − 128 with
// fract(s) = s − floor(s), i0 = c >> 8, negative → w−1, then min(i0, w−1); i1 = i0+1, or 0
// when i0 = w−1. CLAMP_TO_EDGE: i0 = clamp(i, 0, w−1), i1 = clamp(i+1, 0, w−1). Same for t
// with the height. The pot/npot choice is made from level 0's size for every level
// (lp_sampler_static_texture_state: pot_width, pot_height).
// Nearest (lp_build_sample_image_nearest, lp_build_sample_wrap_nearest_int):
// i = ifloor(s·w) (cvttps2dq of floor); pot REPEAT i & (w−1); npot REPEAT
// itrunc(fract_safe(s)·w) with fract_safe = min(fract, 1 − 2^−24), NaN → 1 − 2^−24; CLAMP clamps.
//
// Lerps (lp_bld_arit.c: lp_build_lerp, lp_build_lerp_simple with LP_BLD_LERP_PRESCALED_WEIGHTS,
// lp_build_lerp_2d): on 8-bit values widened to 16 bits, with SSSE3 pmulhrsw(w, (b−a)<<7),
// which is exactly a + (((b − a)·w + 128) >> 8). Bilinear: across (s weight) on both rows,
// then down (t weight), each result back to 8 bits; the mip blend is one more lerp of the two
// levels' 8-bit results with the mip weight.
// Output (lp_bld_format_soa.c: lp_build_rgba8_to_fi32_soa → lp_build_unsigned_norm_to_float):
// float(v) · float(1/255) — a multiply, not a division, so we do the same.
//
// Not replicated: llvmpipe's "linear" rasterizer fast path (lp_linear*.c), which only runs
// for simple shaders without depth test — phong's lit shaders never take it.
//
// Checked against the real thing (Mesa 22.3.6 llvmpipe, LLVM 15, AVX2, surfaceless EGL): a
// scratch harness drew one triangle into RGBA32F targets writing texture(tex, uv) and uv,
// then fed each 2×2 quad's uv to sampleQuad. 4 texture sizes (64×32, 37×23, 128×128, 5×3)
// × REPEAT/CLAMP_TO_EDGE × the three filters, LOD −6..7, coordinates up to ±1e7, Inf and
// NaN: 0 differing floats in 75 M pixels. Two things the harness taught, for the callers:
// - The sampler must be declared `highp sampler2D` in GLSL ES: with the default (lowp)
//   Mesa 22.3 rounds texture()'s result to fp16 (83/255 comes back as 82.987/255).
// - Quads cut by a triangle edge: llvmpipe evaluates all 4 pixels (helpers too) from the
//   current triangle's plane equations, and the LOD comes from those values. Feeding it
//   another triangle's values for the same pixels flips about 1 weight in 400 000.

#include "soft/sampler.hpp"
#include "soft/sampler_lod.hpp"

#include <climits>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>

namespace phong::soft {

namespace {

using lod::isPowerOfTwo;
using lod::truncToInt;
using lod::wrapAdd;

constexpr float kInv255 = static_cast<float>(1.0 / 255.0); // lp_build_unsigned_norm_to_float's scale
constexpr float kMaxFract = 1.0f - 1.0f / 16777216.0f;     // clamp_fract in lp_bld_arit.c


// x86 cvtps2dq under the default MXCSR: round to nearest even; NaN and out-of-range → INT_MIN.
std::int32_t roundToInt(float x) {
    if (!(x >= -2147483648.0f && x < 2147483648.0f)) return INT32_MIN;
    return static_cast<std::int32_t>(std::nearbyint(x));
}

struct Axis {
    int i0, i1, weight;
};

// One axis of a bilinear footprint: lp_build_sample_image_linear + lp_build_sample_wrap_linear_int.
Axis linearAxis(float s, int size, bool basePot, Wrap wrap) {
    const int last = size - 1;
    if (wrap == Wrap::Repeat && !basePot) { // lp_build_coord_repeat_npot_linear_int
        const float f = s - std::floor(s);
        const std::int32_t c = wrapAdd(roundToInt(f * static_cast<float>(size) * 256.0f), -128);
        int i0 = c >> 8;
        if (i0 < 0) i0 = last;
        i0 = std::min(i0, last);
        return {i0, i0 != last ? i0 + 1 : 0, c & 255};
    }
    const std::int32_t c = wrapAdd(roundToInt(s * static_cast<float>(size << 8)), -128);
    const int i = c >> 8; // at most 2^23, so i + 1 cannot overflow
    if (wrap == Wrap::Repeat) return {i & last, (i + 1) & last, c & 255};
    return {std::clamp(i, 0, last), std::clamp(i + 1, 0, last), c & 255};
}

// lp_build_sample_image_nearest + lp_build_sample_wrap_nearest_int.
int nearestAxis(float s, int size, bool basePot, Wrap wrap) {
    const int last = size - 1;
    if (wrap == Wrap::Repeat && !basePot) {
        float f = s - std::floor(s);
        f = f < kMaxFract ? f : kMaxFract; // NaN → the clamp value, like minps with NaN first
        return std::clamp(truncToInt(f * static_cast<float>(size)), 0, last);
    }
    const int i = truncToInt(std::floor(s * static_cast<float>(size)));
    return wrap == Wrap::Repeat ? (i & last) : std::clamp(i, 0, last);
}

struct Rgba8 {
    int c[4];
};

Rgba8 texel(const Image& level, int x, int y) {
    const std::uint8_t* p = level.at(x, y);
    return {{p[0], p[1], p[2], p[3]}};
}

Rgba8 lerp(const Rgba8& a, const Rgba8& b, int w) {
    Rgba8 r;
    for (int k = 0; k < 4; ++k) r.c[k] = detail::lerp8(a.c[k], b.c[k], w);
    return r;
}

Rgba8 bilinear(const Texture& tex, int level, float s, float t) {
    const Image& img = tex.levels[std::size_t(level)];
    const Axis x = linearAxis(s, img.width, isPowerOfTwo(tex.width()), tex.wrap);
    const Axis y = linearAxis(t, img.height, isPowerOfTwo(tex.height()), tex.wrap);
    const Rgba8 top = lerp(texel(img, x.i0, y.i0), texel(img, x.i1, y.i0), x.weight);
    const Rgba8 bottom = lerp(texel(img, x.i0, y.i1), texel(img, x.i1, y.i1), x.weight);
    return lerp(top, bottom, y.weight);
}

Rgba8 nearest(const Texture& tex, float s, float t) {
    const Image& img = tex.levels[0];
    return texel(img, nearestAxis(s, img.width, isPowerOfTwo(img.width), tex.wrap),
                 nearestAxis(t, img.height, isPowerOfTwo(img.height), tex.wrap));
}

void store(QuadColours& out, int pixel, const Rgba8& v) {
    out.r[pixel] = static_cast<float>(v.c[0]) * kInv255;
    out.g[pixel] = static_cast<float>(v.c[1]) * kInv255;
    out.b[pixel] = static_cast<float>(v.c[2]) * kInv255;
    out.a[pixel] = static_cast<float>(v.c[3]) * kInv255;
}

} // namespace

float quadLod(const Texture& texture, const QuadCoords& q) { return lod::quadLod(texture, q); }

MipBlend mipBlend(float lod, int levelCount) { return lod::mipBlend(lod, levelCount); }

namespace detail {

QuadColours sampleQuadScalar(const Texture& texture, const QuadCoords& q) {
    QuadColours out{};
    if (texture.levels.empty() || texture.levels[0].empty()) return out; // unbound: zeros
    if (texture.filter == Filter::Nearest) {
        for (int p = 0; p < 4; ++p) store(out, p, nearest(texture, q.s[p], q.t[p]));
        return out;
    }
    MipBlend mip;
    if (texture.filter == Filter::Trilinear) mip = mipBlend(quadLod(texture, q), int(texture.levels.size()));
    for (int p = 0; p < 4; ++p) {
        Rgba8 c = bilinear(texture, mip.level0, q.s[p], q.t[p]);
        if (mip.weight > 0) c = lerp(c, bilinear(texture, mip.level1, q.s[p], q.t[p]), mip.weight);
        store(out, p, c);
    }
    return out;
}

} // namespace detail

QuadColours sampleQuad(const Texture& texture, const QuadCoords& coords) {
#if defined(__SSE2__)
    if (texture.filter != Filter::Nearest && !texture.levels.empty() && !texture.levels[0].empty())
        return detail::sampleQuadSse2(texture, coords);
#endif
    return detail::sampleQuadScalar(texture, coords);
}

} // namespace phong::soft
