// `phong render [MESH] [options] -o OUT.png`: one frame to a PNG, written atomically.
#include "cli/backend.hpp"
#include "cli/commands.hpp"
#include "image/png.hpp"

#include <iostream>

namespace phong::cli {

RenderCommand::RenderCommand(CLI::App& app) {
    command_ = app.add_subcommand("render", "Render one frame to a PNG");
    addSceneOptions(*command_, scene_);
    command_->add_option("-o,--output", output_, "PNG file, written atomically")->capture_default_str();
}

int RenderCommand::run() {
    Scene scene = buildScene(scene_);
    RenderOptions options = buildRenderOptions(scene_);
    BackendChoice backend = chooseBackend(scene_.backend);
    if (scene_.verbose) std::cerr << "phong: " << backend.why << "\n";
    Image image = backend.renderer->render(scene, options);
    writePng(image, output_);
    if (scene_.verbose) std::cerr << "phong: wrote " << output_ << " (" << image.width << "x" << image.height << ")\n";
    return 0;
}

} // namespace phong::cli
