// Fragment stage, AVX-512 part: the fragment shader (fragment_shader.hpp) four quads at a
// time, in 16-wide vectors, and spans: 8×2 pixels one triangle covers, up to kSpansAtOnce side
// by side shaded together (fragment_shader.hpp: shadeColours), stored without masks. This file
// alone is compiled with the AVX-512 flags, -mfma and -ffp-contract=fast (CMakeLists.txt), as
// the AVX2 build is: the same expressions fuse the same way, so every lane equals the AVX2
// build's bit for bit (SoftRenderer.Avx512AndAvx2ImagesAreByteIdentical). fragment_stage.cpp
// calls it only where avx512Available().
//
// Consumes: up to four quads of one object (QuadJobs: Interpolants, position, lane mask), or
//           a row of 8×2-pixel spans of one triangle.
// Produces: their RGBA8 pixels in the framebuffer (framebuffer.cpp's conversion: clamp, × 255,
//           round to nearest even, alpha 255), quads through masked stores of their lanes.
#include "soft/fragment_shader.hpp"
#include "soft/sampler_mip_avx512.hpp"

#if !defined(PHONG_SIMD_AVX512)
#error "fragment_stage_avx512.cpp must be compiled with -mavx512f -mavx512dq -mavx512bw -mavx512vl -mfma"
#endif

namespace phong::soft {

namespace {

__m512i unorm8(simd::F16 c) { return _mm512_cvtps_epi32(simd::clamp(c, 0.0f, 1.0f) * simd::lanes<simd::F16>(255.0f)); }

// Colours as RGBA8, alpha 255: lane 4q + i = pixel i of quad q.
__m512i rgba8(const simd::Vec3<simd::F16>& c) {
    __m512i rgba = _mm512_or_si512(unorm8(c.x), _mm512_slli_epi32(unorm8(c.y), 8));
    rgba = _mm512_or_si512(rgba, _mm512_slli_epi32(unorm8(c.z), 16));
    return _mm512_or_si512(rgba, _mm512_set1_epi32(std::int32_t(0xFF000000u)));
}

// The batch's colours as RGBA8.
__m512i shadeRgba8(const FrameShading& frame, const fragment::QuadBatch<simd::F16>& batch) {
    return rgba8(fragment::shadeColour(frame, batch));
}

// The first `count` jobs as one batch, a short one filled with copies of its first quad.
fragment::QuadBatch<simd::F16> batchOf(const FragmentStage::QuadJob jobs[4], int count) {
    const FragmentStage::QuadJob& j0 = jobs[0];
    const FragmentStage::QuadJob& j1 = jobs[count > 1 ? 1 : 0];
    const FragmentStage::QuadJob& j2 = jobs[count > 2 ? 2 : 0];
    const FragmentStage::QuadJob& j3 = jobs[count > 3 ? 3 : 0];
    return {{j0.in, j1.in, j2.in, j3.in},
            _mm_setr_epi32(j0.x, j1.x, j2.x, j3.x),
            _mm_setr_epi32(j0.y, j1.y, j2.y, j3.y),
            j1.in == j0.in && j2.in == j0.in && j3.in == j0.in};
}

} // namespace

void shadeQuadsAvx512(const FrameShading& frame, const FragmentStage::QuadJob jobs[4], int count,
                      std::uint32_t rgba[16]) {
    _mm512_storeu_si512(rgba, shadeRgba8(frame, batchOf(jobs, count)));
}

namespace {

// A batch's 16 pixels (RGBA8) into the lanes of its first `count` jobs.
void storeJobs(__m512i pixels16, const FragmentStage::QuadJob jobs[4], int count, const Framebuffer& fb) {
    alignas(64) std::uint32_t rgba[16];
    _mm512_store_si512(rgba, pixels16);
    Image& img = *fb.image;
    for (int q = 0; q < count; ++q) {
        // Masked stores write only the quad's lanes (and nothing past an odd-sized image's
        // last column or row), without reading the pixels around them.
        const FragmentStage::QuadJob& job = jobs[q];
        unsigned m = job.lanes;
        if (job.x + 1 >= img.width) m &= ~0xAu;
        if (job.y + 1 >= img.height) m &= ~0xCu;
        const __m128i pixels = _mm_load_si128(reinterpret_cast<const __m128i*>(rgba + 4 * q));
        if (m & 3u) _mm_mask_storeu_epi32(img.at(job.x, img.height - 1 - job.y), __mmask8(m & 3u), pixels);
        if (m & 12u)
            _mm_mask_storeu_epi32(img.at(job.x, img.height - 2 - job.y), __mmask8((m >> 2) & 3u),
                                  _mm_srli_si128(pixels, 8));
    }
}

} // namespace

namespace {

PHONG_ALWAYS_INLINE fragment::QuadBatch<simd::F16> spanBatch(const FragmentStage::Interpolants& in, int x, int y) {
    return {{&in, &in, &in, &in}, _mm_setr_epi32(x, x + 2, x + 4, x + 6), _mm_set1_epi32(y), true};
}

// The span's 16 pixels (RGBA8) into its 8×2 pixels from (x, y).
PHONG_ALWAYS_INLINE void storeSpan(__m512i rgba, int x, int y, const Framebuffer& fb) {
    // Lanes are quad pixels (x, y), (x+1, y), (x, y+1), (x+1, y+1) of 4 quads: rows apart.
    rgba = _mm512_permutexvar_epi32(_mm512_setr_epi32(0, 1, 4, 5, 8, 9, 12, 13, 2, 3, 6, 7, 10, 11, 14, 15), rgba);
    Image& img = *fb.image;
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(img.at(x, img.height - 1 - y)), _mm512_castsi512_si256(rgba));
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(img.at(x, img.height - 2 - y)), _mm512_extracti64x4_epi64(rgba, 1));
}

