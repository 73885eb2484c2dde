// A batch over worker threads (see batch_run.hpp). Threads, not processes: the workers share
// one asset cache (a mesh is read once per run, not once per worker) and nothing is copied
// between them; each renders single-threaded, so N small images keep N cores busy.
#include "batch/batch_run.hpp"

#include "batch/run_job.hpp"
#include "image/atomic_file.hpp"

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <filesystem>
#include <mutex>
#include <set>
#include <signal.h>
#include <thread>

namespace phong::batch {
namespace {

using Clock = std::chrono::steady_clock;

enum class Outcome { Rendered, Skipped, Failed, NotRun };

// The state the worker threads share: the next job to take and what became of each one.
class Run {
  public:
    Run(const std::vector<Job>& jobs, AssetCache& assets, const RunOptions& options)
        : jobs_(jobs), assets_(assets), options_(options), outcomes_(jobs.size(), Outcome::NotRun),
          messages_(jobs.size()), codes_(jobs.size(), ExitCode::Ok) {}

    void work() {
        Worker worker(assets_);
        for (std::size_t i; (i = take()) < jobs_.size();) finish(i, runOne(worker, i));
    }

    Summary summary(double seconds) const;

  private:
    std::size_t take() {
        if (halted_.load() || (options_.stop && options_.stop->load())) return jobs_.size();
        return next_.fetch_add(1);
    }

    Outcome runOne(Worker& worker, std::size_t i) {
        const Job& job = jobs_[i];
        if (options_.resume && outputComplete(job.output)) return Outcome::Skipped;
        try {
            worker.run(job);
            return Outcome::Rendered;
        } catch (const Error& e) {
            messages_[i] = e.what(), codes_[i] = e.code();
        } catch (const std::bad_alloc&) {
            messages_[i] = job.where() + ": out of memory", codes_[i] = ExitCode::Backend;
        } catch (const std::exception& e) {
            messages_[i] = job.where() + ": internal error: " + e.what(), codes_[i] = ExitCode::Backend;
        }
        if (options_.failFast) halted_ = true;
        return Outcome::Failed;
    }

    void finish(std::size_t i, Outcome outcome) {
        std::lock_guard lock(mutex_);
        outcomes_[i] = outcome;
        ++progress_.done;
        if (outcome == Outcome::Rendered) ++progress_.rendered;
        progress_.seconds = std::chrono::duration<double>(Clock::now() - start_).count();
        if (options_.onProgress) options_.onProgress(progress_);
    }

