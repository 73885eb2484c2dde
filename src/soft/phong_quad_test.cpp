// The four-wide Phong model agrees with phong.hpp lane by lane, and its pow is accurate.
#include "soft/phong_quad.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

namespace phong::soft {
namespace {

float lane(simd::F4 v, int i) {
    alignas(16) float f[4];
    _mm_store_ps(f, v);
    return f[i];
}

// For every result an 8-bit channel can show (≥ 1e-4): float rounding of sh·log2(x) alone
// costs ~6e-8·|log2 result| relative, so ~1e-6 is what float exp2∘log2 (and llvmpipe's pow) gives.
TEST(PhongQuad, PowMatchesStdPowToAMillionth) {
    std::mt19937 rng(1);
    std::uniform_real_distribution<float> x(0.0f, 1.0f), sh(0.5f, 200.0f);
    for (int n = 0; n < 20000; ++n) {
        float xs[4] = {x(rng), x(rng), x(rng) * 1e-3f, 1.0f}, e = sh(rng);
        simd::F4 r = simd::powPositive(_mm_loadu_ps(xs), e);
        for (int i = 0; i < 4; ++i) {
            float want = std::pow(xs[i], e);
            if (want < 1e-4f) continue;
            ASSERT_NEAR(lane(r, i), want, 2e-6f * want) << xs[i] << "^" << e;
        }
    }
    EXPECT_EQ(lane(simd::powPositive(simd::splat(0.0f), 3.0f), 0), 0.0f);
}

// A whole shininess 1..256 (the default 3, most MTL files' Ns) is raised by multiplication:
// within n − 1 roundings of x^n (double precision's pow as the truth) — and exactly x·x·x for
// the default 3, so it is that path that ran.
TEST(PhongQuad, WholeShininessIsRaisedByMultiplication) {
    EXPECT_TRUE(simd::wholeExponent(3.0f));
    EXPECT_TRUE(simd::wholeExponent(256.0f));
    EXPECT_FALSE(simd::wholeExponent(3.5f));
    EXPECT_FALSE(simd::wholeExponent(0.5f));
    EXPECT_FALSE(simd::wholeExponent(257.0f));
    std::mt19937 rng(3);
    std::uniform_real_distribution<float> x(0.0f, 1.0f);
    for (int n = 1; n <= 256; ++n)
        for (int k = 0; k < 200; ++k) {
            float xs[4] = {x(rng), x(rng), x(rng) * 1e-3f, 1.0f};
            simd::F4 r = simd::powPositive(_mm_loadu_ps(xs), float(n));
            for (int i = 0; i < 4; ++i) {
                const double want = std::pow(double(xs[i]), double(n));
                if (want < 1e-30) continue; // underflow: a float below 2^-100 shows as 0 in any channel
                ASSERT_NEAR(lane(r, i), want, std::max(n - 1, 1) * 6e-8 * want) << xs[i] << "^" << n;
            }
        }
    const float a = 0.7071f;
    EXPECT_EQ(lane(simd::powPositive(simd::splat(a), 3.0f), 0), a * a * a);
    EXPECT_EQ(lane(simd::powPositive(simd::splat(0.0f), 7.0f), 0), 0.0f);
}

// Where x^sh would underflow, pow gives 2⁻¹⁰⁰ (invisible in any channel) instead of a denormal
// float, whose products cost this CPU a slow path each: both ways of raising, and 0 stays 0.
TEST(PhongQuad, PowNeverGoesBelowTwoToTheMinus100ButForZero) {
    for (float sh : {128.0f, 256.0f, 127.5f, 3.0f, 40.25f})
        for (float x : {1e-30f, 1e-10f, 0.01f, 0.1f, 0.5f}) {
            const float got = lane(simd::powPositive(simd::splat(x), sh), 0);
            const double want = std::pow(double(x), double(sh));
            EXPECT_GE(got, simd::kPowFloor) << x << "^" << sh;
            if (want >= 1e-29) {
                EXPECT_NEAR(got, want, 2e-5 * want) << x << "^" << sh;
            } else {
                EXPECT_LT(got, 1e-29f) << x << "^" << sh;
            }
        }
    EXPECT_EQ(lane(simd::powPositive(simd::splat(0.0f), 128.0f), 0), 0.0f);
    EXPECT_EQ(lane(simd::powPositive(simd::splat(0.0f), 127.5f), 0), 0.0f);
}

TEST(PhongQuad, TermsEqualThePhongModelForEveryLightType) {
    std::mt19937 rng(2);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    auto randomUnit = [&] { return glm::normalize(glm::vec3(u(rng), u(rng), u(rng)) + glm::vec3(0, 0, 0.01f)); };
    std::vector<Light> lights(3);
    lights[0].direction = {0.3f, 1.0f, 0.5f};
    lights[1].type = LightType::Point;
    lights[1].position = {5, 8, 3};
    lights[1].attenuation = {1.0f, 0.05f, 0.01f};
    lights[2].type = LightType::Spot;
    lights[2].position = {0, 10, 0};
    lights[2].cosInner = 0.95f, lights[2].cosOuter = 0.5f;
    std::vector<ShadingLight> shadingLights;
    for (const Light& l : lights) shadingLights.push_back({l, glm::normalize(l.direction), glm::normalize(l.spotDirection)});
    for (int n = 0; n < 2000; ++n) {
        glm::vec3 nn = randomUnit(), v = randomUnit(), p = 5.0f * glm::vec3(u(rng), u(rng), u(rng));
        shading::SurfaceColours m{glm::vec3(0.7f, 0.5f, 0.3f), glm::vec3(0.9f), glm::vec3(0.2f), glm::vec3(0.05f), 7.0f};
        glm::vec3 want = shading::phongTerms(nn, v, p, m, lights).colour();
        quad::SurfaceColours<simd::F4> mq{simd::splat(m.md), simd::splat(m.ms), m.ma, simd::splat(m.me), m.sh};
        simd::V3 got = quad::phongTerms(simd::splat(nn), simd::splat(v), simd::splat(p), mq, shadingLights).colour();
        for (int i = 0; i < 4; ++i) {
            ASSERT_NEAR(lane(got.x, i), want.x, 1e-5f * (1.0f + want.x));
            ASSERT_NEAR(lane(got.y, i), want.y, 1e-5f * (1.0f + want.y));
            ASSERT_NEAR(lane(got.z, i), want.z, 1e-5f * (1.0f + want.z));
        }
    }
}

} // namespace
} // namespace phong::soft
