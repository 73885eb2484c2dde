// Scene files (see scene_file.hpp; the format is docs/scene.schema.json).
//
//   { "size": "800x600", "background": [R, G, B(, A)],
//     "camera":  { "eye", "at", "up", "fovy" (degrees), "near", "far" },
//     "lights":  [ { "type": "directional" | "point" | "spot", … phong::Light's fields } ],
//     "objects": [ { "mesh": "PATH" | "builtin:NAME[:LEVEL]",
//                    "transform": { "translate", "rotate", "scale" } | "matrix": [16 numbers],
//                    "material": { overrides } } ] }
//
// Transforms compose as glTF's do: world = T · R · S. `rotate` is [X, Y, Z] degrees about the
// world axes, applied x first, then y, then z (R = Rz · Ry · Rx), or {"axis", "angle"}.
// `matrix` is column-major, like glTF and GLM. A mesh file's own node matrices apply inside.
// Spot cone angles are half angles in degrees. Every check has its message in
// scene_file_test.cpp.

#include "scene/scene_file.hpp"

#include "scene/asset_cache.hpp"
#include "scene/json_value.hpp"
#include "scene/obj_parse.hpp"
#include "scene/scene_document.hpp"

#include <phong/limits.hpp>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <charconv>
#include <filesystem>

