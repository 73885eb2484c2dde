// The four Phong terms against values computed by hand from the chapter's formulas.
#include "shading/phong.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>

namespace phong::shading {
namespace {

constexpr float kEps = 1e-6f;

void expectVec(vec3 actual, vec3 expected, float eps = kEps) {
    EXPECT_NEAR(actual.x, expected.x, eps);
    EXPECT_NEAR(actual.y, expected.y, eps);
    EXPECT_NEAR(actual.z, expected.z, eps);
}

Light sun(vec3 toLight) {
    Light l;
    l.direction = toLight;
    return l;
}

TEST(PhongTerms, ReflectionMirrorsTheLightAboutTheNormal) {
    // n = +y, l = (1,1,0)/√2 → r = 2n(n·l) − l = (−1,1,0)/√2
    vec3 l = glm::normalize(vec3(1, 1, 0));
    expectVec(reflectToLight(vec3(0, 1, 0), l), glm::normalize(vec3(-1, 1, 0)));
}

TEST(PhongTerms, DiffuseIsLambertTimesLightTimesMaterial) {
    // n·l = cos 60° = 0.5; sd = 0.9 → 0.45 ⊗ md (0.8, 0.4, 0.2) = (0.36, 0.18, 0.09)
    vec3 n(0, 1, 0), l(std::sin(glm::radians(60.0f)), 0.5f, 0);
    SurfaceColours m;
    m.md = vec3(0.8f, 0.4f, 0.2f);
    Terms t = lightTerms(n, vec3(0, 1, 0), vec3(0), m, sun(l));
    expectVec(t.diffuse, vec3(0.36f, 0.18f, 0.09f));
}

TEST(PhongTerms, DiffuseIsZeroBehindTheSurface) {
    Terms t = lightTerms(vec3(0, 1, 0), vec3(0, 1, 0), vec3(0), SurfaceColours{}, sun(vec3(0, -1, 0)));
    expectVec(t.diffuse, vec3(0));
}

TEST(PhongTerms, SpecularIsRDotVToTheShininess) {
    // l = (1,1,0)/√2, n = +y, so r = (−1,1,0)/√2. v at 30° from r in the xy plane:
    // r·v = cos 30° = 0.8660254; sh = 3 → 0.6495191; ss = 1, ms = (0.5, 0.5, 0.5) → 0.3247595
    vec3 r = glm::normalize(vec3(-1, 1, 0));
    float a = glm::radians(135.0f - 30.0f);
    vec3 v(std::cos(a), std::sin(a), 0);
    ASSERT_NEAR(glm::dot(r, v), 0.8660254f, kEps);
    SurfaceColours m;
    m.ms = vec3(0.5f);
    m.sh = 3.0f;
    Terms t = lightTerms(vec3(0, 1, 0), v, vec3(0), m, sun(vec3(1, 1, 0)));
    expectVec(t.specular, vec3(0.3247595f));
}

TEST(PhongTerms, SpecularIsNotGatedByNDotL) {
    // The chapter's formula is literal: a light just below the horizon still gives r·v > 0.
    vec3 l = glm::normalize(vec3(1, -0.1f, 0));
    vec3 n(0, 1, 0);
    vec3 r = reflectToLight(n, l);
    Terms t = lightTerms(n, r, vec3(0), SurfaceColours{}, sun(l));
    expectVec(t.diffuse, vec3(0));
    expectVec(t.specular, vec3(1.0f), 1e-5f);
}

TEST(PhongTerms, AmbientAndEmissiveAreIndependentOfGeometry) {
    SurfaceColours m;
    m.ma = vec3(0.5f, 0.25f, 1.0f);
    m.me = vec3(0.1f, 0.2f, 0.3f);
    Light light = sun(vec3(0, -1, 0));
    light.ambient = vec3(0.2f, 0.4f, 0.6f);
    std::array<Light, 1> lights{light};
    Terms t = phongTerms(vec3(0, 1, 0), vec3(0, 1, 0), vec3(0), m, lights);
    expectVec(t.ambient, vec3(0.1f, 0.1f, 0.6f));
    expectVec(t.emissive, vec3(0.1f, 0.2f, 0.3f));
    expectVec(t.colour(), t.diffuse + t.specular + vec3(0.1f, 0.1f, 0.6f) + vec3(0.1f, 0.2f, 0.3f));
}

TEST(PhongTerms, TheChaptersDefaultsAtTheBrightestPoint) {
    // n = v = l = (1,1,1)/√3: n·l = 1, r = l, r·v = 1. Defaults sd 0.9, ss 1, sa 0.2, md 1,
    // ms 1, ma 0.2, me 0: colour = 0.9 + 1 + 0.04 = 1.94 per channel, clamped to 255.
    vec3 n = glm::normalize(vec3(1));
    std::array<Light, 1> lights{Light{}};
    Terms t = phongTerms(n, n, vec3(0), SurfaceColours{}, lights);
    expectVec(t.colour(), vec3(1.94f), 1e-5f);
    EXPECT_EQ(toUnorm8(t.colour().r), 255);
}

TEST(PhongTerms, EmissiveIsAddedOnceForSeveralLights) {
    SurfaceColours m;
    m.me = vec3(0.25f);
    std::array<Light, 3> lights{sun(vec3(0, 1, 0)), sun(vec3(1, 0, 0)), sun(vec3(0, 0, 1))};
    Terms t = phongTerms(vec3(0, 1, 0), vec3(0, 0, 1), vec3(0), m, lights);
    expectVec(t.emissive, vec3(0.25f));
    expectVec(t.ambient, 3.0f * vec3(0.2f) * m.ma);
}

TEST(PhongTerms, PointLightAttenuatesDiffuseAndSpecularOnly) {
    // Light 10 units above; kc 1, kl 0.1, kq 0.01 → 1/(1 + 1 + 1) = 1/3 on diffuse.
    Light point;
    point.type = LightType::Point;
    point.position = vec3(0, 10, 0);
    point.attenuation = vec3(1.0f, 0.1f, 0.01f);
    Terms t = lightTerms(vec3(0, 1, 0), vec3(0, 1, 0), vec3(0), SurfaceColours{}, point);
    expectVec(t.diffuse, vec3(0.9f / 3.0f));
    expectVec(t.specular, vec3(1.0f / 3.0f));
    expectVec(t.ambient, vec3(0.04f));
}

TEST(PhongTerms, SpotLightFallsOffBetweenItsCones) {
    Light spot;
    spot.type = LightType::Spot;
    spot.position = vec3(0, 10, 0);
    spot.spotDirection = vec3(0, -1, 0);
    spot.cosInner = std::cos(glm::radians(10.0f));
    spot.cosOuter = std::cos(glm::radians(30.0f));
    SurfaceColours m;
    auto diffuseAt = [&](float x) { return lightTerms(vec3(0, 1, 0), vec3(0, 1, 0), vec3(x, 0, 0), m, spot).diffuse.x; };
    EXPECT_GT(diffuseAt(0.0f), 0.0f);                                      // inside the inner cone
    EXPECT_EQ(diffuseAt(10.0f * std::tan(glm::radians(40.0f))), 0.0f);     // outside the outer cone
    float mid = diffuseAt(10.0f * std::tan(glm::radians(20.0f)));          // between: smoothstep
    float x = (std::cos(glm::radians(20.0f)) - spot.cosOuter) / (spot.cosInner - spot.cosOuter);
    float expected = x * x * (3 - 2 * x) * 0.9f * std::cos(glm::radians(20.0f));
    EXPECT_NEAR(mid, expected, 1e-5f);
}

TEST(PhongTerms, VertexLightingSplitsDiffuseFromTheRest) {
    vec3 n(0, 1, 0), v = glm::normalize(vec3(0, 1, 1));
    SurfaceColours m;
    m.md = vec3(0.5f, 0.6f, 0.7f);
    m.me = vec3(0.05f);
    std::array<Light, 1> lights{sun(vec3(1, 1, 0))};
    VertexLighting lit = vertexLighting(n, v, vec3(0), m, lights);
    Terms t = phongTerms(n, v, vec3(0), m, lights);
    expectVec(vertexLitColour(lit, m.md), t.colour(), 1e-6f);
}

TEST(PhongTerms, QuantizationRoundsToNearestEvenAfterClamping) {
    EXPECT_EQ(toUnorm8(-0.5f), 0);
    EXPECT_EQ(toUnorm8(2.0f), 255);
    EXPECT_EQ(toUnorm8(0.5f), 128);          // 127.5 → 128 (even)
    EXPECT_EQ(toUnorm8(126.5f / 255.0f), 126); // 126.5 → 126 (even)
    EXPECT_EQ(toUnorm8(100.4f / 255.0f), 100);
}

} // namespace
} // namespace phong::shading
