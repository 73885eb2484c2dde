// Per-term images (AOVs) and the pixel probe: why a pixel looks as it does (`phong render
// --aov`, `phong probe`).
#pragma once

#include <phong/image.hpp>
#include <phong/renderer.hpp>
#include <phong/scene.hpp>

#include <string>
#include <vector>

namespace phong {

// The per-term images' names: diffuse specular ambient emissive normal view reflect ndotl
// rdotv depth uv (docs of `phong render --aov`).
std::vector<std::string> aovNames();

// One float RGBA image per name, top row first, alpha 1 where a triangle covers the pixel,
// drawn by the rules of `renderer`'s back end (the gl shader variants, or the soft pixel probe)
// so that the terms recombine into its colour. Throws usageError for an unknown name.
std::vector<FloatImage> renderAovs(Renderer& renderer, const Scene& scene, const RenderOptions& options,
                                   const std::vector<std::string>& names);

// The soft pipeline's numbers at pixel (x, y) (top-left origin) as the JSON object of
// `phong probe --pixel X,Y --json`. Throws usageError when the pixel is outside the image.
std::string probeJson(const Scene& scene, const RenderOptions& options, int x, int y);

} // namespace phong
