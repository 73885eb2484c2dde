// phong._batch: the batch library (include/phong/batch.hpp) for phong.batch and phong.dask.
// Consumes jobs as the tuples Python passes around (they pickle, so they travel to Dask
// workers as they are); produces summaries as dicts and PNG bytes. The GIL is released while
// jobs render; phong's errors become phong.errors' exceptions with the same one-line messages.
#include <phong/batch.hpp>
#include <phong/error.hpp>

#include <atomic>
#include <exception>
#include <optional>
#include <pybind11/functional.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <string>
#include <tuple>
#include <vector>

namespace phong::python {
namespace {

namespace py = pybind11;
using batch::Job;

// (source, line, text, folder, output, asset_key): a job as Python holds it.
using JobTuple = std::tuple<std::string, int, std::string, std::string, std::string, std::string>;

JobTuple toTuple(const Job& j) { return {j.source, j.line, j.text, j.folder, j.output, j.assetKey}; }
Job fromTuple(const JobTuple& t) {
    auto& [source, line, text, folder, output, assetKey] = t;
    return Job{source, line, text, folder, output, assetKey};
}
std::vector<Job> fromTuples(const std::vector<JobTuple>& tuples) {
    std::vector<Job> jobs;
    jobs.reserve(tuples.size());
    for (const JobTuple& t : tuples) jobs.push_back(fromTuple(t));
    return jobs;
}

[[noreturn]] void raise(const Error& e) {
    const char* name = e.code() == ExitCode::Usage      ? "UsageError"
                       : e.code() == ExitCode::BadInput ? "InputError"
                       : e.code() == ExitCode::Backend  ? "BackendError"
                                                        : "Error";
    py::object type = py::module_::import("phong.errors").attr(name);
    PyErr_SetObject(type.ptr(), type(e.what()).ptr());
    throw py::error_already_set();
}

// Runs `f`, turning a phong::Error into its Python exception (with the GIL held).
template <class F> auto translated(F&& f) -> decltype(f()) {
    try {
        return f();
    } catch (const Error& e) {
        raise(e);
    }
}

// Runs `f` with the GIL released; its phong::Error is raised in Python once the GIL is back.
template <class F> auto released(F&& f) -> decltype(f()) {
    std::optional<Error> failure;
    std::optional<decltype(f())> result;
    {
        py::gil_scoped_release unlocked;
        try {
            result.emplace(f());
        } catch (const Error& e) {
            failure.emplace(e);
        }
    }
    if (failure) raise(*failure);
    return std::move(*result);
}

py::tuple jobList(const batch::JobList& list) {
    std::vector<JobTuple> jobs;
    for (const Job& j : list.jobs) jobs.push_back(toTuple(j));
    return py::make_tuple(jobs, list.errors);
}

py::dict summaryDict(const batch::Summary& s) {
    py::list failures, notRun;
    for (const batch::Failure& f : s.failures)
        failures.append(py::dict(py::arg("line") = f.job->line, py::arg("output") = f.job->output,
                                 py::arg("message") = f.message, py::arg("code") = int(f.code)));
    for (const Job* j : s.notRun) notRun.append(j->line);
    return py::dict(py::arg("total") = s.total, py::arg("rendered") = s.rendered, py::arg("skipped") = s.skipped,
                    py::arg("failed") = failures, py::arg("not_run") = notRun, py::arg("seconds") = s.seconds,
                    py::arg("exit_code") = s.exitCode(), py::arg("sync_error") = s.syncError);
}

// runJobs with the GIL released; `progress(done, total, rendered, seconds)` is called with it
// held, and a KeyboardInterrupt there stops the run after the jobs in flight.
py::dict runJobs(const std::vector<JobTuple>& tuples, int workers, bool resume, bool failFast, bool allowAnyPath,
                 const std::string& failedPath, const py::object& progress, std::size_t cacheBytes) {
    std::vector<Job> jobs = fromTuples(tuples);
    std::atomic<bool> stop{false};
    std::exception_ptr callbackError;
    batch::RunOptions options{workers, resume, failFast, allowAnyPath, &stop, {}, cacheBytes};
    options.onProgress = [&](const batch::Progress& p) {
        py::gil_scoped_acquire gil;
        if (PyErr_CheckSignals() != 0) {
            PyErr_Clear();
            stop = true;
        }
        if (progress.is_none() || callbackError) return;
        try {
            progress(p.done, p.total, p.rendered, p.seconds);
        } catch (const py::error_already_set&) { // raised once the run is over, on the calling thread
            callbackError = std::current_exception();
            stop = true;
        }
    };
    batch::Summary summary = released([&] { return batch::runJobs(jobs, options); });
    if (callbackError) std::rethrow_exception(callbackError);
    if (!failedPath.empty()) translated([&] { return batch::writeFailedJobs(summary, failedPath); });
    py::dict out = summaryDict(summary);
    out["interrupted"] = stop.load();
    return out;
}

// One job on this thread: the files as (path, bytes) when gathering, else written here.
py::list renderJob(const JobTuple& tuple, bool gather, bool allowAnyPath) {
    Job job = fromTuple(tuple);
    std::vector<batch::OutputFile> files = released([&] {
        if (gather) return batch::renderJob(job, allowAnyPath);
        batch::runJob(job, allowAnyPath);
        return std::vector<batch::OutputFile>{};
    });
    py::list out;
    for (const batch::OutputFile& f : files)
        out.append(py::make_tuple(f.path, py::bytes(reinterpret_cast<const char*>(f.png.data()), f.png.size())));
    return out;
}

} // namespace
} // namespace phong::python

