// glTF 2.0 → phong::Objects and Lights (our own reader; DESIGN.md §5).
//
// Consumes: a .gltf/.glb (gltf_document), its accessors (gltf_accessors) and materials
//           (gltf_materials).
// Produces: one Object per triangle primitive per node that draws it, world = the product of
//           the node matrices from the root down (parent × child); the KHR_lights_punctual
//           lights of the nodes, placed by the same matrices.
//
// Decisions (docs/design-notes.md, "glTF"):
// - Scene: `scene`, else scene 0, else every root node (a node no other lists as a child).
// - Primitives whose mode is not TRIANGLES (4) are skipped with a warning: a file with a few
//   helper lines still shows its surfaces. A file with no triangles at all is an error.
// - No NORMAL: flat normals, as the glTF spec requires (each triangle gets its own vertices).
// - Morph targets at the mesh's default weights; cameras placed by their first node, for
//   --camera (gltf_cameras.hpp).
// - uv as is: glTF's (0,0) is the image's top-left, phong's internal convention.
// - COLOR_0 multiplies md (Mesh::colours); its alpha is dropped (phong draws opaque).
//   Morph targets' COLOR_0 deltas are not applied. doubleSided: gltf_materials.cpp.
// - Lights: sd = ss = color × intensity, sa = 0 (glTF lights have no ambient part); point and
//   spot fall off as 1/d² (kq = 1), glTF's physical law; `range` is ignored.

#include "scene/assets.hpp"
#include "scene/gltf_accessors.hpp"
#include "scene/gltf_cameras.hpp"
#include "scene/gltf_materials.hpp"
#include "scene/load_warnings.hpp"

#include <phong/limits.hpp>

#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <map>

