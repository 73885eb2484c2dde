#include "cli/scene_options.hpp"

#include "cli/parse.hpp"
#include "image/png.hpp"
#include "scene/assets.hpp"

#include <phong/error.hpp>



namespace phong::cli {

void addSceneOptions(CLI::App& app, SceneOptions& o) {
    app.add_option("MESH", o.mesh, "builtin:teapot|sphere|cube|plane or a .obj file")->capture_default_str();
    app.add_option("--size", o.size, "image size WxH")->capture_default_str();
    app.add_option("--backend", o.backend, "auto|gl|soft (auto: gl on a hardware GPU, else soft)")
        ->capture_default_str();
    auto camera = [&](const char* name, std::optional<std::string>& field, const char* help) {
        app.add_option(name, field, help)->group("Camera (chapter's defaults)");
    };
    camera("--eye", o.eye, "eye position X,Y,Z [30,30,30]");
    camera("--at", o.at, "look-at point X,Y,Z [0,0,0]");
    camera("--up", o.up, "up vector X,Y,Z [0,1,0]");
    camera("--fovy", o.fovy, "vertical field of view, degrees [60]");
    camera("--near", o.near, "near plane distance [5]");
    camera("--far", o.far, "far plane distance [300]");
    auto light = [&](const char* name, std::optional<std::string>& field, const char* help) {
        app.add_option(name, field, help)->group("Light (the sun)");
    };
    light("--light-dir", o.lightDir, "direction to the light X,Y,Z [1,1,1]");
    light("--light-diffuse", o.lightDiffuse, "sd R,G,B [0.9,0.9,0.9]");
    light("--light-specular", o.lightSpecular, "ss R,G,B [1,1,1]");
    light("--light-ambient", o.lightAmbient, "sa R,G,B [0.2,0.2,0.2]");
    auto material = [&](const char* name, std::optional<std::string>& field, const char* help) {
        app.add_option(name, field, help)->group("Material");
    };
    material("--texture", o.texture, "md colour map, PNG or JPEG [mesh's map_Kd; brick for built-ins]");
    material("--mat-diffuse", o.matDiffuse, "md factor R,G,B [1,1,1]");
    material("--mat-specular", o.matSpecular, "ms R,G,B [1,1,1]");
    material("--mat-ambient", o.matAmbient, "ma R,G,B [0.2,0.2,0.2]");
    material("--mat-emissive", o.matEmissive, "me R,G,B [0,0,0]");
    material("--shininess", o.shininess, "sh, > 0 [3]");
    app.add_option("--shading", o.shading, "fragment|vertex|none|flat")->capture_default_str();
    app.add_option("--cull", o.cull, "none|back|front")->capture_default_str();
    app.add_flag("--two-sided", o.twoSided, "flip the normal toward the viewer on back faces");
    app.add_option("--background", o.background, "clear colour R,G,B[,A]")->capture_default_str();
    app.add_option("--threads", o.threads, "soft back end threads (0 = all cores)")->capture_default_str();
    app.add_flag("-v,--verbose", o.verbose, "say which back end was chosen and why");
}

namespace {

bool anyCameraOption(const SceneOptions& o) { return o.eye || o.at || o.up || o.fovy || o.near || o.far; }

float aspectOf(const SceneOptions& o) {
    glm::ivec2 size = parseSize("--size", o.size);
    return float(size.x) / float(size.y);
}

Camera cameraFromOptions(const SceneOptions& o) {
    Camera c; // the chapter's defaults for every option not given
    if (o.eye) c.eye = parseVector("--eye", *o.eye);
    if (o.at) c.at = parseVector("--at", *o.at);
    if (o.up) c.up = parseVector("--up", *o.up);
    if (o.fovy) c.fovy = parseNumber("--fovy", *o.fovy);
    if (o.near) c.near = parseNumber("--near", *o.near);
    if (o.far) c.far = parseNumber("--far", *o.far);
    if (!(c.fovy > 0.0f && c.fovy < 180.0f)) throw usageError("--fovy: expected degrees in (0,180)");
    if (!(c.near > 0.0f)) throw usageError("--near: expected a distance > 0");
    if (!(c.far > c.near)) throw usageError("--far: expected a distance > --near");
    glm::vec3 forward = c.at - c.eye;
    if (glm::length(forward) == 0.0f) throw usageError("--eye: must differ from --at");
    if (glm::length(glm::cross(glm::normalize(forward), c.up)) < 1e-6f)
        throw usageError("--up: must not be zero or parallel to the view direction (--at minus --eye)");
    return c;
}

Light lightFromOptions(const SceneOptions& o) {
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

RenderOptions buildRenderOptions(const SceneOptions& o) {
    RenderOptions r;
    glm::ivec2 size = parseSize("--size", o.size);
    r.width = size.x;
    r.height = size.y;
    r.shading = Shading(parseChoice("--shading", o.shading, {"fragment", "vertex", "none", "flat"}));
    r.cull = Cull(parseChoice("--cull", o.cull, {"none", "back", "front"}));
    r.twoSided = o.twoSided;
    if (o.threads < 0 || o.threads > 1024) throw usageError("--threads: expected 0 (all cores) to 1024");
    r.threads = o.threads;
    return r;
}

Scene buildScene(const SceneOptions& o) {
    parseChoice("--backend", o.backend, {"auto", "gl", "soft"});
    buildRenderOptions(o); // usage errors before any file is read
    Scene scene;
    scene.background = parseRgba("--background", o.background);
    scene.lights = {lightFromOptions(o)};
    Camera camera = cameraFromOptions(o);
    std::shared_ptr<const Texture> texture;
    if (o.texture) texture = std::make_shared<const Texture>(Texture::fromImage(readImage(*o.texture), *o.texture));
    scene.objects = loadMesh(o.mesh);
    for (Object& object : scene.objects) applyMaterialOptions(o, object.material, texture);
    bool builtin = o.mesh.rfind("builtin:", 0) == 0;
    scene.camera = (builtin || anyCameraOption(o)) ? camera : frameBounds(bounds(scene.objects), 60.0f, aspectOf(o));
    return scene;
}

} // namespace phong::cli
