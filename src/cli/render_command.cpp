// `phong render [MESH] [options] -o OUT.png`: one frame to a PNG, written atomically.
#include "cli/aov_output.hpp"
#include "cli/backend.hpp"
#include "cli/commands.hpp"
#include "gl/gl_renderer.hpp"
#include "image/png.hpp"

#include <iostream>
#include <optional>

namespace phong::cli {

RenderCommand::RenderCommand(CLI::App& app) {
    command_ = app.add_subcommand("render", "Render one frame to a PNG");
    addSceneOptions(*command_, scene_);
    command_->add_option("-o,--output", output_, "PNG file, written atomically")->capture_default_str();
    command_->add_option("--aov", aov_, "also write per-term images OUT.NAME.png: diffuse,specular,ambient,emissive,"
                                        "normal,view,reflect,ndotl,rdotv,depth,uv (any of them)");
    command_->add_option("--aov-format", aovFormat_, "png|exr: 8-bit mapped to [0,1], or the float values")
        ->capture_default_str();
}

int RenderCommand::run() {
    std::optional<AovRequest> aovs;
    if (!aov_.empty()) aovs = parseAovRequest(aov_, aovFormat_); // usage errors before any work
    Scene scene = buildScene(scene_);
    RenderOptions options = buildRenderOptions(scene_);
    BackendChoice backend = chooseBackend(scene_.backend);
    if (scene_.verbose) std::cerr << "phong: " << backend.why << "\n";
    Image image = backend.renderer->render(scene, options);
    writePng(image, output_);
    // The terms come from the back end that drew the colour, so that they recombine into it.
    if (aovs) writeAovs(scene, options, *aovs, output_, dynamic_cast<gl::GlRenderer*>(backend.renderer.get()));
    if (scene_.verbose) std::cerr << "phong: wrote " << output_ << " (" << image.width << "x" << image.height << ")\n";
    return 0;
}

} // namespace phong::cli
