// `phong probe --pixel X,Y [render options] [--json]`: "explain this pixel". Prints the soft
// back end's pipeline at one pixel (soft/probe.hpp) — triangle, barycentrics, interpolants
// before and after normalization, l, r, the dot products, each term per light and summed, the
// colour before and after quantization — as text, or as one JSON object.
#include "cli/commands.hpp"
#include "cli/parse.hpp"
#include "library/probe_json.hpp"
#include "soft/probe.hpp"

#include <phong/error.hpp>

#include <nlohmann/json.hpp>

#include <cstdio>
#include <iostream>
#include <string>

namespace phong::cli {

namespace {

std::string text(glm::vec3 v) {
    char s[96];
    std::snprintf(s, sizeof s, "(%.4f, %.4f, %.4f)", double(v.x), double(v.y), double(v.z));
    return s;
}

std::string text(float x) {
    char s[32];
    std::snprintf(s, sizeof s, "%.4f", double(x));
    return s;
}

bool lit(const soft::PixelProbe& p) { return p.shading == Shading::Fragment || p.shading == Shading::Flat; }

void printLighting(std::ostream& out, const soft::PixelProbe& p) {
    out << "  v_normal " << text(p.vNormal) << "  |v_normal| " << text(glm::length(p.vNormal)) << "  ->  n "
        << text(p.n) << (p.shading == Shading::Flat ? "  (flat: the triangle's normal)" : "") << "\n";
    out << "  v_view   " << text(p.vView) << "  |v_view|   " << text(glm::length(p.vView)) << "  ->  v " << text(p.v) << "\n";
    for (std::size_t i = 0; i < p.lights.size(); ++i) {
        const soft::LightProbe& l = p.lights[i];
        out << "  light " << i << ": l " << text(l.l) << "  r " << text(l.r) << "  n.l " << text(l.nDotL) << "  r.v "
            << text(l.rDotV);
        if (p.blinn) out << "  h " << text(l.h) << "  n.h " << text(l.nDotH);
        if (l.attenuation != 1.0f) out << "  attenuation " << text(l.attenuation);
        if (l.shadow != 1.0f) out << "  shadow " << text(l.shadow); // 1: lit, or no shadow map
        out << "\n    diffuse " << text(l.terms.diffuse) << "  specular " << text(l.terms.specular) << "  ambient "
            << text(l.terms.ambient) << "\n";
    }
    out << "  diffuse  " << text(p.terms.diffuse) << "   = sum of max(n.l,0) sd md\n"
        << "  specular " << text(p.terms.specular) << (p.blinn ? "   = sum of max(n.h,0)^sh ss ms\n" : "   = sum of max(r.v,0)^sh ss ms\n")
        << "  ambient  " << text(p.terms.ambient) << "   = sum of sa ma\n"
        << "  emissive " << text(p.terms.emissive) << "   = me\n";
}

void printText(std::ostream& out, const soft::PixelProbe& p) {
    out << "pixel " << p.x << "," << p.y << " (GL window " << p.x << "," << p.glY << "), shading " << shadingName(p.shading)
        << "\n";
    auto rgba = [&] {
        return std::to_string(p.rgba8[0]) + ", " + std::to_string(p.rgba8[1]) + ", " + std::to_string(p.rgba8[2]) + ", " +
               std::to_string(p.rgba8[3]);
    };
    if (!p.covered) {
        out << "  background: no triangle covers this pixel centre; rgba8 (" << rgba() << ")\n";
        return;
    }
    out << "  object " << p.object << ", triangle " << p.triangle << " (" << (p.front ? "front" : "back") << " face), vertices "
        << p.vertices[0] << ", " << p.vertices[1] << ", " << p.vertices[2] << "\n";
    out << "  barycentrics " << text(p.barycentric) << " (perspective-correct)  depth z_w " << text(p.depth) << "  w "
        << text(p.w) << "\n";
    out << "  world position " << text(p.worldPos) << "  uv (" << text(p.uv.x) << ", " << text(p.uv.y) << ")\n";
    out << "  md " << text(p.material.md) << "  ms " << text(p.material.ms) << "  ma " << text(p.material.ma) << "  me "
        << text(p.material.me) << "  sh " << text(p.material.sh) << "\n";
    if (lit(p)) printLighting(out, p);
    if (p.shading == Shading::Vertex)
        out << "  per-vertex d " << text(p.vertexD) << "  s " << text(p.vertexS) << "   colour = d md + s\n";
    out << "  colour " << text(p.colour) << "  ->  clamp, x255, round  ->  rgba8 (" << rgba() << ")\n";
}

} // namespace

ProbeCommand::ProbeCommand(CLI::App& app) {
    command_ = app.add_subcommand("probe", "Explain one pixel: the soft pipeline's numbers for the fragment there");
    addSceneOptions(*command_, scene_);
    // The probe always runs the soft pipeline's rules, on one pixel, on this thread: these
    // options would be ignored, so probe does not offer them.
    for (const char* unused : {"--backend", "--threads", "--verbose"})
        command_->remove_option(command_->get_option(unused));
    command_->add_option("--pixel", pixel_, "X,Y with the image's top-left origin")->required();
    command_->add_flag("--json", json_, "print one JSON object instead of text");
}

int ProbeCommand::run() {
    std::vector<float> xy = parseNumbers("--pixel", pixel_, 2);
    for (float c : xy) // whole, and small enough for int before probePixel checks the image's bounds
        if (!(c >= 0.0f && c < float(kMaxImageSide) && c == float(int(c))))
            throw usageError("--pixel: expected whole pixel numbers X,Y from 0, got '" + pixel_ + "'");
    Scene scene = buildScene(scene_);
    soft::PixelProbe p = soft::probePixel(scene, buildRenderOptions(scene_), int(xy[0]), int(xy[1]));
    if (json_) std::cout << probeToJson(p).dump(2) << "\n";
    else printText(std::cout, p);
    return 0;
}

} // namespace phong::cli
