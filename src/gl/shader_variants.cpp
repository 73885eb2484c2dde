// Assembles shader variants from the embedded shaders/ files (see shader_variants.hpp): the
// key's #defines, then the text with its #includes expanded.
#include "gl/shader_variants.hpp"

#include "gl/shader_source.hpp"

#include <phong/error.hpp>

#include <algorithm>
#include <cctype>
#include <functional>

namespace phong::gl {

namespace {

std::string_view embedded(std::string_view file) {
    std::string_view text = shaderSource(file);
    if (text.empty()) throw backendError("gl: shader " + std::string(file) + " is not embedded in the binary");
    return text;
}

// Replaces each line `#include "NAME"` with the embedded text of NAME, itself expanded.
// The depth bound catches a file that includes itself.
std::string expandIncludes(std::string_view text, std::string_view file, int depth = 0) {
    if (depth > 8) throw backendError("gl: shader " + std::string(file) + ": #include nested too deeply");
    constexpr std::string_view directive = "#include \"";
    std::string out;
    std::size_t pos = 0;
    while (pos < text.size()) {
        std::size_t end = text.find('\n', pos);
        std::size_t next = end == std::string_view::npos ? text.size() : end + 1;
        std::string_view line = text.substr(pos, next - pos);
        if (line.starts_with(directive)) {
            std::size_t close = line.find('"', directive.size());
            std::string_view name = line.substr(directive.size(), close - directive.size());
            out += expandIncludes(embedded(name), name, depth + 1);
            if (!out.ends_with('\n')) out += '\n';
        } else {
            out += line;
        }
        pos = next;
    }
    return out;
}

} // namespace

std::string_view shadingDefine(Shading shading) {
    switch (shading) {
    case Shading::Fragment:
        return "PHONG_SHADING_FRAGMENT";
    case Shading::Vertex:
        return "PHONG_SHADING_VERTEX";
    case Shading::None:
        return "PHONG_SHADING_NONE";
    case Shading::Flat:
        return "PHONG_SHADING_FLAT";
    }
    return "PHONG_SHADING_FRAGMENT";
}

std::string aovDefine(std::string_view aov) {
    std::string define = "PHONG_AOV_";
    for (char c : aov) define += char(std::toupper(static_cast<unsigned char>(c)));
    return define;
}

VariantKey VariantKey::forFrame(std::span<const Light> lights, const RenderOptions& options, std::string_view aov) {
    VariantKey key;
    key.shading = options.shading;
    key.aov = std::string(aov);
    // More lights than the block holds is makeLightBlock's error, raised before any draw.
    key.lightCount = int(std::min(lights.size(), key.lightTypes.size()));
    for (int i = 0; i < key.lightCount; ++i) key.lightTypes[std::size_t(i)] = lights[std::size_t(i)].type;
    key.blinn = options.specular == SpecularModel::Blinn;
    key.twoSided = options.twoSided;
    return key;
}

std::size_t VariantKeyHash::operator()(const VariantKey& key) const {
    std::size_t h = std::hash<std::string>()(key.aov);
    auto mix = [&h](std::size_t v) { h ^= v + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2); };
    mix(std::size_t(key.shading));
    mix(std::size_t(key.lightCount));
    for (int i = 0; i < key.lightCount; ++i) mix(std::size_t(key.lightTypes[std::size_t(i)]));
    mix(std::size_t(key.blinn) | std::size_t(key.twoSided) << 1 | std::size_t(key.colorMap) << 2 |
        std::size_t(key.specularMap) << 3 | std::size_t(key.emissiveMap) << 4 | std::size_t(key.shadows) << 5 |
        std::size_t(key.vertexColours) << 6);
    return h;
}

namespace {

const char* lightTypeName(LightType type) {
    switch (type) {
    case LightType::Directional:
        return "kDirectional";
    case LightType::Point:
        return "kPoint";
    case LightType::Spot:
        return "kSpot";
    }
    return "kDirectional";
}

std::string define(std::string_view name, std::string_view value) {
    return "#define " + std::string(name) + " " + std::string(value) + "\n";
}

} // namespace

std::string variantDefines(const VariantKey& key) {
    std::string out = define(shadingDefine(key.shading), "1");
    if (!key.aov.empty()) out += define("PHONG_AOV", "1") + define(aovDefine(key.aov), "1");
    std::string types, lights;
    for (int i = 0; i < key.lightCount; ++i) {
        types += std::string(lightTypeName(key.lightTypes[std::size_t(i)])) + ", ";
        lights += "PHONG_LIGHT(" + std::to_string(i) + ") ";
    }
    auto trimmed = [](const std::string& list) { return list.empty() ? list : list.substr(0, list.size() - 1); };
    out += define("PHONG_LIGHT_COUNT", std::to_string(key.lightCount));
    out += define("PHONG_LIGHT_TYPES", trimmed(types));
    out += define("PHONG_LIGHTS", trimmed(lights));
    out += define("PHONG_BLINN", key.blinn ? "true" : "false");
    out += define("PHONG_TWO_SIDED", key.twoSided ? "true" : "false");
    out += define("PHONG_COLOR_MAP", key.colorMap ? "1" : "0");
    out += define("PHONG_SPECULAR_MAP", key.specularMap ? "1" : "0");
    out += define("PHONG_EMISSIVE_MAP", key.emissiveMap ? "1" : "0");
    // Only where the mesh has colours: a mesh without compiles today's text, byte for byte.
    if (key.vertexColours) out += define("PHONG_VERTEX_COLOURS", "1");
    return out;
}

std::string variantName(const VariantKey& key) {
    std::string name = std::string(shadingDefine(key.shading));
    if (!key.aov.empty()) name += ", " + aovDefine(key.aov);
    name += ", " + std::to_string(key.lightCount) + " light" + (key.lightCount == 1 ? "" : "s");
    for (int i = 0; i < key.lightCount; ++i)
        name += std::string(i ? " " : " (") + std::string(lightTypeName(key.lightTypes[std::size_t(i)])).substr(1);
    if (key.lightCount > 0) name += ")";
    if (key.blinn) name += ", Blinn";
    if (key.twoSided) name += ", two-sided";
    name += std::string(", maps:") + (key.colorMap ? " colour" : "") + (key.specularMap ? " specular" : "") +
            (key.emissiveMap ? " emissive" : "");
    if (key.shadows) name += ", shadows";
    if (key.vertexColours) name += ", vertex colours";
    return name;
}

std::string shaderVariant(std::string_view file, const VariantKey& key) {
    std::string text = expandIncludes(embedded(file), file);
    // GLSL ES requires #version to be the first line; the key's #defines go right after.
    if (!text.starts_with("#version"))
        throw backendError("gl: shader " + std::string(file) + " does not start with #version");
    std::string defines = variantDefines(key);
    // Shadow maps are read per fragment only: the vertex stage never declares their samplers.
    if (key.shadows && file == "phong.frag") defines += define("PHONG_SHADOWS", "1");
    text.insert(text.find('\n') + 1, defines);
    return text;
}

std::string shaderVariant(std::string_view file, Shading shading, std::string_view aov) {
    VariantKey key;
    key.shading = shading;
    key.aov = std::string(aov);
    return shaderVariant(file, key);
}

} // namespace phong::gl
