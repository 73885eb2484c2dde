// `phong render [MESH] [options] -o OUT.png|.jpg|.exr|-`: one frame, written atomically in the
// format the extension names (cli/output_options.hpp); EXR and 16-bit PNG are written from the
// unclamped float colour of the same back end, 8-bit formats from its RGBA8 frame.
#include "cli/aov_output.hpp"
#include "cli/backend.hpp"
#include "cli/commands.hpp"
#include "gl/gl_renderer.hpp"

#include <phong/error.hpp>

#include <iostream>
#include <optional>

namespace phong::cli {

RenderCommand::RenderCommand(CLI::App& app) {
    command_ = app.add_subcommand("render", "Render one frame to a PNG, JPEG or OpenEXR file");
    addSceneOptions(*command_, scene_);
    output_.path = "phong.png";
    addOutputOptions(*command_, output_, "the picture", true);
    command_->add_option("--aov", aov_,
                         "also write per-term images OUT.NAME.png: diffuse,specular,ambient,emissive,"
                         "normal,view,reflect,ndotl,rdotv,depth,uv,colour (any of them)");
    aovFormatOption_ = command_->add_option("--aov-format", aovFormat_,
                                            "png|exr: 8-bit mapped to [0,1], or the float "
                                            "values; only with --aov");
    aovFormatOption_->capture_default_str();
}

int RenderCommand::run() {
    // Usage errors before any work.
    std::optional<AovRequest> aovs;
    if (aov_.empty() && aovFormatOption_->count() > 0)
        throw usageError("--aov-format: only with --aov NAMES (it says how the per-term images are written)");
    if (!aov_.empty()) aovs = parseAovRequest(aov_, aovFormat_);
    if (aovs && isStandardOutput(output_.path))
        throw usageError("--aov: needs -o FILE to name its images after (OUT.NAME.png), not -o -");
    constexpr ImageFormat kFormats[] = {ImageFormat::Png, ImageFormat::Jpeg, ImageFormat::Exr};
    ImageFormat format = checkOutput(output_, kFormats);
    Scene scene = buildScene(scene_);
    RenderOptions options = buildRenderOptions(scene_);
    BackendChoice backend = chooseBackend(scene_.backend);
    if (scene_.verbose) std::cerr << "phong: " << backend.why << "\n";
    auto* gl = dynamic_cast<gl::GlRenderer*>(backend.renderer.get());
    if (needsFloatColour(output_, format))
        writeImage(renderFloatColour(scene, options, gl), output_.path, format, writeOptions(output_));
    else
        writeImage(backend.renderer->render(scene, options), output_.path, format, writeOptions(output_));
    // The terms come from the back end that drew the colour, so that they recombine into it.
    if (aovs) writeAovs(scene, options, *aovs, output_.path, gl);
    if (scene_.verbose)
        std::cerr << "phong: wrote " << (isStandardOutput(output_.path) ? "PNG to standard output" : output_.path)
                  << " (" << options.width << "x" << options.height << ")\n";
    return 0;
}

} // namespace phong::cli
