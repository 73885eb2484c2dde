// MESH on the command line → the objects to draw (DESIGN.md §3).
//
// Consumes: `builtin:teapot|sphere|cube|plane[:LEVEL]`, or a path to a mesh file. LEVEL is
//           the tessellation: the teapot's segments per patch side (1..256, default 16), the
//           sphere's rings (2..2048, default 64; segments = 2·rings, so `builtin:sphere:500`
//           has about a million triangles).
// Produces: Objects with world = identity. The built-ins wear the brick colour map, so that
//           the chapter's texturing shows on every one of them; files bring their own materials
//           (and glTF files their lights).

#include "scene/assets.hpp"
#include "scene/mesh_formats.hpp"

#include <phong/error.hpp>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <string_view>

namespace phong {
namespace {

constexpr std::string_view kBuiltinPrefix = "builtin:";

// The LEVEL after the name's colon, or `fallback` when there is none.
int builtinLevel(const std::string& spec, std::string_view level, int fallback, int lo, int hi) {
    if (level.empty()) return fallback;
    int value = 0;
    auto [ptr, ec] = std::from_chars(level.data(), level.data() + level.size(), value);
    if (ec != std::errc() || ptr != level.data() + level.size() || value < lo || value > hi)
        throw usageError("MESH: '" + spec + "': tessellation level must be " + std::to_string(lo) + ".." +
                         std::to_string(hi));
    return value;
}

std::vector<Object> builtin(const std::string& spec) {
    std::string_view rest = std::string_view(spec).substr(kBuiltinPrefix.size());
    std::size_t colon = rest.find(':');
    std::string_view name = rest.substr(0, colon);
    std::string_view level = colon == std::string_view::npos ? std::string_view() : rest.substr(colon + 1);
    if (colon != std::string_view::npos && level.empty())
        throw usageError("MESH: '" + spec + "': expected builtin:NAME:LEVEL");
    Mesh mesh;
    if (name == "teapot")
        mesh = makeTeapot(builtinLevel(spec, level, 16, 1, 256));
    else if (name == "sphere") {
        int rings = builtinLevel(spec, level, 64, 2, 2048); // 4·2048² triangles: within kMaxTriangles
        mesh = makeSphere(12.0f, rings, 2 * rings);
    } else if (name == "cube" && level.empty())
        mesh = makeCube();
    else if (name == "plane" && level.empty())
        mesh = makePlane();
    else
        throw usageError("MESH: unknown built-in '" + spec +
                         "' (accepted: teapot[:LEVEL], sphere[:LEVEL], cube, plane)");
    Object object;
    object.mesh = std::make_shared<const Mesh>(std::move(mesh));
    object.material.diffuseMap = brickTexture();
    return {std::move(object)};
}

bool endsWithNoCase(std::string_view text, std::string_view suffix) {
    return text.size() >= suffix.size() &&
           std::equal(suffix.begin(), suffix.end(), text.end() - std::ptrdiff_t(suffix.size()),
                      [](char a, char b) { return std::tolower((unsigned char)a) == std::tolower((unsigned char)b); });
}

} // namespace

LoadedAsset loadAsset(const std::string& spec, const LoadOptions& options) {
    if (spec.starts_with(kBuiltinPrefix)) return {builtin(spec), {}, {}};
    if (endsWithNoCase(spec, ".obj")) return {loadObj(spec, options), {}, {}};
    if (endsWithNoCase(spec, ".gltf") || endsWithNoCase(spec, ".glb")) return loadGltf(spec, options);
    if (endsWithNoCase(spec, ".ply")) return {loadPly(spec, options), {}, {}};
    if (endsWithNoCase(spec, ".stl")) return {loadStl(spec, options), {}, {}};
    throw inputError(spec, 0, "unknown mesh format (accepted: .obj, .gltf, .glb, .ply, .stl, builtin:...)");
}

std::vector<Object> loadMesh(const std::string& spec, const LoadOptions& options) {
    return loadAsset(spec, options).objects;
}

} // namespace phong