namespace phong::scene_document {

using json::Value;

namespace {
constexpr int kMaxSide = 16384; // the command line's --size limit
} // namespace

glm::ivec2 sizeOf(const Value& v) {
    std::string text = v.string();
    auto bad = [&] { return v.error("expected \"WxH\" with W and H in 1..16384"); };
    std::size_t x = text.find('x');
    if (x == std::string::npos) throw bad();
    auto side = [&](std::string_view part) {
        int value = 0;
        auto [end, ec] = std::from_chars(part.data(), part.data() + part.size(), value);
        if (part.empty() || ec != std::errc() || end != part.data() + part.size() || value < 1 || value > kMaxSide)
            throw bad();
        return value;
    };
    glm::ivec2 size{side(std::string_view(text).substr(0, x)), side(std::string_view(text).substr(x + 1))};
    if (std::uint64_t(size.x) * std::uint64_t(size.y) * kFramebufferBytesPerPixel > kMaxFramebufferBytes)
        throw v.error("\"" + text + "\" needs more than the framebuffer limit of " +
                      std::to_string(kMaxFramebufferBytes) + " bytes (kMaxFramebufferBytes: RGBA8 + depth)");
    return size;
}

glm::vec4 backgroundOf(const Value& v) {
    auto bad = [&] { return v.error("expected [R, G, B] or [R, G, B, A], each in [0, 1]"); };
    if (!v.raw().is_array() || (v.raw().size() != 3 && v.raw().size() != 4)) throw bad();
    glm::vec4 c{1.0f};
    for (std::size_t i = 0; i < v.size(); ++i) {
        const nlohmann::json& x = v.raw()[i];
        if (!x.is_number() || !(x.get<double>() >= 0.0 && x.get<double>() <= 1.0)) throw bad();
        c[int(i)] = x.get<float>();
    }
    return c;
}

namespace {

glm::vec3 nonZero(const Value& v) {
    glm::vec3 d = v.vec3();
    if (glm::length(d) == 0.0f) throw v.error("must not be the zero vector");
    return d;
}

} // namespace

Camera cameraOf(const Value& v, Camera c) {
    v.onlyKeys({"eye", "at", "up", "fovy", "near", "far"});
    if (auto x = v.find("eye")) c.eye = x->vec3();
    if (auto x = v.find("at")) c.at = x->vec3();
    if (auto x = v.find("up")) c.up = nonZero(*x);
    if (auto x = v.find("fovy")) {
        c.fovy = float(x->number());
        if (!(c.fovy > 0.0f && c.fovy < 180.0f)) throw x->error("expected degrees in (0, 180)");
    }
    if (auto x = v.find("near")) c.near = float(x->positive());
    if (auto x = v.find("far")) c.far = float(x->number());
    if (!(c.far > c.near)) throw (v.find("far") ? *v.find("far") : v).error("far must be greater than near");
    if (c.eye == c.at) throw v.error("eye must differ from at");
    if (glm::length(glm::cross(glm::normalize(c.at - c.eye), c.up)) < 1e-6f)
        throw v.error("up must not be parallel to the view direction (at minus eye)");
    return c;
}

namespace {

glm::vec3 attenuationOf(const Value& v) {
    glm::vec3 k = v.vec3();
    if (k.x < 0.0f || k.y < 0.0f || k.z < 0.0f || k == glm::vec3(0.0f))
        throw v.error("expected [kc, kl, kq], each ≥ 0, not all 0");
    return k;
}

Light lightOf(const Value& v) {
    std::string type = v.get("type").string();
    Light l;
    if (type == "directional") {
        v.onlyKeys({"type", "direction", "diffuse", "specular", "ambient", "shadow"});
        l.type = LightType::Directional;
        if (auto x = v.find("direction")) l.direction = nonZero(*x);
    } else if (type == "point" || type == "spot") {
        if (type == "point") v.onlyKeys({"type", "position", "attenuation", "diffuse", "specular", "ambient"});
        else
            v.onlyKeys({"type", "position", "attenuation", "spotDirection", "innerAngle", "outerAngle", "diffuse",
                        "specular", "ambient", "shadow"});
        l.type = type == "point" ? LightType::Point : LightType::Spot;
        if (auto x = v.find("position")) l.position = x->vec3();
        if (auto x = v.find("attenuation")) l.attenuation = attenuationOf(*x);
        if (auto x = v.find("spotDirection")) l.spotDirection = nonZero(*x);
        double inner = glm::degrees(std::acos(double(l.cosInner))), outer = glm::degrees(std::acos(double(l.cosOuter)));
        if (auto x = v.find("innerAngle")) inner = x->inRange(0.0, 90.0);
        if (auto x = v.find("outerAngle")) outer = x->inRange(0.0, 90.0);
        if (!(inner < outer)) throw v.error("innerAngle must be less than outerAngle");
        l.cosInner = float(std::cos(glm::radians(inner)));
        l.cosOuter = float(std::cos(glm::radians(outer)));
    } else {
        throw v.get("type").error("expected \"directional\", \"point\" or \"spot\"");
    }
    if (auto x = v.find("diffuse")) l.diffuse = x->colour();
    if (auto x = v.find("specular")) l.specular = x->colour();
    if (auto x = v.find("ambient")) l.ambient = x->colour();
    if (auto x = v.find("shadow")) l.castsShadow = x->boolean(); // point lights have no such key
    return l;
}

// "msaa": 1 | 4, "shadows": bool, "shadowSize": 16..8192 — render options (issue 17).
SceneFileQuality qualityOf(const Value& root) {
    SceneFileQuality q;
    if (auto v = root.find("msaa")) {
        std::size_t n = v->index();
        if (n != 1 && n != 4) throw v->error("expected 1 or 4");
        q.msaa = int(n);
    }
    if (auto v = root.find("shadows")) q.shadows = v->boolean();
    if (auto v = root.find("shadowSize")) {
        std::size_t n = v->index();
        if (n < 16 || n > 8192) throw v->error("expected an integer from 16 to 8192");
        q.shadowSize = int(n);
    }
    return q;
}

glm::mat4 rotationOf(const Value& v) {
    if (v.raw().is_object()) {
        v.onlyKeys({"axis", "angle"});
        return glm::rotate(glm::mat4(1.0f), glm::radians(float(v.get("angle").number())),
                           glm::normalize(nonZero(v.get("axis"))));
    }
    if (!v.raw().is_array()) throw v.error("expected [X, Y, Z] degrees or {\"axis\": [X, Y, Z], \"angle\": degrees}");
    glm::vec3 r = glm::radians(v.vec3());
    glm::mat4 identity(1.0f);
    return glm::rotate(identity, r.z, {0, 0, 1}) * glm::rotate(identity, r.y, {0, 1, 0}) *
           glm::rotate(identity, r.x, {1, 0, 0});
}

glm::mat4 transformOf(const Value& object) {
    std::optional<Value> matrix = object.find("matrix"), transform = object.find("transform");
    if (matrix && transform) throw object.error("give either transform or matrix, not both");
    if (matrix) return glm::make_mat4(matrix->numbers(16).data());
    if (!transform) return glm::mat4(1.0f);
    transform->onlyKeys({"translate", "rotate", "scale"});
    glm::vec3 t{0.0f}, s{1.0f};
    if (auto x = transform->find("translate")) t = x->vec3();
    if (auto x = transform->find("scale")) {
        s = x->raw().is_number() ? glm::vec3(float(x->number())) : x->vec3();
        if (s.x == 0.0f || s.y == 0.0f || s.z == 0.0f) throw x->error("expected a number or [X, Y, Z], none of them 0");
    }
    glm::mat4 r = transform->find("rotate") ? rotationOf(*transform->find("rotate")) : glm::mat4(1.0f);
    return glm::translate(glm::mat4(1.0f), t) * r * glm::scale(glm::mat4(1.0f), s);
}

std::string relativeTo(const std::string& folder, const std::string& name) {
    return (std::filesystem::path(folder) / name).string();
}

std::shared_ptr<const Texture> textureOf(const Value& v, const std::string& folder, AssetCache& assets) {
    try {
        return assets.texture(relativeTo(folder, v.string()));
    } catch (const Error& e) {
        throw v.error(e.what());
    }
}

// One element of "objects": its mesh's objects placed by its transform, wearing its material;
// the lights a glTF mesh brings, placed too.
void readObject(const Value& v, const std::string& folder, AssetCache& assets, SceneFile& out,
                std::vector<Light>& lights) {
    v.onlyKeys({"mesh", "transform", "matrix", "material"});
    std::shared_ptr<const LoadedAsset> asset = meshOf(v.get("mesh"), folder, assets);
    glm::mat4 world = transformOf(v);
    std::optional<Value> material = v.find("material");
    if (material && assets.validateOnly()) { // no objects to wear it: checked on its own
        Material unused;
        applyMaterial(*material, unused, folder, assets);
    }
    for (Object object : asset->objects) {
        object.world = world * object.world;
        if (material) applyMaterial(*material, object.material, folder, assets);
        out.scene.objects.push_back(std::move(object));
    }
    for (const Light& light : asset->lights) {
        Light placed = light;
        placed.position = glm::vec3(world * glm::vec4(light.position, 1.0f));
        placed.direction = glm::normalize(glm::mat3(world) * light.direction);
        placed.spotDirection = glm::normalize(glm::mat3(world) * light.spotDirection);
        lights.push_back(placed);
    }
}

} // namespace

std::vector<Light> lightsOf(const Value& v) {
    std::vector<Light> lights;
    for (std::size_t i = 0; i < v.size(); ++i) lights.push_back(lightOf(v[i].expectObject()));
    return lights;
}

void applyMaterial(const Value& v, Material& m, const std::string& folder, AssetCache& assets) {
    v.onlyKeys({"diffuse", "specular", "ambient", "emissive", "shininess", "texture", "specularMap", "emissiveMap"});
    if (auto x = v.find("diffuse")) m.diffuse = x->colour();
    if (auto x = v.find("specular")) m.specular = x->colour();
    if (auto x = v.find("ambient")) m.ambient = x->colour();
    if (auto x = v.find("emissive")) m.emissive = x->colour();
    if (auto x = v.find("shininess")) m.shininess = float(x->positive());
    if (auto x = v.find("texture")) m.diffuseMap = textureOf(*x, folder, assets);
    if (auto x = v.find("specularMap")) m.specularMap = textureOf(*x, folder, assets);
    if (auto x = v.find("emissiveMap")) m.emissiveMap = textureOf(*x, folder, assets);
}

std::shared_ptr<const LoadedAsset> meshOf(const Value& v, const std::string& folder, AssetCache& assets) {
    std::string spec = v.string();
    if (spec.rfind("builtin:", 0) != 0) spec = relativeTo(folder, spec);
    try {
        return assets.mesh(spec);
    } catch (const Error& e) {
        if (e.code() != ExitCode::Usage) throw; // a mesh file's own error names that file
        std::string what = e.what();
        if (what.rfind("MESH: ", 0) == 0) what = what.substr(6);
        throw v.error(what);
    }
}

SceneFile readSceneRoot(const Value& root, const std::string& folder, AssetCache& assets) {
    SceneFile out;
    out.quality = qualityOf(root);
    if (auto v = root.find("size")) out.size = sizeOf(*v);
    if (auto v = root.find("background")) out.scene.background = backgroundOf(*v), out.hasBackground = true;
    if (auto v = root.find("camera")) out.scene.camera = cameraOf(*v), out.hasCamera = true;
    if (auto v = root.find("lights")) out.scene.lights = lightsOf(*v), out.hasLights = true;
    Value objects = root.get("objects");
    if (objects.size() == 0) throw objects.error("expected at least one object");
    std::vector<Light> assetLights;
    for (std::size_t i = 0; i < objects.size(); ++i) readObject(objects[i].expectObject(), folder, assets, out, assetLights);
    // glTF lights come with their objects; they replace the default sun, not the file's lights.
    if (!assetLights.empty() && !out.hasLights) out.scene.lights.clear();
    out.scene.lights.insert(out.scene.lights.end(), assetLights.begin(), assetLights.end());
    return out;
}

} // namespace phong::scene_document

