// MTL → Material (see mtl_loader.hpp). The mapping to the chapter's names:
//
//   Ka → ma      Kd → md factor      Ks → ms      Ke → me      Ns → sh      map_Kd → md's map
//
// A statement missing from a block keeps phong's default (material.hpp), the same the command
// line uses. Colours take 1 number (grey) or 3 (RGB), each ≥ 0. `Ns 0`, which exporters write
// for "no highlight to speak of", becomes sh = 1, the broadest highlight: the model needs
// sh > 0 (GLSL's pow(0, 0) is undefined, and an exponent of 0 would add Ks everywhere).
// Statements that describe what the chapter's model has no term for (illum, d, Tr, Ni, Tf,
// the other maps, PBR extensions) are accepted and ignored; any other keyword is an error.

#include "scene/mtl_loader.hpp"

#include "image/png.hpp"
#include "scene/obj_parse.hpp"

#include <array>
#include <filesystem>

namespace phong::obj {
namespace {

constexpr float kShininessForNs0 = 1.0f;

constexpr std::array<std::string_view, 28> kIgnored{
    "illum",    "d",        "Tr",    "Ni",     "Tf",     "map_Ka", "map_Ks", "map_Ke", "map_Ns", "map_d",
    "map_Bump", "map_bump", "bump",  "disp",   "decal",  "refl",   "norm",   "Pr",     "Pm",     "Ps",
    "Pc",       "Pcr",      "aniso", "anisor", "map_Pr", "map_Pm", "map_Ps", "map_Tr"};

bool ignored(std::string_view keyword) {
    for (std::string_view k : kIgnored)
        if (k == keyword) return true;
    return false;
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

void colourMap(const StatementReader& in, const Statement& s, MtlEntry& entry) {
    if (s.rest.empty()) throw in.error(s, "'map_Kd' needs a file name");
    // Options (-s, -o, -clamp, -bm …) would change how the map is sampled; silently
    // dropping them would draw something else than the file asks for.
    if (s.rest.front() == '-') throw in.error(s, "'map_Kd' option '" + std::string(s.args[0]) + "' is not supported");
    std::filesystem::path map(s.rest);
    entry.mapPath = (map.is_absolute() ? map : std::filesystem::path(in.path()).parent_path() / map).string();
    entry.mtlPath = in.path();
    entry.mapLine = s.line;
}

} // namespace

void parseMtl(const std::string& path, std::string text, MaterialLibrary& library) {
    StatementReader in(path, std::move(text));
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
                     s.keyword == "Ns" || s.keyword == "map_Kd";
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
        else
            colourMap(in, s, *current);
    }
}

Material resolveMaterial(const MtlEntry& entry, TextureCache& cache) {
    Material material = entry.material;
    if (entry.mapPath.empty()) return material;
    std::string key = std::filesystem::path(entry.mapPath).lexically_normal().string();
    auto [it, added] = cache.try_emplace(key);
    if (added) {
        try {
            it->second = std::make_shared<const Texture>(Texture::fromImage(readImage(entry.mapPath), entry.mapPath));
        } catch (const Error& e) {
            cache.erase(it);
            // Both places matter: the line that named the map, and what is wrong with the image.
            throw inputError(entry.mtlPath, entry.mapLine, std::string("map_Kd: ") + e.what());
        }
    }
    material.diffuseMap = it->second;
    return material;
}

} // namespace phong::obj
