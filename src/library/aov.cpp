// renderAovs / probeJson of include/phong/aov.hpp: names → the back end's per-term images, and
// the pixel probe as `phong probe --json` prints it.
#include "soft/aov.hpp"

#include "gl/gl_renderer.hpp"
#include "library/probe_json.hpp"
#include "soft/probe.hpp"

#include <phong/aov.hpp>
#include <phong/error.hpp>

#include <string_view>

namespace phong {

std::vector<std::string> aovNames() {
    std::vector<std::string> names;
    for (std::string_view name : soft::aovNames()) names.emplace_back(name);
    return names;
}

namespace {

soft::Aov aovByName(const std::string& name) {
    std::span<const std::string_view> names = soft::aovNames();
    for (std::size_t i = 0; i < names.size(); ++i)
        if (names[i] == name) return soft::Aov(i);
    std::string accepted;
    for (std::string_view n : names) accepted += (accepted.empty() ? "" : ",") + std::string(n);
    throw usageError("aovs: expected " + accepted + ", got '" + name + "'");
}

} // namespace

std::vector<FloatImage> renderAovs(Renderer& renderer, const Scene& scene, const RenderOptions& options,
                                   const std::vector<std::string>& names) {
    std::vector<soft::Aov> aovs;
    for (const std::string& name : names) aovs.push_back(aovByName(name));
    if (auto* gl = dynamic_cast<gl::GlRenderer*>(&renderer)) {
        std::vector<std::string_view> views(names.begin(), names.end());
        return gl->renderAovs(scene, options, views);
    }
    return soft::renderAovs(scene, options, aovs);
}

std::string probeJson(const Scene& scene, const RenderOptions& options, int x, int y) {
    return probeToJson(soft::probePixel(scene, options, x, y)).dump(2);
}

} // namespace phong
