// Running one batch job: consumes a checked job (job.hpp) and a worker's asset cache;
// produces its images as PNG bytes, or writes them atomically, the AOVs first and the output
// last, so that an existing output always means a finished job (what --resume relies on).
#pragma once

#include "batch/job.hpp"
#include "scene/asset_cache.hpp"

#include <phong/renderer.hpp>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace phong::batch {

// One worker: one thread's renderers, made on first use and kept for every job after (a gl
// context and a soft pipeline's buffers are worth reusing), and the cache it reads assets
// through (one per process, shared by its workers). Not itself thread-safe: one per thread.
class Worker {
  public:
    explicit Worker(AssetCache& assets);
    ~Worker();

    // The job's images, encoded: the AOVs, then the output (the last element).
    std::vector<OutputFile> render(const Job& job);
    // render(), then each file written atomically, in that order.
    void run(const Job& job);

  private:
    Renderer& renderer(const std::string& backend);

    AssetCache& assets_;
    std::unique_ptr<Renderer> soft_, gl_;
    Image image_; // reused from job to job
};

// What "auto" means on this machine: "gl" on a hardware GPU, else "soft" (`phong render`'s
// rule). Probed once per process.
const std::string& autoBackend();

} // namespace phong::batch