    const std::vector<Job>& jobs_;
    AssetCache& assets_;
    const RunOptions& options_;
    std::atomic<std::size_t> next_{0};
    std::atomic<bool> halted_{false};
    std::mutex mutex_;
    Progress progress_{0, jobs_.size(), 0.0, 0};
    Clock::time_point start_ = Clock::now();
    std::vector<Outcome> outcomes_; // written by the job's own worker, read after the join
    std::vector<std::string> messages_;
    std::vector<ExitCode> codes_;
};

Summary Run::summary(double seconds) const {
    Summary s;
    s.total = jobs_.size();
    s.seconds = seconds;
    for (std::size_t i = 0; i < jobs_.size(); ++i) {
        switch (outcomes_[i]) {
        case Outcome::Rendered:
            ++s.rendered;
            break;
        case Outcome::Skipped:
            ++s.skipped;
            break;
        case Outcome::Failed:
            s.failures.push_back({&jobs_[i], messages_[i], codes_[i]});
            break;
        case Outcome::NotRun:
            s.notRun.push_back(&jobs_[i]);
            break;
        }
    }
    return s;
}

int workerCount(int asked, std::size_t jobs) {
    int n = asked > 0 ? asked : int(std::max(1u, std::thread::hardware_concurrency()));
    return int(std::clamp<std::size_t>(std::size_t(n), 1, std::max<std::size_t>(jobs, 1)));
}

bool processRuns(long pid) { return ::kill(pid_t(pid), 0) == 0 || errno == EPERM; }

// `NAME.png.tmp.PID.HEX` (atomic_file.hpp's and writePng's temporaries) → PID, or -1.
long temporaryOwner(const std::string& name) {
    std::size_t tmp = name.rfind(".png.tmp.");
    if (tmp == std::string::npos) return -1;
    std::size_t start = tmp + 9, dot = name.find('.', start);
    if (dot == std::string::npos || dot == start) return -1;
    std::string digits = name.substr(start, dot - start);
    if (digits.find_first_not_of("0123456789") != std::string::npos || digits.size() > 9) return -1;
    return std::stol(digits);
}

} // namespace

int Summary::exitCode() const {
    int code = 0;
    for (const Failure& f : failures) code = std::max(code, int(f.code));
    return code == 0 && (!notRun.empty() || !syncError.empty()) ? int(ExitCode::Backend) : code;
}

AssetCache& processAssets(bool allowAnyPath) {
    static AssetCache plain(LoadOptions{false}), anyPath(LoadOptions{true});
    return allowAnyPath ? anyPath : plain;
}

void setCacheBudget(std::size_t bytes) {
    processAssets(false).setBudget(bytes);
    processAssets(true).setBudget(bytes);
}

Summary runJobs(const std::vector<Job>& jobs, const RunOptions& options) {
    return runJobs(jobs, processAssets(options.allowAnyPath), options);
}

Summary runJobs(const std::vector<Job>& jobs, AssetCache& assets, const RunOptions& options) {
    Clock::time_point start = Clock::now();
    if (options.cacheBytes > 0) assets.setBudget(options.cacheBytes);
    Run run(jobs, assets, options);
    {
        std::vector<std::jthread> threads;
        int n = workerCount(options.workers, jobs.size());
        for (int t = 1; t < n; ++t) threads.emplace_back([&run] { run.work(); });
        run.work(); // the calling thread is a worker too
    }
    Summary s = run.summary(0.0);
    try {
        if (s.rendered > 0) syncOutputs(jobs); // written without an fsync each: on the disk now
    } catch (const Error& e) {
        s.syncError = e.what();
    }
    s.seconds = std::chrono::duration<double>(Clock::now() - start).count();
    return s;
}

std::string failedJobsPath(const std::string& jobsPath) {
    std::filesystem::path p(jobsPath);
    std::string stem = p.extension() == ".jsonl" ? (p.parent_path() / p.stem()).string() : jobsPath;
    return stem + ".failed.jsonl";
}

bool writeFailedJobs(const Summary& summary, const std::string& path) {
    std::vector<const Job*> lines;
    for (const Failure& f : summary.failures) lines.push_back(f.job);
    lines.insert(lines.end(), summary.notRun.begin(), summary.notRun.end());
    if (lines.empty()) {
        std::error_code ignored; // none there is what is wanted
        std::filesystem::remove(path, ignored);
        return false;
    }
    std::sort(lines.begin(), lines.end(), [](const Job* a, const Job* b) { return a->line < b->line; });
    std::string text;
    for (const Job* job : lines) text += job->text + "\n";
    writeFileAtomically(path, {reinterpret_cast<const std::uint8_t*>(text.data()), text.size()}, "jobs file");
    return true;
}

std::size_t removeStaleTemporaries(const std::vector<Job>& jobs, bool anyOwner) {
    std::set<std::filesystem::path> folders;
    for (const Job& job : jobs) folders.insert(std::filesystem::path(job.output).parent_path());
    std::size_t removed = 0;
    for (const std::filesystem::path& folder : folders) {
        std::error_code error;
        for (const auto& entry : std::filesystem::directory_iterator(folder.empty() ? "." : folder, error)) {
            long pid = temporaryOwner(entry.path().filename().string());
            if (pid <= 0 || (!anyOwner && processRuns(pid))) continue;
            std::error_code ignored; // another run may have removed it first
            removed += std::filesystem::remove(entry.path(), ignored) ? 1 : 0;
        }
    }
    return removed;
}

} // namespace phong::batch
