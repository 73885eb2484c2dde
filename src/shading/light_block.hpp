// The lights of a Scene as the GLSL uniform block `LightBlock` of shaders/phong_lighting.glsl
// holds them (std140). Consumes std::span<const phong::Light>; produces the bytes the gl back
// end copies into its uniform buffer. The static_asserts pin every offset to std140's rules,
// and src/gl/light_block_test.cpp checks them against what the driver reports.
#pragma once

#include <phong/error.hpp>
#include <phong/light.hpp>

#include <glm/glm.hpp>

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>

namespace phong::shading {

// The most lights one draw sums; the array size in shaders/phong_lighting.glsl.
inline constexpr int kMaxLights = 8;

// GLSL: struct Light. std140 aligns each vec3 to 16 bytes; a scalar after a vec3 fills its
// fourth slot, which is where type, cosInner and cosOuter sit.
struct LightStd140 {
    glm::vec3 direction; // directional: world-space direction to the light
    std::int32_t type;   // 0 directional, 1 point, 2 spot (kDirectional... in GLSL)
    glm::vec3 position;  // point, spot: world-space position
    float cosInner;      // spot: full intensity inside
    glm::vec3 sd;        // diffuse colour
    float cosOuter;      // spot: zero outside
    glm::vec3 ss;        // specular colour
    float pad0;
    glm::vec3 sa; // ambient colour
    float pad1;
    glm::vec3 attenuation; // kc, kl, kq
    float pad2;
    glm::vec3 spotDirection; // spot: the direction the light shines
    float pad3;
};

static_assert(offsetof(LightStd140, direction) == 0);
static_assert(offsetof(LightStd140, type) == 12);
static_assert(offsetof(LightStd140, position) == 16);
static_assert(offsetof(LightStd140, cosInner) == 28);
static_assert(offsetof(LightStd140, sd) == 32);
static_assert(offsetof(LightStd140, cosOuter) == 44);
static_assert(offsetof(LightStd140, ss) == 48);
static_assert(offsetof(LightStd140, sa) == 64);
static_assert(offsetof(LightStd140, attenuation) == 80);
static_assert(offsetof(LightStd140, spotDirection) == 96);
static_assert(sizeof(LightStd140) == 112, "std140 rounds a struct up to a multiple of 16 bytes");

// GLSL: layout(std140) uniform LightBlock { int lightCount; Light lights[kMaxLights]; };
struct LightBlockStd140 {
    std::int32_t lightCount;
    std::int32_t pad[3]; // the array of structs starts on a 16-byte boundary
    LightStd140 lights[kMaxLights];
};

static_assert(offsetof(LightBlockStd140, lightCount) == 0);
static_assert(offsetof(LightBlockStd140, lights) == 16);
static_assert(sizeof(LightBlockStd140) == 16 + kMaxLights * 112);

inline std::int32_t lightTypeCode(LightType type) {
    switch (type) {
    case LightType::Directional:
        return 0;
    case LightType::Point:
        return 1;
    case LightType::Spot:
        return 2;
    }
    return 0;
}

// Copies the lights as they are: directions are normalized by the shader, per fragment, as
// phong.hpp does, so that both back ends round the same way. More than kMaxLights is a
// back-end limit (exit 4).
inline LightBlockStd140 makeLightBlock(std::span<const Light> lights) {
    if (lights.size() > std::size_t(kMaxLights))
        throw backendError("gl: the scene has " + std::to_string(lights.size()) + " lights; one draw sums at most " +
                           std::to_string(kMaxLights));
    LightBlockStd140 block{};
    block.lightCount = static_cast<std::int32_t>(lights.size());
    for (std::size_t i = 0; i < lights.size(); ++i) {
        const Light& in = lights[i];
        LightStd140& out = block.lights[i];
        out.direction = in.direction;
        out.type = lightTypeCode(in.type);
        out.position = in.position;
        out.cosInner = in.cosInner;
        out.sd = in.diffuse;
        out.cosOuter = in.cosOuter;
        out.ss = in.specular;
        out.sa = in.ambient;
        out.attenuation = in.attenuation;
        out.spotDirection = in.spotDirection;
    }
    return block;
}

} // namespace phong::shading
