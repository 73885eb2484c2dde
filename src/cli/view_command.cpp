// `phong view [MESH] [render options] [--spin] [--frames N --screenshot OUT.png]`: the
// interactive viewer of src/viewer/ on the scene the render options describe.
#include "cli/commands.hpp"
#include "viewer/window.hpp"

#include <phong/error.hpp>

namespace phong::cli {

ViewCommand::ViewCommand(CLI::App& app) {
    command_ = app.add_subcommand("view", "Show the scene in a window: orbit, zoom, pan, tune the model live");
    addSceneOptions(*command_, scene_);
    command_->add_flag("--spin", spin_, "orbit the up axis at the chapter sample's 60 degrees per second");
    command_->add_option("--frames", frames_, "draw N frames, then close (0 = until the window is closed)")
        ->check(CLI::NonNegativeNumber);
    command_->add_option("--screenshot", screenshot_, "with --frames: write the last frame's view to this PNG");
}

int ViewCommand::run() {
    if (!screenshot_.empty() && frames_ == 0) throw usageError("--screenshot: needs --frames N (N > 0)");
    viewer::ViewerState state;
    state.scene = buildScene(scene_);
    state.options = buildRenderOptions(scene_);
    state.backend = scene_.backend == "soft" ? viewer::Backend::Soft : viewer::Backend::Gl;
    state.spin = spin_;
    viewer::runWindow(std::move(state), {frames_, screenshot_});
    return 0;
}

} // namespace phong::cli
