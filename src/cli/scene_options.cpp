// The options every subcommand that draws shares: consumes their text from CLI11; produces the
// Scene (camera, lights, objects and materials) and RenderOptions, or a usageError naming the
// flag before any file is read.
#include "cli/scene_options.hpp"

#include "cli/light_spec.hpp"
#include "cli/parse.hpp"
#include "cli/suggest.hpp"
#include "image/png.hpp"
#include "scene/assets.hpp"
#include "scene/scene_file.hpp"
#include "shading/light_block.hpp"

#include <phong/error.hpp>

namespace phong::cli {

void addSceneOptions(CLI::App& app, SceneOptions& o) {
    app.add_option("MESH", o.mesh, "builtin:teapot|sphere|cube|plane[:LEVEL], a .obj, .gltf or .glb file")
        ->capture_default_str()
        ->each([&o](const std::string&) { o.meshGiven = true; });
    app.add_option("--scene", o.scene, "JSON scene file (docs/scene.schema.json); options given override it");
    app.add_flag("--allow-any-path", o.allowAnyPath, "let glTF files read buffers and images outside their folder");
    app.add_flag("--strict", o.strict, "refuse what loaders would skip or replace with a warning (exit 3)");
    app.add_option("--size", o.size, "image size WxH [the scene file's, else 800x600]")
        ->each([&o](const std::string&) { o.sizeGiven = true; });
    app.add_option("--backend", o.backend, "auto|gl|soft (auto: gl on a hardware GPU, else soft)")
        ->capture_default_str();
    // An optional string option shown under `group` in --help.
    auto inGroup = [&app](const char* group) {
        return [&app, group](const char* name, std::optional<std::string>& field, const char* help) {
            app.add_option(name, field, help)->group(group);
        };
    };
    auto camera = inGroup("Camera (chapter's defaults)");
    camera("--eye", o.eye, "eye position X,Y,Z [30,30,30]");
    camera("--at", o.at, "look-at point X,Y,Z [0,0,0]");
    camera("--up", o.up, "up vector X,Y,Z [0,1,0]");
    camera("--fovy", o.fovy, "vertical field of view, degrees [60]");
    camera("--near", o.near, "near plane distance [5]");
    camera("--far", o.far, "far plane distance [300]");
    app.add_option("--camera", o.camera, "N: the glTF file's cameras[N] (other camera options override it)")
        ->group("Camera (chapter's defaults)");
    auto light = inGroup("Lights (the sun unless --light)");
    light("--light-dir", o.lightDir, "direction to the light X,Y,Z [1,1,1]");
    light("--light-diffuse", o.lightDiffuse, "sd R,G,B [0.9,0.9,0.9]");
    light("--light-specular", o.lightSpecular, "ss R,G,B [1,1,1]");
    light("--light-ambient", o.lightAmbient, "sa R,G,B [0.2,0.2,0.2]");
    app.add_option("--light", o.lights, "TYPE[:key=value]... a light (repeatable; replaces the sun; see Lights below)")
        ->group("Lights (the sun unless --light)")
        ->allow_extra_args(false); // one spec per --light, so MESH is never taken for a spec
    app.footer(lightSpecHelp());
    auto material = inGroup("Material");
    material("--texture", o.texture, "md colour map, PNG, JPEG, TGA, BMP or WebP [mesh's map_Kd; brick for built-ins]");
    material("--mat-diffuse", o.matDiffuse, "md factor R,G,B [1,1,1]");
    material("--mat-specular", o.matSpecular, "ms R,G,B [1,1,1]");
    material("--mat-ambient", o.matAmbient, "ma R,G,B [0.2,0.2,0.2]");
    material("--mat-emissive", o.matEmissive, "me R,G,B [0,0,0]");
    material("--shininess", o.shininess, "sh, > 0 [3]");
    app.add_option("--shading", o.shading, "fragment|vertex|none|flat")->capture_default_str();
    app.add_option("--specular", o.specular, "phong|blinn: (r.v)^sh or Blinn-Phong's (n.h)^sh")
        ->capture_default_str();
    app.add_option("--cull", o.cull, "none|back|front")->capture_default_str();
    app.add_flag("--two-sided", o.twoSided, "flip the normal toward the viewer on back faces");
    app.add_option("--background", o.background, "clear colour R,G,B[,A] [0.1,0.1,0.1,1]")
        ->each([&o](const std::string&) { o.backgroundGiven = true; });
    app.add_option("--threads", o.threads, "soft back end threads (0 = all cores)")->capture_default_str();
    auto quality = inGroup("Image quality");
    quality("--msaa", o.msaa, "1|4 samples per pixel: 4 antialiases edges, shaded once per pixel [1]");
    app.add_flag("--shadows", o.shadows,
                 "every directional and spot light casts a shadow map (point lights do not cast yet; "
                 "fragment and flat shading); or per light: --light ...:shadow=on")
        ->group("Image quality");
    quality("--shadow-size", o.shadowSize, "shadow map width and height, 16..8192 [2048]");
    app.add_flag("-v,--verbose", o.verbose, "say which back end was chosen and why");
}

namespace {

bool anyCameraOption(const SceneOptions& o) { return o.eye || o.at || o.up || o.fovy || o.near || o.far; }

float aspectOf(const SceneOptions& o) {
    RenderOptions r = buildRenderOptions(o);
    return float(r.width) / float(r.height);
}

CameraRequest cameraRequest(const SceneOptions& o, CameraRequest r = {});

// The camera options given, applied over `c` (the chapter's camera, or a scene file's).
Camera cameraFromOptions(const SceneOptions& o, Camera c = Camera{}) {
    CameraRequest given = cameraRequest(o);
    c.eye = given.eye.value_or(c.eye);
    c.at = given.at.value_or(c.at);
    c.up = given.up.value_or(c.up);
    c.fovy = given.fovy.value_or(c.fovy);
    c.near = given.near.value_or(c.near);
    c.far = given.far.value_or(c.far);
    if (!(c.fovy > 0.0f && c.fovy < 180.0f)) throw usageError("--fovy: expected degrees in (0,180)");
    if (!(c.near > 0.0f)) throw usageError("--near: expected a distance > 0");
    if (!(c.far > c.near)) throw usageError("--far: expected a distance > --near");
    glm::vec3 forward = c.at - c.eye;
    if (glm::length(forward) == 0.0f) throw usageError("--eye: must differ from --at");
    if (glm::length(glm::cross(glm::normalize(forward), c.up)) < 1e-6f)
        throw usageError("--up: must not be zero or parallel to the view direction (--at minus --eye)");
    return c;
}

// The camera options given, for framing a loaded mesh (what is not given is derived).
CameraRequest cameraRequest(const SceneOptions& o, CameraRequest r) {
    if (o.eye) r.eye = parseVector("--eye", *o.eye);
    if (o.at) r.at = parseVector("--at", *o.at);
    if (o.up) r.up = parseVector("--up", *o.up);
    if (o.fovy) r.fovy = parseNumber("--fovy", *o.fovy);
    if (o.near) r.near = parseNumber("--near", *o.near);
    if (o.far) r.far = parseNumber("--far", *o.far);
    return r;
}

// --camera N: the file's camera, as the request the given options are laid over.
CameraRequest fileCamera(const SceneOptions& o, const LoadedAsset& asset) {
    if (!o.camera) return {};
    std::size_t n = asset.cameras.size();
    if (*o.camera < 0 || std::size_t(*o.camera) >= n)
        throw usageError("--camera: expected 0.." + std::to_string(int(n) - 1) + " (" + o.mesh + " has " +
                         std::to_string(n) + " cameras)");
    if (!asset.cameras[std::size_t(*o.camera)])
        throw usageError("--camera: camera " + std::to_string(*o.camera) + " of " + o.mesh +
                         " is orthographic or placed by no node");
    return *asset.cameras[std::size_t(*o.camera)];
}

bool anySunOption(const SceneOptions& o) { return o.lightDir || o.lightDiffuse || o.lightSpecular || o.lightAmbient; }

Light sunFromOptions(const SceneOptions& o) {
    Light sun;
    if (o.lightDir) sun.direction = parseVector("--light-dir", *o.lightDir);
    if (glm::length(sun.direction) == 0.0f) throw usageError("--light-dir: must not be the zero vector");
    if (o.lightDiffuse) sun.diffuse = parseColour("--light-diffuse", *o.lightDiffuse);
    if (o.lightSpecular) sun.specular = parseColour("--light-specular", *o.lightSpecular);
    if (o.lightAmbient) sun.ambient = parseColour("--light-ambient", *o.lightAmbient);
    return sun;
}

void applyMaterialOptions(const SceneOptions& o, Material& m, const std::shared_ptr<const Texture>& texture) {
    if (texture) m.diffuseMap = texture;
    if (o.matDiffuse) m.diffuse = parseColour("--mat-diffuse", *o.matDiffuse);
    if (o.matSpecular) m.specular = parseColour("--mat-specular", *o.matSpecular);
    if (o.matAmbient) m.ambient = parseColour("--mat-ambient", *o.matAmbient);
    if (o.matEmissive) m.emissive = parseColour("--mat-emissive", *o.matEmissive);
    if (o.shininess) {
        m.shininess = parseNumber("--shininess", *o.shininess);
        if (!(m.shininess > 0.0f)) throw usageError("--shininess: expected a number > 0, got '" + *o.shininess + "'");
    }
}

} // namespace

std::vector<Light> buildLights(const SceneOptions& o) {
    if (o.lights.empty()) return {sunFromOptions(o)};
    std::size_t count = o.lights.size() + (anySunOption(o) ? 1 : 0);
    if (count > std::size_t(shading::kMaxLights))
        throw usageError("--light: at most " + std::to_string(shading::kMaxLights) + " lights, got " +
                         std::to_string(count) + (anySunOption(o) ? " (the sun of --light-dir etc. is one)" : ""));
    std::vector<Light> lights;
    if (anySunOption(o)) lights.push_back(sunFromOptions(o));
    for (std::size_t i = 0; i < o.lights.size(); ++i) lights.push_back(parseLightSpec(o.lights[i], int(i) + 1));
    return lights;
}

namespace {

// A whole number in [lo, hi], or a usage error naming the flag and the accepted values.
int parseWhole(std::string_view flag, const std::string& text, int lo, int hi, std::string_view accepted) {
    float v = 0.0f;
    try {
        v = parseNumber(flag, text);
    } catch (const Error&) {
        v = -1.0f;
    }
    if (!(v >= float(lo) && v <= float(hi) && v == float(int(v))))
        throw usageError(std::string(flag) + ": expected " + std::string(accepted) + ", got '" + text + "'");
    return int(v);
}

// [issue 17] --msaa, --shadows, --shadow-size over the scene file's keys.
void applyQualityOptions(const SceneOptions& o, RenderOptions& r) {
    SceneFileQuality file = o.scene ? sceneFileQuality(*o.scene) : SceneFileQuality{};
    r.msaa = file.msaa.value_or(1);
    if (o.msaa) {
        r.msaa = parseWhole("--msaa", *o.msaa, 1, 4, "1 or 4");
        if (r.msaa != 1 && r.msaa != 4) throw usageError("--msaa: expected 1 or 4, got '" + *o.msaa + "'");
    }
    r.shadows = o.shadows || file.shadows.value_or(false);
    r.shadowSize = file.shadowSize.value_or(2048);
    if (o.shadowSize) r.shadowSize = parseWhole("--shadow-size", *o.shadowSize, 16, 8192, "16 to 8192");
}

} // namespace

RenderOptions buildRenderOptions(const SceneOptions& o) {
    RenderOptions r;
    r.shading = Shading(parseChoice("--shading", o.shading, {"fragment", "vertex", "none", "flat"}));
    r.specular = SpecularModel(parseChoice("--specular", o.specular, {"phong", "blinn"}));
    r.cull = Cull(parseChoice("--cull", o.cull, {"none", "back", "front"}));
    r.twoSided = o.twoSided;
    if (o.threads < 0 || o.threads > 1024) throw usageError("--threads: expected 0 (all cores) to 1024");
    r.threads = o.threads;
    glm::ivec2 size = parseSize("--size", o.size); // checked even when the scene file's size wins
    if (o.scene && !o.sizeGiven) size = sceneFileSize(*o.scene).value_or(size);
    r.width = size.x;
    r.height = size.y;
    applyQualityOptions(o, r);
    return r;
}

namespace {

std::shared_ptr<const Texture> textureOption(const SceneOptions& o) {
    if (!o.texture) return nullptr;
    return std::make_shared<const Texture>(Texture::fromImage(readImage(*o.texture), *o.texture));
}

// MESH: the chapter's camera and sun for built-ins; for a loaded file, framing from the camera
// options given (and --camera's), and a sun placed for that eye. The lights a glTF brings
// replace the sun unless a light option is given.
Scene sceneFromMesh(const SceneOptions& o, const LoadOptions& load) {
    Scene scene;
    scene.background = parseRgba("--background", o.background);
    scene.lights = buildLights(o);
    bool builtin = o.mesh.rfind("builtin:", 0) == 0;
    if (builtin && o.camera) throw usageError("--camera: the built-in meshes have no cameras");
    checkMeshPath(o.mesh);
    LoadedAsset asset = loadAsset(o.mesh, load);
    scene.objects = std::move(asset.objects);
    bool lightGiven = !o.lights.empty() || anySunOption(o);
    if (builtin) {
        scene.camera = cameraFromOptions(o);
        return scene;
    }
    scene.camera = frameObjects(scene.objects, cameraRequest(o, fileCamera(o, asset)), aspectOf(o));
    if (!lightGiven) scene.lights = asset.lights.empty() ? std::vector<Light>{framedSun(scene.camera)} : asset.lights;
    return scene;
}

// --scene FILE: the file's scene, with each option that is given laid over it.
Scene sceneFromFile(const SceneOptions& o, const LoadOptions& load) {
    if (o.camera) throw usageError("--camera: only with a glTF MESH, not with --scene");
    SceneFile file = loadSceneFile(*o.scene, load);
    Scene scene = std::move(file.scene);
    if (anyCameraOption(o) || file.hasCamera)
        scene.camera = cameraFromOptions(o, file.hasCamera ? scene.camera : Camera{});
    else
        scene.camera = frameObjects(scene.objects, {}, aspectOf(o));
    if (!o.lights.empty() || anySunOption(o)) scene.lights = buildLights(o);
    if (o.backgroundGiven) scene.background = parseRgba("--background", o.background);
    return scene;
}

} // namespace

Scene buildScene(const SceneOptions& o) {
    parseChoice("--backend", o.backend, {"auto", "gl", "soft"});
    buildRenderOptions(o); // usage errors before any file is read
    if (o.scene && o.meshGiven)
        throw usageError("MESH '" + o.mesh +
                         "' and --scene: the scene file names its own meshes; give one or the other");
    LoadOptions load{o.allowAnyPath, o.strict, {}, o.threads};
    Scene scene = o.scene ? sceneFromFile(o, load) : sceneFromMesh(o, load);
    if (scene.lights.size() > std::size_t(shading::kMaxLights)) {
        std::string what = "the scene has " + std::to_string(scene.lights.size()) + " lights; at most " +
                           std::to_string(shading::kMaxLights);
        throw o.scene ? inputError(*o.scene, 0, what) : inputError(o.mesh, 0, what);
    }
    std::shared_ptr<const Texture> texture = textureOption(o);
    for (Object& object : scene.objects) applyMaterialOptions(o, object.material, texture);
    return scene;
}

} // namespace phong::cli