namespace phong {

SceneFile readSceneFile(const std::string& path, AssetCache& assets) {
    std::string text, reason;
    if (!obj::readWholeFile(path, text, reason)) throw inputError(path, 0, "cannot open: " + reason);
    nlohmann::json document = json::parse(path, text);
    json::Value root(path, document);
    root.onlyKeys({"$schema", "size", "background", "camera", "lights", "objects", "msaa", "shadows", "shadowSize"});
    return scene_document::readSceneRoot(root, std::filesystem::path(path).parent_path().string(), assets);
}

SceneFile loadSceneFile(const std::string& path, const LoadOptions& options) {
    AssetCache assets(options); // one load per distinct mesh and texture in the file
    return readSceneFile(path, assets);
}

std::optional<glm::ivec2> sceneFileSize(const std::string& path) {
    std::string text, reason;
    if (!obj::readWholeFile(path, text, reason)) throw inputError(path, 0, "cannot open: " + reason);
    nlohmann::json document = json::parse(path, text);
    json::Value root(path, document);
    if (auto v = root.find("size")) return scene_document::sizeOf(*v);
    return std::nullopt;
}

SceneFileQuality sceneFileQuality(const std::string& path) {
    std::string text, reason;
    if (!obj::readWholeFile(path, text, reason)) throw inputError(path, 0, "cannot open: " + reason);
    nlohmann::json document = json::parse(path, text);
    return scene_document::qualityOf(json::Value(path, document));
}

} // namespace phong
