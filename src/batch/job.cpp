// Batch jobs (see job.hpp): a job line is read twice — once when the file is read, with a
// cache that loads nothing (every error of the text itself, before the first render), and
// again by the worker that runs it, with that worker's cache. Both readings are this code.
#include "batch/job.hpp"

#include "scene/json_value.hpp"
#include "scene/obj_parse.hpp"
#include "scene/scene_document.hpp"
#include "shading/light_block.hpp"

#include <phong/error.hpp>

#include <filesystem>
#include <map>
#include <sstream>

namespace phong::batch {
namespace {

using json::Value;
namespace doc = scene_document;

std::string relativeTo(const std::string& folder, const std::string& name) {
    return (std::filesystem::path(folder) / name).lexically_normal().string();
}

// `value` as the index of one of `accepted`, or an error listing them.
int choiceOf(const Value& value, std::initializer_list<const char*> accepted) {
    std::string text = value.string(), list;
    int i = 0;
    for (const char* a : accepted) {
        if (text == a) return i;
        list += std::string(i == 0 ? "" : i + 1 == int(accepted.size()) ? " or " : ", ") + "\"" + a + "\"";
        ++i;
    }
    throw value.error("expected " + list);
}

void readRenderOptions(const Value& root, JobPlan& plan) {
    RenderOptions& o = plan.options;
    o.threads = 1; // a worker is one thread; soft is byte-identical for any thread count
    if (auto v = root.find("shading")) o.shading = Shading(choiceOf(*v, {"fragment", "vertex", "none", "flat"}));
    if (auto v = root.find("specular")) o.specular = SpecularModel(choiceOf(*v, {"phong", "blinn"}));
    if (auto v = root.find("cull")) o.cull = Cull(choiceOf(*v, {"none", "back", "front"}));
    if (auto v = root.find("twoSided")) o.twoSided = v->boolean();
    if (auto v = root.find("backend")) {
        const char* names[] = {"auto", "gl", "soft"};
        plan.backend = names[choiceOf(*v, {"auto", "gl", "soft"})];
    }
    if (auto v = root.find("aov")) {
        for (std::size_t i = 0; i < v->size(); ++i) {
            Value name = (*v)[i];
            std::string text = name.string();
            auto names = soft::aovNames();
            auto it = std::find(names.begin(), names.end(), text);
            if (it == names.end())
                throw name.error("expected one of diffuse, specular, ambient, emissive, normal, view, reflect, ndotl, "
                                 "rdotv, depth, uv");
            plan.aovs.push_back(soft::Aov(it - names.begin()));
        }
    }
}

float aspectOf(const RenderOptions& o) { return float(o.width) / float(o.height); }

// The framing `phong render` gives a loaded mesh without camera options (none when only
// validating: there is nothing loaded to frame).
Camera framed(const Scene& scene, const RenderOptions& o) {
    if (scene.objects.empty()) return Camera{};
    return frameObjects(scene.objects, {}, aspectOf(o));
}

// "mesh": as `phong render MESH`: the chapter's camera for a built-in, else framing; a glTF's
// lights unless "lights" is given.
void meshScene(const Value& root, const Value& mesh, const std::string& folder, AssetCache& assets, JobPlan& plan) {
    std::shared_ptr<const LoadedAsset> held = doc::meshOf(mesh, folder, assets); // evictable from the cache
    const LoadedAsset& asset = *held;
    Scene& scene = plan.scene;
    scene.objects = asset.objects;
    if (auto v = root.find("lights"))
        scene.lights = doc::lightsOf(*v);
    else if (!asset.lights.empty())
        scene.lights = asset.lights;
    if (auto v = root.find("background")) scene.background = doc::backgroundOf(*v);
    bool builtin = mesh.string().rfind("builtin:", 0) == 0;
    if (auto v = root.find("camera"))
        scene.camera = doc::cameraOf(*v);
    else if (!builtin)
        scene.camera = framed(scene, plan.options);
    // As `phong render MESH`: a loaded mesh without lights of its own gets the framed sun.
    if (!builtin && !root.find("lights") && asset.lights.empty()) scene.lights = {framedSun(scene.camera)};
}

// "scene": as `phong render --scene FILE` with the job's keys as the options given.
void fileScene(const Value& root, const SceneFile& file, JobPlan& plan) {
    Scene& scene = plan.scene;
    scene = file.scene;
    if (auto v = root.find("lights")) scene.lights = doc::lightsOf(*v);
    if (auto v = root.find("background")) scene.background = doc::backgroundOf(*v);
    if (auto v = root.find("camera"))
        scene.camera = doc::cameraOf(*v, file.hasCamera ? file.scene.camera : Camera{});
    else if (!file.hasCamera)
        scene.camera = framed(scene, plan.options);
}

JobPlan planOf(const Value& root, const std::string& folder, AssetCache& assets) {
    root.onlyKeys({"mesh", "scene", "objects", "size", "background", "camera", "lights", "material", "shading",
                   "specular", "cull", "twoSided", "backend", "output", "aov"});
    std::optional<Value> mesh = root.find("mesh"), scene = root.find("scene"), objects = root.find("objects");
    if (int(bool(mesh)) + int(bool(scene)) + int(bool(objects)) != 1)
        throw root.error("expected exactly one of \"mesh\", \"scene\" or \"objects\"");
    if (root.get("output").string().empty()) throw root.get("output").error("expected a file name");
    JobPlan plan;
    readRenderOptions(root, plan);
    std::shared_ptr<const SceneFile> held = scene ? assets.sceneFile(relativeTo(folder, scene->string())) : nullptr;
    const SceneFile* file = held.get();
    glm::ivec2 size = root.find("size") ? doc::sizeOf(*root.find("size"))
                      : file            ? file->size.value_or(glm::ivec2(800, 600))
                                        : glm::ivec2(800, 600);
    plan.options.width = size.x;
    plan.options.height = size.y;
    if (mesh)
        meshScene(root, *mesh, folder, assets, plan);
    else if (file)
        fileScene(root, *file, plan);
    else {
        SceneFile inline_ = doc::readSceneRoot(root, folder, assets);
        plan.scene = std::move(inline_.scene);
        if (!inline_.hasCamera) plan.scene.camera = framed(plan.scene, plan.options);
    }
    if (auto v = root.find("material")) {
        Material unchecked; // checked even when nothing is loaded to wear it
        doc::applyMaterial(*v, unchecked, folder, assets);
        for (Object& object : plan.scene.objects) doc::applyMaterial(*v, object.material, folder, assets);
    }
    if (plan.scene.lights.size() > std::size_t(shading::kMaxLights))
        throw root.error("the scene has " + std::to_string(plan.scene.lights.size()) + " lights; at most " +
                         std::to_string(shading::kMaxLights));
    return plan;
}

// The job's text parsed; `where` ("jobs.jsonl:17") is the name every message starts with.
struct Parsed {
    std::string where;
    nlohmann::json document;
    Value root() const { return Value(where, document); }
};

Parsed parseJob(const Job& job) {
    Parsed p{job.where(), {}};
    p.document = json::parse(job.source, job.text, job.line);
    p.root().expectObject();
    return p;
}

std::string assetKeyOf(const Value& root, const std::string& folder) {
    if (auto v = root.find("mesh")) {
        std::string spec = v->string();
        return spec.rfind("builtin:", 0) == 0 ? spec : relativeTo(folder, spec);
    }
    if (auto v = root.find("scene")) return relativeTo(folder, v->string());
    std::string key = "objects:"; // every mesh an inline scene names
    for (const auto& object : root.raw()["objects"])
        if (object.is_object() && object.contains("mesh")) key += object["mesh"].dump();
    return key;
}

// Checks one line; fills job.output and job.assetKey.
void check(Job& job, AssetCache& validating) {
    Parsed p = parseJob(job);
    Value root = p.root();
    planOf(root, job.folder, validating);
    job.output = relativeTo(job.folder, root.get("output").string());
    job.assetKey = assetKeyOf(root, job.folder);
}

bool blank(const std::string& line) { return line.find_first_not_of(" \t\r") == std::string::npos; }

// A message that names the job's line (asset errors name their own file after it).
std::string located(const Job& job, const std::string& what) {
    std::string where = job.where();
    return what.rfind(where + ":", 0) == 0 ? what : where + ": " + what;
}

} // namespace

JobList readJobLines(const std::vector<std::string>& lines, const std::string& source, const std::string& folder,
                     bool allowAnyPath) {
    AssetCache validating(LoadOptions{allowAnyPath}, AssetCache::Mode::ValidateOnly);
    JobList list;
    std::map<std::string, int> outputs; // output → its line: no two jobs write one file
    for (std::size_t i = 0; i < lines.size(); ++i) {
        if (blank(lines[i])) continue;
        Job job{source, int(i) + 1, lines[i], folder, {}, {}};
        if (!job.text.empty() && job.text.back() == '\r') job.text.pop_back();
        try {
            check(job, validating);
        } catch (const Error& e) {
            list.errors.push_back(located(job, e.what()));
            continue;
        }
        auto [it, fresh] = outputs.try_emplace(job.output, job.line);
        if (!fresh) {
            list.errors.push_back(job.where() + ": /output: '" + job.output + "' is also the output of line " +
                                  std::to_string(it->second));
            continue;
        }
        list.jobs.push_back(std::move(job));
    }
    return list;
}

JobList readJobsFile(const std::string& path, bool allowAnyPath) {
    std::string text, reason;
    if (!obj::readWholeFile(path, text, reason)) throw inputError(path, 0, "cannot open: " + reason);
    std::vector<std::string> lines;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) lines.push_back(std::move(line));
    return readJobLines(lines, path, std::filesystem::path(path).parent_path().string(), allowAnyPath);
}

JobPlan planJob(const Job& job, AssetCache& assets) {
    try {
        Parsed p = parseJob(job);
        return planOf(p.root(), job.folder, assets);
    } catch (const Error& e) {
        throw Error(e.code(), located(job, e.what()));
    }
}

std::string aovOutputPath(const std::string& output, soft::Aov aov) {
    std::filesystem::path p(output);
    std::string stem = p.has_extension() ? (p.parent_path() / p.stem()).string() : output;
    return stem + "." + std::string(soft::aovNames()[std::size_t(aov)]) + ".png";
}

} // namespace phong::batch