// Shading::None of a colour map whose factor is white, without vertex colours: md = texel × 1
// is the pixel's colour, which the framebuffer's conversion turns back into the texel's 8-bit
// channels unchanged, so the sampler's RGBA8 goes to the image as it is.
bool texelIsPixel(const FrameShading& frame, const ObjectShading& o) {
    return frame.shading == Shading::None && o.colourMap.texture && !o.vertexColours &&
           o.material.diffuse == glm::vec3(1.0f);
}

// The N batches' texture coordinates, as shadeColours computes them, into s and t.
template <int N>
PHONG_ALWAYS_INLINE void spanCoordinates(const fragment::QuadBatch<simd::F16> batch[N], float s[16 * N],
                                         float t[16 * N]) {
    static_assert(N <= detail::kMaxSpanBatches);
    for (int k = 0; k < N; ++k) {
        const fragment::Pixels<simd::F16> p = fragment::pixelsOf(batch[k]);
        simd::store(s + 16 * k, fragment::varyingAt(batch[k], p, varying::uv));
        simd::store(t + 16 * k, fragment::varyingAt(batch[k], p, varying::uv + 1));
    }
}

// The N batches' texels into rgba.
template <int N>
void spanTexels(const Texture& map, const fragment::QuadBatch<simd::F16> batch[N], std::uint32_t rgba[16 * N]) {
    alignas(64) float s[16 * N], t[16 * N];
    spanCoordinates<N>(batch, s, t);
    detail::sampleSpansRgba8Avx512(map, s, t, N, rgba);
}

template <int N>
void shadeSpans(const FrameShading& frame, const FragmentStage::Interpolants& in, int x, int y, const Framebuffer& fb) {
    fragment::QuadBatch<simd::F16> batch[N];
    for (int k = 0; k < N; ++k) batch[k] = spanBatch(in, x + 8 * k, y);
    const ObjectShading& o = frame.objects[in.object];
    if (texelIsPixel(frame, o)) { // the sampler stores them itself: no trip through an array
        alignas(64) float s[16 * N], t[16 * N];
        spanCoordinates<N>(batch, s, t);
        Image& img = *fb.image;
        detail::sampleSpansToRowsAvx512(*o.colourMap.texture, s, t, N, img.at(x, img.height - 1 - y),
                                        img.at(x, img.height - 2 - y));
        return;
    }
    simd::Vec3<simd::F16> c[N];
    fragment::shadeColours(frame, batch, c);
    for (int k = 0; k < N; ++k) storeSpan(rgba8(c[k]), x + 8 * k, y, fb);
}

} // namespace

