// One batch job rendered by a worker (see run_job.hpp).
#include "batch/run_job.hpp"

#include "batch/batch_run.hpp"
#include "gl/gl_renderer.hpp"
#include "gl/probe.hpp"
#include "image/atomic_file.hpp"
#include "image/png.hpp"

#include <cstring>
#include <filesystem>
#include <fstream>
#include <mutex>

namespace phong::batch {

const std::string& autoBackend() {
    static std::once_flag once;
    static std::string backend;
    std::call_once(once, [] {
        gl::Probe probe = gl::probe();
        backend = probe.available && probe.hardware ? "gl" : "soft";
    });
    return backend;
}

Worker::Worker(AssetCache& assets) : assets_(assets) {}
Worker::~Worker() = default;

Renderer& Worker::renderer(const std::string& backend) {
    const std::string& chosen = backend == "auto" ? autoBackend() : backend;
    std::unique_ptr<Renderer>& r = chosen == "gl" ? gl_ : soft_;
    if (!r) r = chosen == "gl" ? makeGlRenderer() : makeSoftRenderer();
    return *r;
}

std::vector<OutputFile> Worker::render(const Job& job) {
    JobPlan plan = planJob(job, assets_);
    Renderer& r = renderer(plan.backend);
    std::vector<OutputFile> files;
    if (!plan.aovs.empty()) {
        // The terms come from the back end that drew the colour, as `phong render --aov` does it.
        std::vector<FloatImage> terms;
        if (auto* gl = dynamic_cast<gl::GlRenderer*>(&r)) {
            std::vector<std::string_view> names;
            for (soft::Aov aov : plan.aovs) names.push_back(soft::aovNames()[std::size_t(aov)]);
            terms = gl->renderAovs(plan.scene, plan.options, names);
        } else {
            terms = soft::renderAovs(plan.scene, plan.options, plan.aovs);
        }
        for (std::size_t i = 0; i < terms.size(); ++i)
            files.push_back(
                {aovOutputPath(job.output, plan.aovs[i]), encodePng(soft::aovToImage(terms[i], plan.aovs[i]))});
    }
    r.render(plan.scene, plan.options, image_);
    files.push_back({job.output, encodePng(image_)});
    return files;
}

void Worker::run(const Job& job) {
    for (const OutputFile& file : render(job))
        writeOutputFile(file.path, {reinterpret_cast<const char*>(file.png.data()), file.png.size()});
}

void writeOutputFile(const std::string& path, std::string_view bytes) {
    std::filesystem::path folder = std::filesystem::path(path).parent_path();
    std::error_code ignored; // a folder that cannot be made is reported by the write itself
    if (!folder.empty()) std::filesystem::create_directories(folder, ignored);
    writeFileAtomically(path, {reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()}, "PNG", Sync::Later);
}

void syncOutputs(const std::vector<Job>& jobs) {
    std::vector<std::string> folders;
    std::string last;
    for (const Job& job : jobs) {
        std::string folder = std::filesystem::path(job.output).parent_path().string();
        if (folders.empty() || folder != last) folders.push_back(folder), last = folder; // syncFolders dedups the rest
    }
    std::string reason = syncFolders(folders);
    if (!reason.empty()) throw backendError("cannot sync the outputs: " + reason);
}

bool outputComplete(const std::string& path) {
    static constexpr unsigned char kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    static constexpr unsigned char kIend[12] = {0, 0, 0, 0, 'I', 'E', 'N', 'D', 0xae, 0x42, 0x60, 0x82};
    std::ifstream in(path, std::ios::binary);
    unsigned char head[8] = {}, tail[12] = {};
    if (!in.read(reinterpret_cast<char*>(head), 8) || !in.seekg(-12, std::ios::end) ||
        !in.read(reinterpret_cast<char*>(tail), 12))
        return false;
    return std::memcmp(head, kSignature, 8) == 0 && std::memcmp(tail, kIend, 12) == 0;
}

namespace {

// The calling thread's worker (its renderers live as long as the thread), over the process's cache.
Worker& threadWorker(bool allowAnyPath) {
    thread_local Worker plain(processAssets(false)), anyPath(processAssets(true));
    return allowAnyPath ? anyPath : plain;
}

} // namespace

std::vector<OutputFile> renderJob(const Job& job, bool allowAnyPath) { return threadWorker(allowAnyPath).render(job); }

void runJob(const Job& job, bool allowAnyPath) { threadWorker(allowAnyPath).run(job); }

} // namespace phong::batch
