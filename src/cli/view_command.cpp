// `phong view [MESH] [render options] [--spin] [--frames N --screenshot OUT.png]`: the
// interactive viewer of src/viewer/ on the scene the render options describe.
#include "cli/backend.hpp"
#include "cli/commands.hpp"
#include "viewer/window.hpp"

#include <phong/error.hpp>

#include <iostream>

namespace phong::cli {

namespace {
constexpr int kMaxFrames = 1000000; // a test's bound, not a limit of the viewer (0 runs forever)
}

ViewCommand::ViewCommand(CLI::App& app) {
    command_ = app.add_subcommand("view", "Show the scene in a window: orbit, zoom, pan, tune the model live");
    addSceneOptions(*command_, scene_);
    command_->add_flag("--spin", spin_, "orbit the up axis at the chapter sample's 60 degrees per second");
    command_->add_option("--frames", frames_, "draw N frames, then close (0 = until the window is closed)");
    command_->add_option("--screenshot", screenshot_, "with --frames: write the last frame's view to this PNG");
}

int ViewCommand::run() {
    if (frames_ < 0 || frames_ > kMaxFrames)
        throw usageError("--frames: expected 0 (until the window is closed) to " + std::to_string(kMaxFrames) +
                         ", got " + std::to_string(frames_));
    if (!screenshot_.empty() && frames_ == 0) throw usageError("--screenshot: needs --frames N (N > 0)");
    constexpr ImageFormat kFormats[] = {ImageFormat::Png, ImageFormat::Jpeg};
    if (!screenshot_.empty()) imageFormatFor("--screenshot", screenshot_, kFormats);
    viewer::ViewerState state;
    state.scene = buildScene(scene_);
    state.options = buildRenderOptions(scene_);
    // The rule `render` follows (cli/backend.hpp): the window's own GL only on a hardware GPU.
    AutoChoice backend = decideBackend(scene_.backend);
    if (scene_.verbose) std::cerr << "phong: " << backend.why << "\n";
    state.backend = backend.backend == "soft" ? viewer::Backend::Soft : viewer::Backend::Gl;
    state.spin = spin_;
    viewer::runWindow(std::move(state), {frames_, screenshot_});
    return 0;
}

} // namespace phong::cli