void shadeStoreQuadsAvx512(const FrameShading& frame, const FragmentStage::QuadJob jobs[8], int count,
                           const Framebuffer& fb) {
    const ObjectShading& o = frame.objects[jobs[0].in->object];
    if (texelIsPixel(frame, o)) { // the sampler's RGBA8 as it is, as the spans' (shadeSpans)
        alignas(64) std::uint32_t rgba[32];
        if (count <= 4) {
            const fragment::QuadBatch<simd::F16> batch[1] = {batchOf(jobs, count)};
            spanTexels<1>(*o.colourMap.texture, batch, rgba);
            return storeJobs(_mm512_load_si512(rgba), jobs, count, fb);
        }
        const fragment::QuadBatch<simd::F16> batch[2] = {batchOf(jobs, 4), batchOf(jobs + 4, count - 4)};
        spanTexels<2>(*o.colourMap.texture, batch, rgba);
        storeJobs(_mm512_load_si512(rgba), jobs, 4, fb);
        return storeJobs(_mm512_load_si512(rgba + 16), jobs + 4, count - 4, fb);
    }
    if (count <= 4) return storeJobs(shadeRgba8(frame, batchOf(jobs, count)), jobs, count, fb);
    // Two batches side by side: each one's chains (normalize, pow, the sampler) overlap the
    // other's, as the spans' do (shadeSpans).
    const fragment::QuadBatch<simd::F16> batch[2] = {batchOf(jobs, 4), batchOf(jobs + 4, count - 4)};
    simd::Vec3<simd::F16> c[2];
    fragment::shadeColours(frame, batch, c);
    storeJobs(rgba8(c[0]), jobs, 4, fb);
    storeJobs(rgba8(c[1]), jobs + 4, count - 4, fb);
}

void shadeSpansAvx512(const FrameShading& frame, const FragmentStage::Interpolants& in, int x, int y, int count,
                      const Framebuffer& fb) {
    for (; count >= kSpansAtOnce; count -= kSpansAtOnce, x += 8 * kSpansAtOnce)
        shadeSpans<kSpansAtOnce>(frame, in, x, y, fb);
    if (count >= 2) shadeSpans<2>(frame, in, x, y, fb), count -= 2, x += 16;
    if (count) shadeSpans<1>(frame, in, x, y, fb);
}

// ---- Packed fragments (PackedFragments, fragment_stage.hpp) ----------------------------------

namespace {

using simd::F16;
using simd::Vec3;
using Packed = PackedFragments;
enum : int { kS = 0, kT = 1, kN = 2, kV = 5, kWorld = 8, kColour = 11 };

bool lit(const FrameShading& frame) { return frame.shading == Shading::Fragment || frame.shading == Shading::Flat; }

const MapShading& mapOf(const ObjectShading& o, int m) {
    return m == 0 ? o.colourMap : m == 1 ? o.specularMap : o.emissiveMap;
}

// The lanes of a batch's mask, in order, then copies of the first (so that a short row's
// spare lanes hold a real pixel's values): one compress of the lane numbers, then a permute
// per value, where a compress of each value costs some nine times its permute here.
struct Packing {
    __m512i order;
    explicit Packing(__mmask16 mask)
        : order(_mm512_mask_compress_epi32(_mm512_set1_epi32(__builtin_ctz(mask)), mask,
                                           _mm512_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15))) {}
};

// The packed lanes stored from `at` (16 values written).
void packTo(float* at, const Packing& k, F16 v) { _mm512_storeu_ps(at, _mm512_permutexvar_ps(k.order, v)); }
void packTo(std::int32_t* at, const Packing& k, __m512i v) {
    _mm512_storeu_si512(at, _mm512_permutexvar_epi32(k.order, v));
}
void packTo(float* const at[3], int offset, const Packing& k, const Vec3<F16>& v) {
    packTo(at[0] + offset, k, v.x), packTo(at[1] + offset, k, v.y), packTo(at[2] + offset, k, v.z);
}

