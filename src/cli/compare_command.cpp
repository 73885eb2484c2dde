// `phong compare [MESH] --what lighting|shading|specular|msaa|shadows [render options] -o grid.png|.jpg`:
// the chapter's side-by-side slides. Renders the scene once per variant on one back end, then
// composes labelled panels and a heat map of the first two panels' difference, with its
// colour scale and their PSNR (image/compose.hpp), into one PNG or JPEG written atomically.
// An option the slide overrides (--shading for `shading`, --specular for `specular`) is a
// usage error, not silently replaced. `shading` with neither MESH nor --scene shows a coarse
// sphere with a tight highlight, where per-vertex lighting visibly loses it (README).
#include "cli/backend.hpp"
#include "cli/commands.hpp"
#include "cli/parse.hpp"
#include "image/compare.hpp"
#include "image/compose.hpp"
#include "image/image_writer.hpp"

#include <phong/error.hpp>

#include <cmath>
#include <cstdio>
#include <iostream>

namespace phong::cli {

namespace {

struct Variant {
    std::string label;
    RenderOptions options;
    bool noShadows = false; // every light's own shadow switch off too (Light::castsShadow)
};

// Issue 17: `msaa` (1 vs 4 samples) and `shadows` (off vs on, every directional and spot light).
std::vector<Variant> qualityVariants(bool msaa, const RenderOptions& base) {
    RenderOptions off = base, on = base;
    if (msaa) {
        off.msaa = 1, on.msaa = 4;
        return {{"1 sample per pixel", off}, {"4x MSAA", on}};
    }
    off.shadows = false, on.shadows = true;
    return {{"no shadows", off, true}, {"shadow maps, 2x2 PCF", on}};
}

// The slides: what each --what puts side by side. Options not compared are the user's.
std::vector<Variant> variantsFor(std::size_t what, const RenderOptions& base) {
    auto with = [&](Shading shading, SpecularModel specular) {
        RenderOptions o = base;
        o.shading = shading;
        o.specular = specular;
        return o;
    };
    // `lighting` and `shading` compare the chapter's model, so their specular stays the user's.
    switch (what) {
    case 0: return {{"texturing only", with(Shading::None, base.specular)},
                    {"texturing + lighting", with(base.shading == Shading::None ? Shading::Fragment : base.shading, base.specular)}};
    case 1: return {{"per-vertex", with(Shading::Vertex, base.specular)},
                    {"per-fragment", with(Shading::Fragment, base.specular)},
                    {"flat", with(Shading::Flat, base.specular)}};
    case 2: {
        Shading lit = base.shading == Shading::None ? Shading::Fragment : base.shading;
        return {{"Phong", with(lit, SpecularModel::Phong)}, {"Blinn-Phong", with(lit, SpecularModel::Blinn)}};
    }
    default: return qualityVariants(what == 3, base);
    }
}

// The slide's own defaults for what the user did not give: `shading` needs a coarse mesh and
// a narrow highlight for per-vertex interpolation to lose it (the chapter's point), which the
// teapot at sh = 3 hardly shows (53 dB); an 8-ring sphere at sh = 40 shows it at 33 dB.
// A MESH or --scene of the user's is shown with the user's (or render's) values.
void applySlideDefaults(std::size_t what, SceneOptions& scene) {
    if (what != 1 || scene.meshGiven || scene.scene) return;
    scene.mesh = kShadingSlideMesh;
    if (!scene.shininess) scene.shininess = kShadingSlideShininess;
}

// Options the slide sets itself cannot also be the user's.
void checkSlideOptions(std::size_t what, const CLI::App& command, const SceneOptions& scene) {
    bool shadingGiven = command.get_option("--shading")->count() > 0;
    if (what == 1 && shadingGiven)
        throw usageError("--shading: --what shading shows vertex, fragment and flat side by side; leave --shading out");
    constexpr const char* kSlides[] = {"lighting", "shading", "specular", "msaa", "shadows"};
    if (what != 1 && what != 3 && shadingGiven && scene.shading == "none")
        throw usageError(std::string("--shading none: --what ") + kSlides[what] +
                         " needs a lit panel; give fragment, vertex or flat");
    if (what == 2 && command.get_option("--specular")->count() > 0)
        throw usageError("--specular: --what specular shows phong and blinn side by side; leave --specular out");
    if (what == 3 && command.get_option("--msaa")->count() > 0)
        throw usageError("--msaa: --what msaa shows 1x and 4x side by side; leave --msaa out");
    if (what == 4 && command.get_option("--shadows")->count() > 0)
        throw usageError("--shadows: --what shadows shows shadows off and on side by side; leave --shadows out");
}

std::string psnrText(double psnr) {
    if (std::isinf(psnr)) return "identical";
    char text[48];
    std::snprintf(text, sizeof text, "PSNR %.1f dB", psnr);
    return text;
}

} // namespace

CompareCommand::CompareCommand(CLI::App& app) {
    command_ = app.add_subcommand("compare", "Render the chapter's comparisons side by side, with a difference heat map");
    addSceneOptions(*command_, scene_);
    command_
        ->add_option("--what", what_,
                     "lighting|shading|specular|msaa|shadows: which slide (shading: without MESH, builtin:sphere:8 at sh 40)")
        ->capture_default_str();
    output_.path = "compare.png";
    addOutputOptions(*command_, output_, "the figure", false);
}

int CompareCommand::run() {
    std::size_t what = parseChoice("--what", what_, {"lighting", "shading", "specular", "msaa", "shadows"});
    constexpr ImageFormat kFormats[] = {ImageFormat::Png, ImageFormat::Jpeg};
    ImageFormat format = checkOutput(output_, kFormats);
    checkSlideOptions(what, *command_, scene_);
    applySlideDefaults(what, scene_);
    Scene scene = buildScene(scene_);
    std::vector<Variant> variants = variantsFor(what, buildRenderOptions(scene_));
    BackendChoice backend = chooseBackend(scene_.backend);
    if (scene_.verbose) std::cerr << "phong: " << backend.why << "\n";

    std::vector<Panel> panels;
    for (const Variant& v : variants) {
        Scene drawn = scene; // shares the meshes and maps
        if (v.noShadows)
            for (Light& light : drawn.lights) light.castsShadow = false;
        panels.push_back({backend.renderer->render(drawn, v.options), v.label});
    }
    Panel diff;
    diff.picture = heatMap(panels[0].picture, panels[1].picture, diff.scaleMax);
    diff.label = "difference, " + psnrText(compare(panels[0].picture, panels[1].picture).psnr);
    diff.colourScale = true;
    panels.push_back(std::move(diff));

    Image figure = composeFigure(panels);
    writeImage(figure, output_.path, format, writeOptions(output_));
    if (scene_.verbose)
        std::cerr << "phong: wrote " << output_.path << " (" << figure.width << "x" << figure.height << ")\n";
    return 0;
}

} // namespace phong::cli
