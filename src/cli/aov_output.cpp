// Per-term images: parse the list, render them by the rules of the back end that drew the
// colour, write each one.
#include "cli/aov_output.hpp"

#include "cli/parse.hpp"
#include "gl/gl_renderer.hpp"
#include "image/exr.hpp"
#include "image/png.hpp"

#include <phong/error.hpp>

#include <filesystem>
#include <sstream>

namespace phong::cli {

AovRequest parseAovRequest(const std::string& list, const std::string& format) {
    AovRequest r;
    r.exr = parseChoice("--aov-format", format, {"png", "exr"}) == 1;
    std::vector<std::string> names(soft::aovNames().begin(), soft::aovNames().end());
    std::stringstream in(list);
    for (std::string name; std::getline(in, name, ',');) r.aovs.push_back(soft::Aov(parseChoice("--aov", name, names)));
    if (r.aovs.empty()) {
        std::string all;
        for (const std::string& name : names) all += (all.empty() ? "" : ",") + name;
        throw usageError("--aov: expected a list of " + all);
    }
    return r;
}

std::string aovPath(const std::string& output, std::string_view name, bool exr) {
    std::filesystem::path p(output);
    std::string stem = p.has_extension() ? (p.parent_path() / p.stem()).string() : output;
    return stem + "." + std::string(name) + (exr ? ".exr" : ".png");
}

namespace {

std::vector<FloatImage> renderTerms(const Scene& scene, const RenderOptions& options, std::span<const soft::Aov> aovs,
                                    gl::GlRenderer* gl) {
    if (!gl) return soft::renderAovs(scene, options, aovs);
    std::vector<std::string_view> names;
    for (soft::Aov aov : aovs) names.push_back(soft::aovNames()[std::size_t(aov)]);
    return gl->renderAovs(scene, options, names);
}

} // namespace

FloatImage renderFloatColour(const Scene& scene, const RenderOptions& options, gl::GlRenderer* gl) {
    const soft::Aov colour[] = {soft::Aov::Colour};
    FloatImage image = std::move(renderTerms(scene, options, colour, gl).front());
    for (std::size_t i = 0; i < image.rgba.size(); i += 4) // alpha 0: no triangle, the clear colour
        if (image.rgba[i + 3] == 0.0f)
            for (int c = 0; c < 4; ++c) image.rgba[i + std::size_t(c)] = scene.background[c];
    return image;
}

void writeAovs(const Scene& scene, const RenderOptions& options, const AovRequest& request, const std::string& output,
               gl::GlRenderer* gl) {
    std::vector<FloatImage> images = renderTerms(scene, options, request.aovs, gl);
    for (std::size_t i = 0; i < images.size(); ++i) {
        std::string path = aovPath(output, soft::aovNames()[std::size_t(request.aovs[i])], request.exr);
        if (request.exr) writeExr(path, images[i].width, images[i].height, images[i].rgba);
        else writePng(soft::aovToImage(images[i], request.aovs[i]), path);
    }
}

} // namespace phong::cli