Vec3<F16> loadVec3(const Packed& p, int value, int row) {
    return {simd::load(p.value[value] + 16 * row, F16{}), simd::load(p.value[value + 1] + 16 * row, F16{}),
            simd::load(p.value[value + 2] + 16 * row, F16{})};
}

// texture(map, v_texCoord).rgb of packed row `row`, each lane at its quad's mip (the quad's
// texel(), fragment_shader.hpp).
Vec3<F16> packedTexel(const MapShading& map, int m, const Packed& p, int row) {
    if (!map.texture) return simd::lanes3<F16>(map.constant);
    detail::QuadsRgb c;
    detail::sampleLanesAvx512(*map.texture, p.value[kS] + 16 * row, p.value[kT] + 16 * row, p.level[m] + 16 * row,
                              p.weight[m] + 16 * row, c);
    return {simd::load(c.r, F16{}), simd::load(c.g, F16{}), simd::load(c.b, F16{})};
}

// md of a packed row from its colour-map texel: diffuseOf (fragment_shader.hpp).
Vec3<F16> packedDiffuseOf(const ObjectShading& o, const Packed& p, int row, Vec3<F16> texel) {
    Vec3<F16> md = texel * simd::lanes3<F16>(o.material.diffuse);
    if (o.vertexColours) md = md * loadVec3(p, kColour, row);
    return md;
}

// md of a packed row: diffuseColour (fragment_shader.hpp).
Vec3<F16> packedDiffuse(const ObjectShading& o, const Packed& p, int row) {
    return packedDiffuseOf(o, p, row, packedTexel(o.colourMap, 0, p, row));
}

// litColours (fragment_shader.hpp) of N packed rows: the same phases, the same operations on
// each lane. n arrives with normalSign applied before normalize (−x · s = −(x · s) exactly).
template <int N>
PHONG_ALWAYS_INLINE void packedLitColours(const FrameShading& frame, const ObjectShading& o, const Packed& p,
                                          Vec3<F16> (&out)[N]) {
    const Material& mat = o.material;
    const bool any = !frame.lights.empty();
    const bool firstOnly = frame.lights.size() == 1 && !frame.lights[0].shadow;
    const bool world = fragment::readsWorldPos(frame);
    Vec3<F16> n[N], v[N], worldPos[N];
    quad::LightFactors<F16> first[N];
    for (int k = 0; k < N; ++k) {
        Vec3<F16> nk = loadVec3(p, kN, k);
        if (frame.shading != Shading::Flat) nk = simd::normalize(nk);
        nk = simd::opaque(nk);
        const Vec3<F16> vk = simd::opaque(simd::normalize(loadVec3(p, kV, k)));
        const Vec3<F16> worldPosK = world ? simd::opaque(loadVec3(p, kWorld, k)) : simd::lanes3<F16>(glm::vec3(0.0f));
        if (any) first[k] = quad::lightFactors(frame.lights[0], nk, vk, worldPosK, mat.shininess, frame.blinn);
        if (!firstOnly) n[k] = nk, v[k] = vk, worldPos[k] = worldPosK;
    }
    alignas(64) std::uint32_t rgba[16 * N]; // the texels, read back where each row's sums need them
    if (o.colourMap.texture)
        detail::sampleLaneRowsRgba8Avx512(*o.colourMap.texture, p.value[kS], p.value[kT], p.level[0], p.weight[0], N,
                                          rgba);
    for (int k = 0; k < N; ++k) {
        const Vec3<F16> md = simd::opaque(packedDiffuseOf(o, p, k,
                                                          o.colourMap.texture
                                                              ? fragment::texelChannels(_mm512_load_si512(rgba + 16 * k))
                                                              : simd::lanes3<F16>(o.colourMap.constant)));
        const Vec3<F16> ms = simd::opaque(packedTexel(o.specularMap, 1, p, k).x * simd::lanes3<F16>(mat.specular));
        const Vec3<F16> me = simd::opaque(packedTexel(o.emissiveMap, 2, p, k) * simd::lanes3<F16>(mat.emissive));
        quad::SurfaceColours<F16> m{md, ms, mat.ambient, me, mat.shininess, frame.blinn};
        quad::Terms<F16> t = firstOnly
                                 ? quad::firstLightTerms(first[k], m, frame.lights[0])
                                 : quad::sumTerms(any ? &first[k] : nullptr, n[k], v[k], worldPos[k], m, frame.lights);
        out[k] = simd::opaque(t.diffuse) + simd::opaque(t.specular) + simd::lanes3<F16>(t.ambient) +
                 simd::opaque(t.emissive);
    }
}

