// Batch jobs (include/phong/batch.hpp): consumes JSON Lines, one job per line; produces jobs
// checked for every error their text can have before anything is rendered (readJobLines), and
// for each job, when a worker runs it, the scene and options it renders (its plan).
//
// A job is a scene file's keys (docs/scene.schema.json) with render options beside:
//
//   { "mesh": "builtin:teapot" | "PATH"   — exactly one of these three:
//     "scene": "PATH.json"                  a scene file, the job's keys laid over it
//     "objects": [ ... ]                    a whole scene inline, as a scene file writes it
//     "size", "background", "camera", "lights": as in a scene file (the camera's keys given
//                                           are laid over the scene file's camera, if any)
//     "material": { ... }                   a scene file's material keys, over every object's
//     "shading", "specular", "cull", "backend", "twoSided": as `phong render`'s options
//     "output": "OUT.png"                   required; "aov": ["diffuse", ...] optional }
//
// Paths are relative to the jobs file's folder. A job renders exactly what `phong render`
// renders with the same things given as options (`--scene`, `--eye` ..., `-o`).
#pragma once

#include "scene/asset_cache.hpp"
#include "soft/aov.hpp"

#include <phong/batch.hpp>
#include <phong/renderer.hpp>
#include <phong/scene.hpp>

#include <string>
#include <vector>

namespace phong::batch {

// What a job renders.
struct JobPlan {
    Scene scene;
    RenderOptions options;        // threads = 1: a worker is one thread
    std::string backend = "auto"; // auto|gl|soft
    std::vector<soft::Aov> aovs;  // written beside the output, OUT.NAME.png
};

// The job's plan with its meshes and textures from `assets` (a worker's cache). Throws
// phong::Error: the job's own text was checked when it was read, so what can fail here is an
// asset (a missing mesh: exit 3).
JobPlan planJob(const Job& job, AssetCache& assets);

// OUT.png → OUT.NAME.png, as `phong render --aov` names them.
std::string aovOutputPath(const std::string& output, soft::Aov aov);

} // namespace phong::batch
