// `phong batch JOBS.jsonl [--workers N] [--resume] [--fail-fast]`: every line checked first
// (exit 3 naming each bad line), then the jobs over N single-threaded workers (src/batch/),
// a progress report on stderr, the summary on stdout, and JOBS.failed.jsonl for a rerun.
#include "batch/progress.hpp"
#include "cli/commands.hpp"

#include <phong/batch.hpp>
#include <phong/error.hpp>

#include <atomic>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <unistd.h>

namespace phong::cli {
namespace {

std::atomic<bool> interrupted{false};
static_assert(std::atomic<bool>::is_always_lock_free, "set from a signal handler");

// The first SIGINT stops the run after the jobs in flight; a second one ends it at once
// (the default action): either way no output is partial, since each is renamed into place whole.
extern "C" void onInterrupt(int) {
    interrupted = true;
    std::signal(SIGINT, SIG_DFL);
}

constexpr std::size_t kMessagesShown = 20; // a million bad lines must not flood the terminal

void printErrors(const std::vector<std::string>& errors, const char* what) {
    for (std::size_t i = 0; i < errors.size() && i < kMessagesShown; ++i) std::cerr << "phong: " << errors[i] << "\n";
    if (errors.size() > kMessagesShown)
        std::cerr << "phong: ... and " << errors.size() - kMessagesShown << " more " << what << "\n";
}

void printSummary(const batch::Summary& s, const std::string& failedPath, bool wroteFailed) {
    std::vector<std::string> messages;
    for (const batch::Failure& f : s.failures) messages.push_back(f.message);
    printErrors(messages, "failed jobs");
    if (!s.syncError.empty()) std::cerr << "phong: " << s.syncError << "\n";
    double rate = s.seconds > 0.0 ? double(s.rendered) / s.seconds : 0.0;
    std::printf("phong: batch: %zu jobs: %zu rendered, %zu skipped, %zu failed, %zu not run; %.2f s, %.1f images/s\n",
                s.total, s.rendered, s.skipped, s.failures.size(), s.notRun.size(), s.seconds, rate);
    if (wroteFailed) std::printf("phong: batch: the jobs to rerun are in %s\n", failedPath.c_str());
    if (interrupted) std::printf("phong: batch: interrupted; rerun with --resume to finish\n");
    std::fflush(stdout);
}

} // namespace

BatchCommand::BatchCommand(CLI::App& app) {
    command_ = app.add_subcommand("batch", "Render every job of a JSON Lines file (one job per line) in parallel");
    command_->add_option("JOBS", jobs_, "jobs file: one JSON object per line (a scene file's keys + \"output\")")
        ->required();
    command_->add_option("--workers", workers_, "worker threads, each rendering one job at a time (0 = all cores)")
        ->capture_default_str();
    command_->add_flag("--resume", resume_, "skip each job whose output exists whole (a stopped run goes on)");
    command_->add_flag("--fail-fast", failFast_, "stop at the first failed job (the others are listed to rerun)");
    command_->add_flag("--allow-any-path", allowAnyPath_,
                       "let glTF files read buffers and images outside their folder");
    command_
        ->add_option("--cache-mb", cacheMb_, "bound of the asset cache in MiB (least recently used dropped past it)")
        ->capture_default_str();
}

int BatchCommand::run() {
    if (workers_ < 0 || workers_ > 1024) throw usageError("--workers: expected 0 (all cores) to 1024");
    if (cacheMb_ < 1 || cacheMb_ > (1 << 24)) throw usageError("--cache-mb: expected 1 to 16777216");
    batch::JobList list = batch::readJobsFile(jobs_, allowAnyPath_);
    if (!list.errors.empty()) { // nothing is rendered while any line is wrong
        printErrors(list.errors, "bad lines");
        return int(ExitCode::BadInput);
    }
    batch::removeStaleTemporaries(list.jobs);
    batch::ProgressReport report(stderr, isatty(STDERR_FILENO) != 0);
    batch::RunOptions options;
    options.workers = workers_;
    options.resume = resume_;
    options.failFast = failFast_;
    options.allowAnyPath = allowAnyPath_;
    options.cacheBytes = std::size_t(cacheMb_) << 20;
    options.stop = &interrupted;
    options.onProgress = [&report](const batch::Progress& p) { report.update(p); };
    std::signal(SIGINT, onInterrupt);
    batch::Summary summary = batch::runJobs(list.jobs, options);
    std::signal(SIGINT, SIG_DFL);
    report.finish();
    std::string failedPath = batch::failedJobsPath(jobs_);
    bool wroteFailed = batch::writeFailedJobs(summary, failedPath);
    printSummary(summary, failedPath, wroteFailed);
    return interrupted ? 128 + SIGINT : summary.exitCode();
}

} // namespace phong::cli