// Lanes [0, count) of a packed row's RGBA8 into their places.
void storePacked(__m512i rgba, const std::int32_t* pixel, int count, std::uint32_t* target) {
    alignas(64) std::uint32_t c[16];
    _mm512_store_si512(c, rgba);
    for (int i = 0; i < count; ++i) target[pixel[i]] = c[i];
}

// Shades rows [0, N) of the packed pixels, `count` of them (16 · (N − 1) < count ≤ 16 · N).
template <int N> void shadePacked(const FrameShading& frame, Packed& p, int count) {
    const ObjectShading& o = frame.objects[p.object];
    if (texelIsPixel(frame, o)) {
        alignas(64) std::uint32_t rgba[16 * N];
        detail::sampleLaneRowsRgba8Avx512(*o.colourMap.texture, p.value[kS], p.value[kT], p.level[0], p.weight[0], N,
                                          rgba);
        for (int k = 0; k < N; ++k)
            storePacked(_mm512_load_si512(rgba + 16 * k), p.pixel + 16 * k, std::min(count - 16 * k, 16), p.target);
        return;
    }
    Vec3<F16> c[N];
    if (lit(frame))
        packedLitColours<N>(frame, o, p, c);
    else
        for (int k = 0; k < N; ++k) c[k] = packedDiffuse(o, p, k); // Shading::None: unlitColour
    for (int k = 0; k < N; ++k) storePacked(rgba8(c[k]), p.pixel + 16 * k, std::min(count - 16 * k, 16), p.target);
}

// Shades every pixel waiting.
void drain(const FrameShading& frame, Packed& p) {
    if (p.count > 16)
        shadePacked<2>(frame, p, p.count);
    else if (p.count > 0)
        shadePacked<1>(frame, p, p.count);
    p.count = 0;
}

// Moves pixels [from, count) to the front: of the rows packBatch fills for this object and
// shading only (each row one 16-lane load and store, and the packed rows cost the most stores
// of the packed path).
void shiftDown(const FrameShading& frame, const ObjectShading& o, Packed& p, int from) {
    const int left = p.count - from; // < 16
    auto shift = [from](auto* row) { _mm512_storeu_si512(row, _mm512_loadu_si512(row + from)); };
    shift(p.value[kS]), shift(p.value[kT]), shift(p.pixel);
    if (lit(frame))
        for (int r = kN; r < kWorld; ++r) shift(p.value[r]);
    if (lit(frame) && fragment::readsWorldPos(frame))
        for (int r = kWorld; r < kWorld + 3; ++r) shift(p.value[r]);
    if (o.vertexColours)
        for (int r = kColour; r < kColour + 3; ++r) shift(p.value[r]);
    for (int m = 0; m < (lit(frame) ? 3 : 1); ++m)
        if (mapOf(o, m).texture) shift(p.level[m]), shift(p.weight[m]);
    p.count = left;
}

