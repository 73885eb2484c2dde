// The reference for every speed figure phong prints (DESIGN.md §7): a minimal OpenGL ES 3.0
// program that runs the chapter's shaders as the chapter writes them — one directional
// light, one colour-map sample, the Phong terms — with clear + draw + glReadPixels per
// frame, on Mesa's llvmpipe through EGL's surfaceless platform (LP_NUM_THREADS = --threads).
//
// Consumes: a Scene it can draw (baselineCannotDraw says which) and RenderOptions.
// Produces: the frame as a phong::Image, equal to the gl back end's on the same scene (it
//           uploads the same mip chain, with the same texture conventions).
//
// It is deliberately not phong's gl back end: no uniform block, no light loop, no variants,
// no batching — just what a careful author of the chapter's sample would write.
#pragma once

#include <phong/renderer.hpp>

#include <memory>
#include <optional>
#include <string>

namespace phong::baseline {

// Why the minimal program cannot draw this scene ("3 lights: it has one directional
// light"), or nothing when it can: one directional light, Shading::Fragment (the chapter's
// shader) or Shading::None (its texturing-only shader), the chapter's specular, one-sided
// lighting, and materials with at most a colour map and the chapter's md = texel.
std::optional<std::string> cannotDraw(const Scene& scene, const RenderOptions& options);

// The minimal program as a Renderer (description "baseline: <GL_RENDERER>"). render() is
// frame() and then the flip to top row first; `bench` times frame() alone, which is the
// whole of what the issue calls the minimal program (clear + draw + glReadPixels).
// Both throw backendError when EGL or GL fail, usageError when cannotDraw() says why not.
class Baseline : public Renderer {
  public:
    // One frame as glReadPixels leaves it in `target`: row 0 is the bottom of the picture.
    virtual void frame(const Scene& scene, const RenderOptions& options, Image& target) = 0;
};

std::unique_ptr<Baseline> makeBaselineRenderer();

// Turns glReadPixels' bottom-first rows into Image's top-first ones (and back).
void flipRows(Image& image);

} // namespace phong::baseline
