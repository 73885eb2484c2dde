// `phong compare [MESH] --what lighting|shading|specular|msaa|shadows [render options] -o grid.png`: the
// chapter's side-by-side slides. Renders the scene once per variant on one back end, then
// composes labelled panels and a heat map of the first two panels' difference, with its
// colour scale and their PSNR (image/compose.hpp), into one PNG written atomically.
#include "cli/backend.hpp"
#include "cli/commands.hpp"
#include "cli/parse.hpp"
#include "image/compare.hpp"
#include "image/compose.hpp"
#include "image/png.hpp"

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
    command_->add_option("--what", what_, "lighting|shading|specular|msaa|shadows: which slide")->capture_default_str();
    command_->add_option("-o,--output", output_, "PNG file, written atomically")->capture_default_str();
}

int CompareCommand::run() {
    std::size_t what = parseChoice("--what", what_, {"lighting", "shading", "specular", "msaa", "shadows"});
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
    writePng(figure, output_);
    if (scene_.verbose) std::cerr << "phong: wrote " << output_ << " (" << figure.width << "x" << figure.height << ")\n";
    return 0;
}

} // namespace phong::cli
