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
    return {{j0.in, j1.in, j2.in, j3.in}, _mm_setr_epi32(j0.x, j1.x, j2.x, j3.x), _mm_setr_epi32(j0.y, j1.y, j2.y, j3.y),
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

fragment::QuadBatch<simd::F16> spanBatch(const FragmentStage::Interpolants& in, int x, int y) {
    return {{&in, &in, &in, &in}, _mm_setr_epi32(x, x + 2, x + 4, x + 6), _mm_set1_epi32(y), true};
}

// The span's 16 pixels (RGBA8) into its 8×2 pixels from (x, y).
void storeSpan(__m512i rgba, int x, int y, const Framebuffer& fb) {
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

// The N spans' texels, as shadeColours computes their texture coordinates, into rgba.
template <int N>
void spanTexels(const Texture& map, const fragment::QuadBatch<simd::F16> batch[N], std::uint32_t rgba[16 * N]) {
    static_assert(N <= detail::kMaxSpanBatches);
    alignas(64) float s[16 * N], t[16 * N];
    for (int k = 0; k < N; ++k) {
        const fragment::Pixels<simd::F16> p = fragment::pixelsOf(batch[k]);
        simd::store(s + 16 * k, fragment::varyingAt(batch[k], p, varying::uv));
        simd::store(t + 16 * k, fragment::varyingAt(batch[k], p, varying::uv + 1));
    }
    detail::sampleSpansRgba8Avx512(map, s, t, N, rgba);
}

template <int N>
void shadeSpans(const FrameShading& frame, const FragmentStage::Interpolants& in, int x, int y, const Framebuffer& fb) {
    fragment::QuadBatch<simd::F16> batch[N];
    for (int k = 0; k < N; ++k) batch[k] = spanBatch(in, x + 8 * k, y);
    const ObjectShading& o = frame.objects[in.object];
    if (texelIsPixel(frame, o)) {
        alignas(64) std::uint32_t rgba[16 * N];
        spanTexels<N>(*o.colourMap.texture, batch, rgba);
        for (int k = 0; k < N; ++k) storeSpan(_mm512_load_si512(rgba + 16 * k), x + 8 * k, y, fb);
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

} // namespace phong::soft