// Packs the covered pixels of up to 4 jobs (one batch): into the image `img`, or, where it is
// null, into the --msaa 4 colour list (whose resolve stores only the pixels inside the image).
void packBatch(const FrameShading& frame, const ObjectShading& o, const FragmentStage::QuadJob* jobs, int count,
               Packed& p, const Image* img) {
    unsigned mask = 0;
    for (int q = 0; q < count; ++q) {
        unsigned m = jobs[q].lanes; // nothing past an odd-sized image's last column or row
        if (img && jobs[q].x + 1 >= img->width) m &= ~0xAu;
        if (img && jobs[q].y + 1 >= img->height) m &= ~0xCu;
        mask |= m << (4 * q);
    }
    if (!mask) return;
    const Packing lanes{__mmask16(mask)};
    const int at = p.count;
    const fragment::QuadBatch<F16> b = batchOf(jobs, count);
    const fragment::Pixels<F16> px = fragment::pixelsOf(b);
    const F16 s = fragment::varyingAt(b, px, varying::uv), t = fragment::varyingAt(b, px, varying::uv + 1);
    packTo(p.value[kS] + at, lanes, s);
    packTo(p.value[kT] + at, lanes, t);
    const bool isLit = lit(frame);
    float* const n[3] = {p.value[kN], p.value[kN + 1], p.value[kN + 2]};
    float* const v[3] = {p.value[kV], p.value[kV + 1], p.value[kV + 2]};
    float* const w[3] = {p.value[kWorld], p.value[kWorld + 1], p.value[kWorld + 2]};
    float* const c[3] = {p.value[kColour], p.value[kColour + 1], p.value[kColour + 2]};
    if (isLit) {
        Vec3<F16> normal =
            frame.shading == Shading::Flat ? fragment::flatNormalOf(b) : fragment::vec3At(b, px, varying::normal);
        if (o.twoSided) normal = fragment::normalSign(b, true) * normal;
        packTo(n, at, lanes, normal);
        packTo(v, at, lanes, fragment::vec3At(b, px, varying::view));
        if (fragment::readsWorldPos(frame)) packTo(w, at, lanes, fragment::vec3At(b, px, varying::worldPos));
    }
    if (o.vertexColours) packTo(c, at, lanes, fragment::vec3At(b, px, varying::colour));
    // Pixel i of quad q is (x + (i & 1), y + (i >> 1)) in GL window coordinates; rows of the
    // Image go top first.
    const __m512i perQuad = _mm512_setr_epi32(0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2, 2, 3, 3, 3, 3);
    const __m512i x = _mm512_add_epi32(_mm512_permutexvar_epi32(perQuad, _mm512_castsi128_si512(b.x)),
                                       _mm512_setr_epi32(0, 1, 0, 1, 0, 1, 0, 1, 0, 1, 0, 1, 0, 1, 0, 1));
    const __m512i y = _mm512_add_epi32(_mm512_permutexvar_epi32(perQuad, _mm512_castsi128_si512(b.y)),
                                       _mm512_setr_epi32(0, 0, 1, 1, 0, 0, 1, 1, 0, 0, 1, 1, 0, 0, 1, 1));
    if (!img) { // --msaa 4: pair q's pixel i at 4 · pair + i of the colour list
        const FragmentStage::QuadJob& j1 = jobs[count > 1 ? 1 : 0];
        const FragmentStage::QuadJob& j2 = jobs[count > 2 ? 2 : 0];
        const FragmentStage::QuadJob& j3 = jobs[count > 3 ? 3 : 0];
        const __m512i pair = _mm512_permutexvar_epi32(
            perQuad, _mm512_castsi128_si512(_mm_setr_epi32(jobs[0].pair, j1.pair, j2.pair, j3.pair)));
        packTo(p.pixel + at, lanes,
               _mm512_add_epi32(_mm512_slli_epi32(pair, 2), _mm512_setr_epi32(0, 1, 2, 3, 0, 1, 2, 3, 0, 1, 2, 3, 0,
                                                                               1, 2, 3)));
    } else {
        const __m512i row = _mm512_sub_epi32(_mm512_set1_epi32(img->height - 1), y);
        packTo(p.pixel + at, lanes, _mm512_add_epi32(_mm512_mullo_epi32(row, _mm512_set1_epi32(img->width)), x));
    }
    // The maps' mip levels, permuted as the lanes were packed, straight to their rows.
    for (int m = 0; m < (isLit ? 3 : 1); ++m)
        if (const Texture* texture = mapOf(o, m).texture) {
            // Inline in this FMA-contracted file: sampler_mip_avx512.hpp keeps the LOD's products
            // unfused, so the bits are the sampler's (FragmentStageAvx512.PackedLodIsTheSamplersBitForBit).
            const detail::filter16::MipLanes mip = detail::filter16::quadMipLanes(*texture, s, t);
            _mm512_storeu_si512(p.level[m] + at, _mm512_permutexvar_epi32(lanes.order, mip.level0));
            _mm512_storeu_si512(p.weight[m] + at, _mm512_permutexvar_epi32(lanes.order, mip.weight));
        }
    p.count += __builtin_popcount(mask);
}

} // namespace

