// Batch rendering (`phong batch`, phong.batch, phong.dask): many (scene, camera, output) jobs,
// one JSON object per line of a jobs file. This is the one implementation of job checking and
// running that all three use; docs/batch.md describes a job's keys.
//
//   JobList list = batch::readJobsFile("jobs.jsonl");   // every line checked, nothing rendered
//   if (list.errors.empty()) batch::Summary s = batch::runJobs(list.jobs, {.workers = 2});
//
// Meshes, textures and scene files are loaded once per process (shared by its worker threads
// and by every job after), outputs are written atomically: an output that exists is whole.
#pragma once

#include <phong/error.hpp>

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace phong::batch {

struct Job {
    std::string source;   // the jobs file's name as given ("jobs.jsonl"), for messages
    int line = 0;         // its line in `source`, from 1
    std::string text;     // the line as written: copied into JOBS.failed.jsonl for a rerun
    std::string folder;   // the paths in the job are relative to it
    std::string output;   // the output's path (folder applied)
    std::string assetKey; // what it loads (a mesh spec or scene path): jobs are grouped by it
    std::string where() const { return source + ":" + std::to_string(line); }
};

struct JobList {
    std::vector<Job> jobs;
    std::vector<std::string> errors; // one line each: `jobs.jsonl:17: /camera/eye: expected [X, Y, Z]`
};

// Reads and checks every line of a jobs file (blank lines are skipped): keys, types, values,
// built-in names and scene files, without reading a mesh or texture. A file that cannot be read
// throws inputError (exit 3); bad lines are collected in `errors`, all of them. allowAnyPath:
// glTF buffers and images may lie outside the asset's folder.
JobList readJobsFile(const std::string& path, bool allowAnyPath = false);
// The same for lines in memory (phong.batch.run over a list of dicts): `source` names them in
// messages, line numbers count from 1, paths are relative to `folder`.
JobList readJobLines(const std::vector<std::string>& lines, const std::string& source, const std::string& folder,
                     bool allowAnyPath = false);

struct Progress {
    std::size_t done = 0; // jobs finished (rendered, skipped or failed)
    std::size_t total = 0;
    double seconds = 0.0; // since the run started
    std::size_t rendered = 0;
};

struct RunOptions {
    int workers = 0;       // threads, each rendering one job at a time single-threaded; 0: one per core
    bool resume = false;   // skip each job whose output exists
    bool failFast = false; // the first failure stops the run (jobs in flight finish)
    bool allowAnyPath = false;
    const std::atomic<bool>* stop = nullptr;         // once set, no more jobs are started
    std::function<void(const Progress&)> onProgress; // after each job, from one thread at a time
    // The asset cache's bound in bytes (least recently used assets dropped past it); 0: as it is
    // (1 GiB unless set before). The cache is the process's: the bound stays for later runs.
    std::size_t cacheBytes = 0;
};

struct Failure {
    const Job* job;
    std::string message; // one line naming the job's line: `jobs.jsonl:4: mesh.obj: cannot open: ...`
    ExitCode code;
};

struct Summary {
    std::size_t total = 0, rendered = 0, skipped = 0;
    std::vector<Failure> failures;  // in the jobs' order
    std::vector<const Job*> notRun; // after fail-fast or a stop, in the jobs' order
    double seconds = 0.0;
    std::string syncError; // the outputs could not be flushed to the disk at the end (syncOutputs)
    bool ok() const { return failures.empty() && notRun.empty() && syncError.empty(); }
    // 0 when every job succeeded; else the highest exit code of a failure (3 asset, 4 output
    // or back end), or 4 when jobs were only left unrun (a stop) or the outputs not synced.
    int exitCode() const;
};

// Runs checked jobs over worker threads. A failing job never stops the others unless
// failFast. Outputs are written atomically, the AOVs first and the output last, so that an
// existing output always means a finished job (what `resume` relies on).
Summary runJobs(const std::vector<Job>& jobs, const RunOptions& options = {});

// One job's images as PNG bytes (the AOVs, then the output: the last one), written nowhere;
// and runJob: the same written atomically. On the calling thread, with its own renderers kept
// for its next job. Throw phong::Error with a message naming the job's line.
struct OutputFile {
    std::string path;
    std::vector<std::uint8_t> png;
};
std::vector<OutputFile> renderJob(const Job& job, bool allowAnyPath = false);
void runJob(const Job& job, bool allowAnyPath = false);
// Writes one output atomically, making its folder if need be (how runJob writes each file, and
// how a client writes the bytes renderJob gathered). Throws backendError (exit 4). Not synced
// to the disk one by one (an fsync costs more than a small render): whole for every reader at
// once, a killed run's too; on the disk after syncOutputs, which runJobs calls at its end.
void writeOutputFile(const std::string& path, std::string_view bytes);
// Flushes the file systems of the jobs' output folders (syncfs). Throws backendError (exit 4).
void syncOutputs(const std::vector<Job>& jobs);
// Whether `path` is a whole PNG (its signature first, its IEND chunk last): what `resume`
// skips. A file cut short by an OS crash before its data reached the disk is rendered again.
bool outputComplete(const std::string& path);
// Bounds the process's asset cache (RunOptions::cacheBytes; renderJob and runJob use it too).
void setCacheBudget(std::size_t bytes);

// JOBS.jsonl → JOBS.failed.jsonl (beside it, so that the paths in the lines still hold).
std::string failedJobsPath(const std::string& jobsPath);
// Writes the failed and unrun jobs' lines, in the jobs' order, atomically: a valid jobs file for
// a rerun. When every job succeeded, removes a stale one instead. Returns whether it wrote one.
bool writeFailedJobs(const Summary& summary, const std::string& path);

// The temporaries a killed run left beside the jobs' outputs (`OUT.png.tmp.PID.*` of a process
// that no longer runs on this machine) are removed, so that a killed run, once resumed, leaves
// only whole files. Returns how many were removed. anyOwner: whatever process (on whatever
// machine) left them — right only once no run writes these outputs (a Dask run that is over).
std::size_t removeStaleTemporaries(const std::vector<Job>& jobs, bool anyOwner = false);

} // namespace phong::batch
