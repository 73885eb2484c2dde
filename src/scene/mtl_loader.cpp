// MTL → Material (see mtl_loader.hpp). The mapping to the chapter's names:
//
//   Ka → ma      Kd → md factor      Ks → ms      Ke → me      Ns → sh
//   map_Kd → md's map      map_Ks → ms's map (grey: its red channel)      map_Ke → me's map
//   d → opacity, Tr → 1 − opacity (read and kept; nothing draws it yet)
//
// A statement missing from a block keeps phong's default (material.hpp), the same the command
// line uses. Colours take 1 number (grey) or 3 (RGB), each ≥ 0. `Ns 0`, which exporters write
// for "no highlight to speak of", becomes sh = 1, the broadest highlight: the model needs
// sh > 0 (GLSL's pow(0, 0) is undefined, and an exponent of 0 would add Ks everywhere).
// Statements that describe what the chapter's model has no term for (illum, Ni, Tf, the other
// maps, PBR extensions) are accepted and ignored; any other keyword is an error.
//
// Map options: -s and -o (scale and offset of u, v; w is read and ignored) and -clamp on|off
// are applied; the others of the MTL spec (-bm, -mm, -blendu, …) change how a renderer
// with more terms would use the map, so each is a one-line warning and otherwise ignored.

#include "scene/mtl_loader.hpp"

#include "image/png.hpp"
#include "scene/load_warnings.hpp"
#include "scene/obj_parse.hpp"
#include "scene/texture_path.hpp"

#include <array>
#include <charconv>
#include <filesystem>

namespace phong::obj {
namespace {

constexpr float kShininessForNs0 = 1.0f;

constexpr std::array<std::string_view, 24> kIgnored{
    "illum", "Ni", "Tf", "map_Ka", "map_Ns", "map_d", "map_Bump", "map_bump", "bump",   "disp",   "decal",  "refl",
    "norm",  "Pr", "Pm", "Ps",     "Pc",     "Pcr",   "aniso",    "anisor",   "map_Pr", "map_Pm", "map_Ps", "map_Tr"};

// The map options of the MTL spec and how many arguments each takes (−s, −o, −t: 1 to 3).
struct MapOption {
    std::string_view name;
    std::size_t minArgs, maxArgs;
};
constexpr std::array<MapOption, 13> kMapOptions{{{"-s", 1, 3},
                                                 {"-o", 1, 3},
                                                 {"-clamp", 1, 1},
                                                 {"-blendu", 1, 1},
                                                 {"-blendv", 1, 1},
                                                 {"-bm", 1, 1},
                                                 {"-boost", 1, 1},
                                                 {"-cc", 1, 1},
                                                 {"-imfchan", 1, 1},
                                                 {"-mm", 2, 2},
                                                 {"-t", 1, 3},
                                                 {"-texres", 1, 1},
                                                 {"-type", 1, 1}}};

bool ignored(std::string_view keyword) {
    for (std::string_view k : kIgnored)
        if (k == keyword) return true;
    return false;
}

bool isNumber(std::string_view token) {
    float x;
    auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), x);
    return ec == std::errc() && end == token.data() + token.size();
}

glm::vec3 colour(const StatementReader& in, const Statement& s) {
    std::string keyword(s.keyword);
    if (!s.args.empty() && (s.args[0] == "spectral" || s.args[0] == "xyz"))
        throw in.error(s, "'" + keyword + " " + std::string(s.args[0]) + "' is not supported (only RGB)");
    if (s.args.size() != 1 && s.args.size() != 3)
        throw in.error(s, "'" + keyword + "' needs 1 or 3 numbers, got " + std::to_string(s.args.size()));
    glm::vec3 c = s.args.size() == 1 ? glm::vec3(in.number(s, s.args[0])) : in.vec3(s, 0);
    if (c.r < 0.0f || c.g < 0.0f || c.b < 0.0f) throw in.error(s, "'" + keyword + "' must not be negative");
    return c;
}