// Each quad's two ids of a row as one 64-bit lane: 8 quads a vector.
void classifyRowPairAvx512(const std::uint32_t* row0, const std::uint32_t* row1, int quads, RowPairQuads& out) {
    std::uint32_t empty = 0, uniform = 0;
    for (int q = 0; q < quads; q += 8) {
        const __mmask8 in = __mmask8(quads - q >= 8 ? 0xFF : (1u << (quads - q)) - 1u);
        const __m512i top = _mm512_maskz_loadu_epi64(in, row0 + 2 * q),
                      bottom = _mm512_maskz_loadu_epi64(in, row1 + 2 * q);
        // One id in all 4 pixels: the rows equal, and each row's two ids (its 32-bit halves).
        const __mmask8 one =
            _mm512_mask_cmpeq_epi64_mask(_mm512_cmpeq_epi64_mask(top, bottom), top, _mm512_rol_epi64(top, 32)) &
            _mm512_test_epi64_mask(top, top);
        const __m512i any = _mm512_or_si512(top, bottom);
        empty |= std::uint32_t(_mm512_mask_testn_epi64_mask(in, any, any)) << q;
        uniform |= std::uint32_t(one) << q;
        _mm256_store_si256(reinterpret_cast<__m256i*>(out.id + q), _mm512_maskz_cvtepi64_epi32(one, top));
    }
    out.empty = empty, out.uniform = uniform;
}

void packedQuadMipForTesting(const Texture& texture, const float* s, const float* t, std::int32_t level0[16],
                             std::int32_t weight[16]) {
    const detail::filter16::MipLanes mip =
        detail::filter16::quadMipLanes(texture, _mm512_loadu_ps(s), _mm512_loadu_ps(t));
    _mm512_storeu_si512(level0, mip.level0);
    _mm512_storeu_si512(weight, mip.weight);
}

bool packsAvx512(const FrameShading& frame, std::uint16_t object) {
    if (frame.shading == Shading::Vertex) return false;
    const ObjectShading& o = frame.objects[object];
    for (int m = 0; m < 3; ++m)
        if (const Texture* texture = mapOf(o, m).texture; texture && !detail::packedLanesServe(*texture)) return false;
    return true;
}

void packQuadsAvx512(const FrameShading& frame, const FragmentStage::QuadJob jobs[8], int count,
                     PackedFragments& packed, const Framebuffer& fb, std::uint32_t* msaaList) {
    const std::uint16_t object = jobs[0].in->object;
    std::uint32_t* target = msaaList ? msaaList : reinterpret_cast<std::uint32_t*>(fb.image->pixels.data());
    if (packed.count && (packed.object != object || packed.target != target)) drain(frame, packed);
    packed.object = object;
    packed.target = target;
    const ObjectShading& o = frame.objects[object];
    for (int first = 0; first < count; first += 4) {
        packBatch(frame, o, jobs + first, std::min(count - first, 4), packed, msaaList ? nullptr : fb.image);
        if (packed.count >= 32) {
            shadePacked<2>(frame, packed, 32);
            shiftDown(frame, o, packed, 32);
        }
    }
}

void drainPackedAvx512(const FrameShading& frame, PackedFragments& packed) {
    drain(frame, packed);
}

} // namespace phong::soft