PYBIND11_MODULE(_batch, m) {
    using namespace phong::python;
    namespace batch = phong::batch;
    m.doc() = "phong's batch library (include/phong/batch.hpp); use it through phong.batch and phong.dask.";
    m.def(
        "read_jobs_file",
        [](const std::string& path, bool allowAnyPath) {
            return jobList(translated([&] { return batch::readJobsFile(path, allowAnyPath); }));
        },
        py::arg("path"), py::arg("allow_any_path") = false, "(jobs, errors): every line checked, nothing rendered");
    m.def(
        "read_job_lines",
        [](const std::vector<std::string>& lines, const std::string& source, const std::string& folder,
           bool allowAnyPath) {
            return jobList(translated([&] { return batch::readJobLines(lines, source, folder, allowAnyPath); }));
        },
        py::arg("lines"), py::arg("source"), py::arg("folder"), py::arg("allow_any_path") = false);
    m.def("run_jobs", &runJobs, py::arg("jobs"), py::arg("workers") = 0, py::arg("resume") = false,
          py::arg("fail_fast") = false, py::arg("allow_any_path") = false, py::arg("failed_path") = "",
          py::arg("progress") = py::none(), py::arg("cache_bytes") = 0, "the jobs over worker threads; a summary dict");
    m.def("render_job", &renderJob, py::arg("job"), py::arg("gather") = false, py::arg("allow_any_path") = false,
          "one job on this thread, through this process's asset cache");
    m.def("failed_jobs_path", &batch::failedJobsPath);
    m.def("set_cache_budget", &batch::setCacheBudget, py::arg("bytes"),
          "bounds this process's asset cache (least recently used assets dropped past it)");
    m.def(
        "sync_outputs",
        [](const std::vector<JobTuple>& jobs) {
            std::vector<Job> checked = fromTuples(jobs);
            released([&] { return batch::syncOutputs(checked), 0; });
        },
        py::arg("jobs"), "flushes the file systems the jobs' outputs are on (after render_job wrote them)");
    m.def("output_complete", &batch::outputComplete, py::arg("path"), "whether the file is a whole PNG");
    m.def(
        "remove_stale_temporaries",
        [](const std::vector<JobTuple>& jobs, bool anyOwner) {
            return batch::removeStaleTemporaries(fromTuples(jobs), anyOwner);
        },
        py::arg("jobs"), py::arg("any_owner") = false);
    m.def(
        "write_file",
        [](const std::string& path, const py::bytes& data) {
            std::string bytes = data;
            translated([&] { return batch::writeOutputFile(path, bytes), 0; });
        },
        "writes the bytes atomically (a gathered output on the client)");
}