float shininess(const StatementReader& in, const Statement& s) {
    if (s.args.size() != 1) throw in.error(s, "'Ns' needs 1 number, got " + std::to_string(s.args.size()));
    float ns = in.number(s, s.args[0]);
    if (ns < 0.0f) throw in.error(s, "'Ns' must not be negative");
    return ns == 0.0f ? kShininessForNs0 : ns;
}

// `d [-halo] F` or `Tr F`, F in [0, 1] → opacity.
float opacity(const StatementReader& in, const Statement& s, LoadWarnings& warnings) {
    std::string keyword(s.keyword);
    std::vector<std::string_view> args = s.args;
    if (!args.empty() && keyword == "d" && args[0] == "-halo") {
        warnings.warn(in.path(), s.line, "d -halo", "'d' option '-halo' ignored");
        args.erase(args.begin());
    }
    if (args.size() != 1) throw in.error(s, "'" + keyword + "' needs 1 number, got " + std::to_string(args.size()));
    float x = in.number(s, args[0]);
    if (x < 0.0f || x > 1.0f) throw in.error(s, "'" + keyword + "' must be in [0, 1]");
    return keyword == "d" ? x : 1.0f - x;
}

// map_Kd / map_Ks / map_Ke: options, then the file name (which may contain spaces).
void textureMap(const StatementReader& in, const Statement& s, MtlEntry& entry, MapRef& map, LoadWarnings& warnings) {
    std::string keyword(s.keyword);
    std::size_t i = 0;
    glm::vec2 scale{1.0f}, offset{0.0f};
    bool transformed = false;
    while (i < s.args.size() && s.args[i].size() > 1 && s.args[i][0] == '-' && !isNumber(s.args[i])) {
        std::string_view name = s.args[i];
        const MapOption* option = nullptr;
        for (const MapOption& o : kMapOptions)
            if (o.name == name) option = &o;
        if (!option) throw in.error(s, "'" + keyword + "' option '" + std::string(name) + "' is unknown");
        std::size_t first = ++i;
        while (i < s.args.size() && i - first < option->maxArgs &&
               (option->maxArgs == 1 || option->minArgs == 2 || isNumber(s.args[i])))
            ++i;
        if (i - first < option->minArgs || i >= s.args.size())
            throw in.error(s, "'" + keyword + "' option '" + std::string(name) + "' needs " +
                                  std::to_string(option->minArgs) + " value(s) and a file name after it");
        if (name == "-s" || name == "-o") {
            glm::vec2& target = name == "-s" ? scale : offset;
            target.x = in.number(s, s.args[first]);
            if (i - first >= 2)
                target.y = in.number(s, s.args[first + 1]);
            else if (name == "-s")
                target.y = target.x; // one number: a uniform scale
            transformed = true;
        } else if (name == "-clamp") {
            if (s.args[first] != "on" && s.args[first] != "off")
                throw in.error(s, "'" + keyword + "' option '-clamp' needs on or off");
            map.clamp = s.args[first] == "on";
        } else {
            std::string what = "'" + keyword + "' option '" + std::string(name) + "' ignored";
            warnings.warn(in.path(), s.line, what, what);
        }
    }
    if (i >= s.args.size()) throw in.error(s, "'" + keyword + "' needs a file name");
    if (transformed && entry.uvTransform && (scale != entry.uvScale || offset != entry.uvOffset))
        warnings.warn(in.path(), s.line, "map -s/-o",
                      "'" + keyword +
                          "' -s/-o differ from an earlier map's; the first are used (one uv set per material)");
    else if (transformed) {
        entry.uvScale = scale;
        entry.uvOffset = offset;
        entry.uvTransform = true;
    }
    std::string_view rest = s.rest.substr(std::size_t(s.args[i].data() - s.rest.data()));
    map.path = std::string(rest);
    map.line = s.line;
    entry.mtlPath = in.path();
}

} // namespace

