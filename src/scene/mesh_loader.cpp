// MESH on the command line → the objects to draw (DESIGN.md §3).
//
// Consumes: `builtin:teapot|sphere|cube|plane`, or a path to a mesh file.
// Produces: Objects with world = identity. The built-ins wear the brick colour map, so that
//           the chapter's texturing shows on every one of them; files bring their own materials.

#include "scene/assets.hpp"

#include <phong/error.hpp>

#include <algorithm>
#include <cctype>
#include <string_view>

namespace phong {
namespace {

constexpr std::string_view kBuiltinPrefix = "builtin:";

std::vector<Object> builtin(const std::string& spec) {
    std::string_view name = std::string_view(spec).substr(kBuiltinPrefix.size());
    Mesh mesh;
    if (name == "teapot")
        mesh = makeTeapot();
    else if (name == "sphere")
        mesh = makeSphere();
    else if (name == "cube")
        mesh = makeCube();
    else if (name == "plane")
        mesh = makePlane();
    else
        throw usageError("MESH: unknown built-in '" + spec + "' (accepted: teapot, sphere, cube, plane)");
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

std::vector<Object> loadMesh(const std::string& spec) {
    if (spec.starts_with(kBuiltinPrefix)) return builtin(spec);
    if (endsWithNoCase(spec, ".obj")) return loadObj(spec);
    if (endsWithNoCase(spec, ".gltf") || endsWithNoCase(spec, ".glb"))
        throw inputError(spec, 0, "glTF is not supported yet");
    throw inputError(spec, 0, "unknown mesh format (accepted: .obj, builtin:...)");
}

} // namespace phong
