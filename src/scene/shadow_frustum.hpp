// Shadow maps' cameras, shared by both back ends so that they render and look up the same
// maps: consumes a light, the scene's world-space bounds and the render options; produces the
// light's view and projection (orthographic and fitted to the bounds for a directional light,
// perspective over the spot cone for a spot light), the matrix that takes a world position to
// shadow-map coordinates (s, t, depth in [0, 1]) and the depth bias both back ends apply.
#pragma once

#include <phong/mesh.hpp>
#include <phong/renderer.hpp>
#include <phong/scene.hpp>

#include <glm/glm.hpp>

#include <optional>

namespace phong::shadow {

// glPolygonOffset(factor, units) of the depth pass: the slope term covers the one texel that
// 2×2 PCF reaches past the fragment's own (×2 for the diagonal neighbour), the constant term a
// few 24-bit steps of rounding. Chosen on the test scenes: no acne on lit surfaces at grazing
// light, no visible gap where a cube meets the plane below it.
inline constexpr float kOffsetFactor = 2.0f;
inline constexpr float kOffsetUnits = 2.0f;

inline constexpr int kMinSize = 16;
inline constexpr int kMaxSize = 8192;

// RenderOptions::msaa is 1 or 4 and shadowSize within [kMinSize, kMaxSize]: usageError
// naming the flag otherwise. Both back ends check.
void checkQualityOptions(const RenderOptions& options);

// Whether `light` casts a shadow with these options: directional and spot lights only (point
// lights would need a cube map).
bool casts(const Light& light, const RenderOptions& options);

// Whether any light of the scene casts with these options.
bool anyCasts(const Scene& scene, const RenderOptions& options);

struct LightCamera {
    glm::mat4 view{1.0f};
    glm::mat4 proj{1.0f};
    glm::mat4 shadowMat{1.0f}; // bias(0.5) · proj · view: world → (s, t, depth, w)
};

// The camera of a casting light over `box`, the scene's world-space bounds.
LightCamera lightCamera(const Light& light, const Bounds& box);

} // namespace phong::shadow