void parseMtl(const std::string& path, std::string text, MaterialLibrary& library, LoadWarnings& warnings) {
    StatementReader in(path, std::move(text));
    if (in.hadByteOrderMark()) warnings.warn(path, 1, "BOM", "UTF-8 byte-order mark ignored");
    MtlEntry* current = nullptr;
    Statement s;
    while (in.next(s)) {
        if (s.keyword == "newmtl") {
            if (s.rest.empty()) throw in.error(s, "'newmtl' needs a material name");
            auto [it, added] = library.try_emplace(std::string(s.rest));
            if (!added) throw in.error(s, "material '" + std::string(s.rest) + "' is defined twice");
            current = &it->second;
            continue;
        }
        if (ignored(s.keyword)) continue;
        bool known = s.keyword == "Ka" || s.keyword == "Kd" || s.keyword == "Ks" || s.keyword == "Ke" ||
                     s.keyword == "Ns" || s.keyword == "d" || s.keyword == "Tr" || s.keyword == "map_Kd" ||
                     s.keyword == "map_Ks" || s.keyword == "map_Ke";
        if (!known) throw in.error(s, "unsupported statement '" + std::string(s.keyword) + "'");
        if (!current) throw in.error(s, "'" + std::string(s.keyword) + "' before any 'newmtl'");
        Material& m = current->material;
        if (s.keyword == "Ka")
            m.ambient = colour(in, s);
        else if (s.keyword == "Kd")
            m.diffuse = colour(in, s);
        else if (s.keyword == "Ks")
            m.specular = colour(in, s);
        else if (s.keyword == "Ke")
            m.emissive = colour(in, s);
        else if (s.keyword == "Ns")
            m.shininess = shininess(in, s);
        else if (s.keyword == "d" || s.keyword == "Tr")
            m.opacity = opacity(in, s, warnings);
        else if (s.keyword == "map_Kd")
            textureMap(in, s, *current, current->diffuseMap, warnings);
        else if (s.keyword == "map_Ks")
            textureMap(in, s, *current, current->specularMap, warnings);
        else
            textureMap(in, s, *current, current->emissiveMap, warnings);
    }
}

namespace {

std::shared_ptr<const Texture> readMap(const MtlEntry& entry, const MapRef& map, const char* keyword,
                                       TextureCache& cache, LoadWarnings& warnings) {
    if (map.path.empty()) return nullptr;
    TextureFile file = findTextureFile(std::filesystem::path(entry.mtlPath).parent_path().string(), map.path);
    std::string named = std::string(keyword) + " '" + map.path + "'";
    if (file.path.empty()) {
        warnings.warn(entry.mtlPath, map.line, "missing texture", named + ": no such file; drawn without it");
        return nullptr;
    }
    if (!file.replaced.empty()) warnings.warn(entry.mtlPath, map.line, "texture name", named + ": " + file.replaced);
    std::string key = std::filesystem::path(file.path).lexically_normal().string();
    auto [it, added] = cache.try_emplace({key, map.clamp});
    if (added) {
        try {
            Texture texture = Texture::fromImage(readImage(file.path), file.path);
            texture.wrap = map.clamp ? Wrap::ClampToEdge : Wrap::Repeat;
            it->second = std::make_shared<const Texture>(std::move(texture));
        } catch (const Error& e) {
            cache.erase(it);
            // Both places matter: the line that named the map, and what is wrong with the image.
            throw inputError(entry.mtlPath, map.line, std::string(keyword) + ": " + e.what());
        }
    }
    return it->second;
}

} // namespace

Material resolveMaterial(const MtlEntry& entry, TextureCache& cache, LoadWarnings& warnings) {
    Material material = entry.material;
    material.diffuseMap = readMap(entry, entry.diffuseMap, "map_Kd", cache, warnings);
    material.specularMap = readMap(entry, entry.specularMap, "map_Ks", cache, warnings);
    material.emissiveMap = readMap(entry, entry.emissiveMap, "map_Ke", cache, warnings);
    return material;
}

} // namespace phong::obj
