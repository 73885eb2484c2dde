// Per-term images: every pixel probed, tile by tile, each term kept as a float.
#include "soft/aov.hpp"

#include "soft/pipeline.hpp"
#include "soft/probe.hpp"

#include "shading/phong.hpp"

#include <algorithm>
#include <array>

namespace phong::soft {

namespace {

constexpr std::array<std::string_view, 13> kNames{"diffuse", "specular", "ambient", "emissive", "normal", "view",
                                                  "reflect", "ndotl",    "rdotv",   "depth",    "uv",     "colour",
                                                  "shadow"};

bool isSignedVector(Aov a) { return a == Aov::Normal || a == Aov::View || a == Aov::Reflect; }

glm::vec3 valueOf(const PixelProbe& p, Aov aov, const Camera& camera) {
    const LightProbe first = p.lights.empty() ? LightProbe{} : p.lights.front();
    switch (aov) {
    case Aov::Diffuse: return p.terms.diffuse;
    case Aov::Specular: return p.terms.specular;
    case Aov::Ambient: return p.terms.ambient;
    case Aov::Emissive: return p.terms.emissive;
    case Aov::Normal: return p.n;
    case Aov::View: return p.v;
    case Aov::Reflect: return first.r;
    case Aov::NDotL: return glm::vec3(first.nDotL);
    case Aov::RDotV: return glm::vec3(first.rDotV);
    case Aov::Depth: return glm::vec3((p.w - camera.near) / (camera.far - camera.near)); // clip w = eye depth
    case Aov::Uv: return {p.uv.x, p.uv.y, 0.0f};
    case Aov::Colour:
        return p.colour;
    case Aov::Shadow: return glm::vec3(p.lights.empty() ? 1.0f : first.shadow);
    }
    return glm::vec3(0.0f);
}

} // namespace

std::span<const std::string_view> aovNames() { return kNames; }

std::vector<FloatImage> renderAovs(const Scene& scene, const RenderOptions& options, std::span<const Aov> aovs) {
    std::vector<FloatImage> out(aovs.size());
    for (FloatImage& image : out) {
        image.width = options.width, image.height = options.height;
        image.rgba.assign(std::size_t(options.width) * std::size_t(options.height) * 4, 0.0f);
    }
    ProbeFrame frame(scene, options);
    // Tile by tile in GL window coordinates, so that each tile's depth test runs once.
    for (int tileY = 0; tileY < options.height; tileY += kTileSize)
        for (int tileX = 0; tileX < options.width; tileX += kTileSize)
            for (int glY = tileY; glY < std::min(options.height, tileY + kTileSize); ++glY)
                for (int x = tileX; x < std::min(options.width, tileX + kTileSize); ++x) {
                    int y = options.height - 1 - glY;
                    PixelProbe p = frame.probe(x, y);
                    if (!p.covered) continue;
                    for (std::size_t i = 0; i < aovs.size(); ++i) {
                        glm::vec3 v = valueOf(p, aovs[i], scene.camera);
                        float* px = &out[i].rgba[(std::size_t(y) * std::size_t(options.width) + std::size_t(x)) * 4];
                        px[0] = v.x, px[1] = v.y, px[2] = v.z, px[3] = 1.0f;
                    }
                }
    return out;
}

Image aovToImage(const FloatImage& f, Aov aov) {
    Image image(f.width, f.height);
    for (std::size_t i = 0; i < image.pixels.size(); i += 4) {
        for (std::size_t c = 0; c < 3; ++c) {
            float v = f.rgba[i + c];
            image.pixels[i + c] = shading::toUnorm8(isSignedVector(aov) ? v * 0.5f + 0.5f : v);
        }
        image.pixels[i + 3] = shading::toUnorm8(f.rgba[i + 3]);
    }
    return image;
}

} // namespace phong::soft
