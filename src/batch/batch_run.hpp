// A batch on one machine (include/phong/batch.hpp's runJobs): consumes checked jobs; runs them
// over N worker threads, each a single-threaded renderer (run_job.hpp) reading assets through
// one shared cache; produces their outputs and a summary of what became of each job. A stop
// request (SIGINT) lets the jobs in flight finish and starts no more.
#pragma once

#include "scene/asset_cache.hpp"

#include <phong/batch.hpp>

namespace phong::batch {

// runJobs with the cache given (a test counts its loads).
Summary runJobs(const std::vector<Job>& jobs, AssetCache& assets, const RunOptions& options);

// The cache a process's jobs share: one per allowAnyPath setting, alive until exit.
AssetCache& processAssets(bool allowAnyPath);

} // namespace phong::batch
