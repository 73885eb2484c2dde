// Per-term images (AOVs, "arbitrary output variables"): each term of the chapter's model as
// its own picture, `phong render --aov diffuse,specular,...`.
//
// Consumes: a Scene, RenderOptions and the terms asked for.
// Produces: one float RGBA image per term, top row first, alpha 1 where a triangle covers the
//           pixel and 0 on the background; and its PNG form. Values come from the pixel probe
//           (probe.hpp), i.e. the soft back end's rules, in float, before any quantization.
//
//   diffuse specular ambient emissive   the four terms, summed over the lights (so that
//                                       diffuse + specular + ambient + emissive = colour)
//   normal view reflect                 n, v and r (of the first light), unit vectors
//   ndotl rdotv                         n·l and r·v of the first light, in every channel
//   depth                               linear eye depth (w − near) / (far − near), in [0, 1]
//   uv                                  (u, v, 0)
//   colour                              the colour before clamping and quantization (the sum
//                                       of the four terms): what EXR and 16-bit PNG output keep
//   shadow                              the first light's shadow factor, in every channel
//                                       (1: fully lit, or the light casts no shadow)
//
// PNG form: signed vectors mapped by v·0.5 + 0.5, everything clamped to [0, 1], then rounded
// to 8 bits as the colour is. EXR keeps the values as they are (n·l may be negative).
#pragma once

#include <phong/image.hpp>
#include <phong/renderer.hpp>
#include <phong/scene.hpp>

#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace phong::soft {

enum class Aov { Diffuse, Specular, Ambient, Emissive, Normal, View, Reflect, NDotL, RDotV, Depth, Uv, Colour, Shadow };

// "diffuse", ..., "uv", "colour", "shadow", in the order of Aov.
std::span<const std::string_view> aovNames();

using phong::FloatImage; // include/phong/image.hpp: the gl back end writes them too

std::vector<FloatImage> renderAovs(const Scene& scene, const RenderOptions& options, std::span<const Aov> aovs);

// The 8-bit form written as OUT.NAME.png (see the header comment).
Image aovToImage(const FloatImage& image, Aov aov);

} // namespace phong::soft
