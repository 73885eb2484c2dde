// `render --aov LIST [--aov-format png|exr]`: the per-term images (soft/aov.hpp) written beside
// the output, OUT.png → OUT.diffuse.png, OUT.normal.png, ... (or .exr), from the back end that
// rendered the colour: the gl one's shader variants (gl::GlRenderer::renderAovs) or the soft
// one's pixel probe.
#pragma once

#include "soft/aov.hpp"

#include <string>
#include <vector>

namespace phong::gl {
class GlRenderer;
}

namespace phong::cli {

struct AovRequest {
    std::vector<soft::Aov> aovs;
    bool exr = false;
};

// usageError (exit 2) naming --aov or --aov-format and the accepted values.
AovRequest parseAovRequest(const std::string& list, const std::string& format);

// OUT.png → OUT.NAME.png (or .exr): the output's extension, if any, is replaced.
std::string aovPath(const std::string& output, std::string_view name, bool exr);

// `gl`: the renderer that drew the colour when it was the gl back end, null for soft.
void writeAovs(const Scene& scene, const RenderOptions& options, const AovRequest& request, const std::string& output,
               gl::GlRenderer* gl = nullptr);

// The colour before clamping and quantization (the `colour` term), from the back end that
// would draw it, with the scene's background where no triangle covers a pixel: what -o
// *.exr and --bit-depth 16 write. `gl` as for writeAovs.
FloatImage renderFloatColour(const Scene& scene, const RenderOptions& options, gl::GlRenderer* gl = nullptr);

} // namespace phong::cli