namespace phong {
namespace {

using gltf::GltfDocument;
using json::Value;

constexpr int kTriangles = 4;

// The primitives of one glTF mesh, each made once and shared by every node that draws it.
using Primitives = std::vector<Object>;

Mesh flatShaded(const Mesh& indexed) {
    Mesh flat;
    flat.name = indexed.name;
    for (std::size_t t = 0; t + 2 < indexed.indices.size(); t += 3) {
        glm::vec3 p[3];
        for (int k = 0; k < 3; ++k) p[k] = indexed.positions[indexed.indices[t + std::size_t(k)]];
        glm::vec3 n = glm::cross(p[1] - p[0], p[2] - p[0]);
        n = glm::length(n) > 0.0f ? glm::normalize(n) : glm::vec3(0.0f, 1.0f, 0.0f);
        for (int k = 0; k < 3; ++k) {
            std::uint32_t i = indexed.indices[t + std::size_t(k)];
            flat.indices.push_back(std::uint32_t(flat.positions.size()));
            flat.positions.push_back(p[k]);
            flat.normals.push_back(n);
            if (!indexed.uvs.empty()) flat.uvs.push_back(indexed.uvs[i]);
            if (indexed.hasColours()) flat.colours.push_back(indexed.colours[i]);
        }
    }
    return flat;
}

// Morph targets at the mesh's default `weights` (glTF 2.0 §3.7.2.2): POSITION and NORMAL
// displaced by Σ weight·delta. Every target accessor is read (and so validated), weight 0 too.
void applyMorphTargets(GltfDocument& doc, const Value& primitive, const Value& meshValue, Mesh& mesh,
                       std::vector<glm::vec3>& normals) {
    std::optional<Value> targets = primitive.find("targets");
    if (!targets) return;
    std::vector<float> weights(targets->size(), 0.0f);
    if (std::optional<Value> w = meshValue.find("weights"); w && targets->size() > 0)
        weights = w->numbers(targets->size());
    for (std::size_t t = 0; t < targets->size(); ++t) {
        Value target = (*targets)[t].expectObject();
        auto displace = [&](const char* name, std::vector<glm::vec3>& base) {
            std::optional<Value> ref = target.find(name);
            if (!ref) return;
            std::vector<glm::vec3> delta = gltf::readVec3(doc, *ref);
            if (delta.size() != mesh.positions.size())
                throw ref->error("has " + std::to_string(delta.size()) + " elements, POSITION has " +
                                 std::to_string(mesh.positions.size()));
            for (std::size_t i = 0; i < base.size() && weights[t] != 0.0f; ++i) base[i] += weights[t] * delta[i];
        };
        displace("POSITION", mesh.positions);
        displace("NORMAL", normals);
    }
}

Mesh readPrimitive(GltfDocument& doc, const Value& primitive, const Value& meshValue, std::string name) {
    Value attributes = primitive.get("attributes").expectObject();
    Mesh mesh;
    mesh.name = std::move(name);
    mesh.positions = gltf::readVec3(doc, attributes.get("POSITION"));
    std::size_t n = mesh.positions.size();
    auto sameCount = [&](const Value& where, std::size_t got) {
        if (got != n) throw where.error("has " + std::to_string(got) + " elements, POSITION has " + std::to_string(n));
    };
    if (std::optional<Value> uv = attributes.find("TEXCOORD_0")) {
        mesh.uvs = gltf::readUv(doc, *uv);
        sameCount(*uv, mesh.uvs.size());
    }
    if (std::optional<Value> colour = attributes.find("COLOR_0")) {
        mesh.colours = gltf::readColours(doc, *colour);
        sameCount(*colour, mesh.colours.size());
    }
    if (std::optional<Value> indices = primitive.find("indices")) {
        mesh.indices = gltf::readIndices(doc, *indices, n);
    } else {
        for (std::size_t i = 0; i < n; ++i) mesh.indices.push_back(std::uint32_t(i));
    }
    if (mesh.indices.size() % 3 != 0)
        throw primitive.error(std::to_string(mesh.indices.size()) + " vertices do not make whole triangles");
    std::optional<Value> normal = attributes.find("NORMAL");
    if (normal) {
        mesh.normals = gltf::readVec3(doc, *normal);
        sameCount(*normal, mesh.normals.size());
    }
    applyMorphTargets(doc, primitive, meshValue, mesh, mesh.normals);
    for (const glm::vec3& p : mesh.positions)
        if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
            throw primitive.error("morph targets move a position past float's range");
    if (!normal) return flatShaded(mesh);
    for (glm::vec3& v : mesh.normals) v = glm::length(v) > 0.0f ? glm::normalize(v) : glm::vec3(0.0f, 1.0f, 0.0f);
    return mesh;
}

Primitives readMesh(GltfDocument& doc, gltf::MaterialReader& materials, std::size_t index, LoadWarnings& warnings) {
    Value mesh = doc.item("meshes", index);
    Value list = mesh.get("primitives");
    if (list.size() == 0) throw list.error("expected at least one primitive");
    std::string name = mesh.find("name") ? mesh.get("name").string() : "mesh " + std::to_string(index);
    Primitives out;
    for (std::size_t p = 0; p < list.size(); ++p) {
        Value primitive = list[p].expectObject();
        if (std::optional<Value> mode = primitive.find("mode"); mode && mode->index() != kTriangles) {
            warnings.warn(doc.path(), 0, "mode " + std::to_string(mode->index()),
                          primitive.pointer() + ": mode " + std::to_string(mode->index()) +
                              " skipped (only TRIANGLES, mode 4, is drawn)");
            continue;
        }
        std::optional<std::size_t> materialIndex;
        if (std::optional<Value> m = primitive.find("material"))
            materialIndex = m->indexBelow(doc.count("materials"), "materials");
        Object object;
        object.mesh = std::make_shared<const Mesh>(readPrimitive(doc, primitive, mesh, name));
        object.material = materials.material(materialIndex);
        out.push_back(std::move(object));
    }
    return out;
}

glm::mat4 localMatrix(const Value& node) {
    if (std::optional<Value> matrix = node.find("matrix")) {
        if (node.find("translation") || node.find("rotation") || node.find("scale"))
            throw node.error("has both a matrix and translation/rotation/scale");
        return glm::make_mat4(matrix->numbers(16).data()); // column-major, like GLM
    }
    glm::vec3 t{0.0f}, s{1.0f};
    glm::quat r{1.0f, 0.0f, 0.0f, 0.0f};
    if (std::optional<Value> v = node.find("translation")) t = v->vec3();
    if (std::optional<Value> v = node.find("scale")) s = v->vec3();
    if (std::optional<Value> v = node.find("rotation")) {
        std::vector<float> q = v->numbers(4); // glTF: x, y, z, w
        r = glm::quat(q[3], q[0], q[1], q[2]);
        if (!(glm::length(r) > 0.0f)) throw v->error("expected a unit quaternion [x, y, z, w]");
        r = glm::normalize(r);
    }
    // T · R · S: scale first, then rotate, then translate (glTF 2.0 §3.5.3).
    return glm::translate(glm::mat4(1.0f), t) * glm::mat4_cast(r) * glm::scale(glm::mat4(1.0f), s);
}

// The KHR_lights_punctual lights in their node's frame: at the origin, shining along −Z.
std::vector<Light> readLights(GltfDocument& doc) {
    std::optional<Value> extensions = doc.root().find("extensions");
    std::optional<Value> punctual = extensions ? extensions->find("KHR_lights_punctual") : std::nullopt;
    if (!punctual) return {};
    Value list = punctual->get("lights");
    std::vector<Light> lights;
    for (std::size_t i = 0; i < list.size(); ++i) {
        Value l = list[i].expectObject();
        Light light;
        std::string type = l.get("type").string();
        glm::vec3 colour = l.find("color") ? l.get("color").colour() : glm::vec3(1.0f);
        float intensity = 1.0f;
        if (std::optional<Value> v = l.find("intensity")) {
            intensity = float(v->number());
            if (intensity < 0.0f) throw v->error("expected a number ≥ 0");
        }
        light.diffuse = light.specular = colour * intensity;
        light.ambient = glm::vec3(0.0f);
        light.attenuation = {0.0f, 0.0f, 1.0f};
        if (type == "directional") {
            light.type = LightType::Directional;
        } else if (type == "point") {
            light.type = LightType::Point;
        } else if (type == "spot") {
            light.type = LightType::Spot;
            std::optional<Value> spot = l.find("spot");
            double inner = 0.0, outer = glm::pi<double>() / 4.0;
            if (spot && spot->find("innerConeAngle"))
                inner = spot->get("innerConeAngle").inRange(0.0, glm::pi<double>() / 2);
            if (spot && spot->find("outerConeAngle"))
                outer = spot->get("outerConeAngle").inRange(0.0, glm::pi<double>() / 2);
            if (!(inner < outer)) throw l.error("spot innerConeAngle must be less than outerConeAngle");
            light.cosInner = float(std::cos(inner));
            light.cosOuter = float(std::cos(outer));
        } else {
            throw l.get("type").error("unknown light type '" + type + "' (accepted: directional, point, spot)");
        }
        lights.push_back(light);
    }
    return lights;
}

Light placed(Light light, const glm::mat4& world) {
    glm::vec3 shines = glm::mat3(world) * glm::vec3(0.0f, 0.0f, -1.0f);
    if (!(glm::length(shines) > 0.0f)) shines = {0.0f, 0.0f, -1.0f}; // a zero scale: keep glTF's default
    shines = glm::normalize(shines);
    light.position = glm::vec3(world[3]);
    light.direction = -shines; // phong's directional light: the direction *to* the light
    light.spotDirection = shines;
    return light;
}

std::vector<std::size_t> rootNodes(GltfDocument& doc) {
    std::size_t nodes = doc.count("nodes");
    std::optional<Value> scene = doc.root().find("scene");
    if (scene || doc.count("scenes") > 0) {
        Value chosen = doc.item("scenes", scene ? scene->indexBelow(doc.count("scenes"), "scenes") : 0);
        std::vector<std::size_t> roots;
        if (std::optional<Value> list = chosen.find("nodes"))
            for (std::size_t i = 0; i < list->size(); ++i) roots.push_back((*list)[i].indexBelow(nodes, "nodes"));
        return roots;
    }
    std::vector<bool> isChild(nodes, false);
    for (std::size_t i = 0; i < nodes; ++i)
        if (std::optional<Value> children = doc.item("nodes", i).find("children"))
            for (std::size_t c = 0; c < children->size(); ++c)
                isChild[(*children)[c].indexBelow(nodes, "nodes")] = true;
    std::vector<std::size_t> roots;
    for (std::size_t i = 0; i < nodes; ++i)
        if (!isChild[i]) roots.push_back(i);
    return roots;
}

} // namespace

LoadedAsset loadGltf(const std::string& path, const LoadOptions& options) {
    GltfDocument doc(path, options.allowAnyPath);
    LoadWarnings warnings(options);
    gltf::MaterialReader materials(doc, warnings);
    std::vector<Light> lightTypes = readLights(doc);
    std::map<std::size_t, Primitives> meshes;
    LoadedAsset asset;
    asset.cameras.resize(doc.count("cameras"));
    std::vector<bool> cameraPlaced(asset.cameras.size(), false);
    std::size_t nodeCount = doc.count("nodes");
    std::vector<bool> visited(nodeCount, false);
    std::size_t triangles = 0;
    // Depth first with an explicit stack: a deep hierarchy must not overflow the C++ stack.
    std::vector<std::pair<std::size_t, glm::mat4>> stack;
    std::vector<std::size_t> roots = rootNodes(doc);
    for (std::size_t r = roots.size(); r-- > 0;) stack.emplace_back(roots[r], glm::mat4(1.0f)); // popped in file order
    while (!stack.empty()) {
        auto [index, parent] = stack.back();
        stack.pop_back();
        Value node = doc.item("nodes", index).expectObject();
        if (visited[index]) throw node.error("is reached twice (the node hierarchy must be a tree)");
        visited[index] = true;
        glm::mat4 world = parent * localMatrix(node);
        if (std::optional<Value> mesh = node.find("mesh")) {
            std::size_t m = mesh->indexBelow(doc.count("meshes"), "meshes");
            if (!meshes.count(m)) meshes[m] = readMesh(doc, materials, m, warnings);
            for (Object object : meshes[m]) {
                triangles += object.mesh->triangleCount(); // instances count: each node draws its mesh again
                if (triangles > kMaxTriangles)
                    throw node.error("the scene draws more than the limit of " + std::to_string(kMaxTriangles) +
                                     " triangles (kMaxTriangles)");
                object.world = world;
                asset.objects.push_back(std::move(object));
            }
        }
        if (std::optional<Value> camera = node.find("camera")) {
            std::size_t c = camera->indexBelow(asset.cameras.size(), "cameras");
            if (!cameraPlaced[c]) asset.cameras[c] = gltf::readCamera(doc, c, world);
            cameraPlaced[c] = true;
        }
        std::optional<Value> extensions = node.find("extensions");
        if (std::optional<Value> light = extensions ? extensions->find("KHR_lights_punctual") : std::nullopt)
            asset.lights.push_back(
                placed(lightTypes.at(light->get("light").indexBelow(lightTypes.size(), "lights")), world));
        if (std::optional<Value> children = node.find("children"))
            for (std::size_t c = children->size(); c-- > 0;)
                stack.emplace_back((*children)[c].indexBelow(nodeCount, "nodes"), world);
    }
    if (asset.objects.empty()) throw doc.error("contains no triangles to draw");
    return asset;
}

} // namespace phong
