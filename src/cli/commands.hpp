// The subcommands of `phong`, one file each. Each registers itself on the app and runs
// when chosen; run() returns the exit code and throws phong::Error for failures.
#pragma once

#include "cli/output_options.hpp"
#include "cli/scene_options.hpp"

#include <CLI/CLI.hpp>

#include <string>

namespace phong::cli {

class RenderCommand {
public:
    explicit RenderCommand(CLI::App& app);
    bool chosen() const { return command_->parsed(); }
    int run();

private:
    CLI::App* command_;
    SceneOptions scene_;
    OutputOptions output_;
    std::string aov_;                // --aov: per-term images (cli/aov_output.hpp)
    std::string aovFormat_ = "png";
    CLI::Option* aovFormatOption_ = nullptr;
};

class BenchCommand {
public:
    explicit BenchCommand(CLI::App& app);
    bool chosen() const { return command_->parsed(); }
    int run();

private:
    CLI::App* command_;
    SceneOptions scene_;
    int frames_ = 20;
    int warmup_ = 3;
    std::string backends_ = "gl,soft";
    std::string suite_; // --suite's scene names; empty: all
    bool json_ = false;
    std::string load_; // --load FILE: time loading it instead of frames (bench_load.hpp)
    int runs_ = 5;
    CLI::Option *framesOption_ = nullptr, *warmupOption_ = nullptr, *backendsOption_ = nullptr,
                *suiteOption_ = nullptr, *loadOption_ = nullptr;
};

class ViewCommand {
public:
    explicit ViewCommand(CLI::App& app);
    bool chosen() const { return command_->parsed(); }
    int run();

private:
    CLI::App* command_;
    SceneOptions scene_;
    bool spin_ = false;
    int frames_ = 0;
    std::string screenshot_;
};

class DoctorCommand {
public:
    explicit DoctorCommand(CLI::App& app);
    bool chosen() const { return command_->parsed(); }
    int run();

private:
    CLI::App* command_;
    bool json_ = false;
};

// `phong compare`, `probe`, `turntable`: the chapter shown (compare_command.cpp, ...).
// `compare --what shading`'s scene when neither MESH nor --scene is given, and its sh unless
// --shininess is (compare_command.cpp says why; the README's figure uses them).
inline constexpr const char* kShadingSlideMesh = "builtin:sphere:8";
inline constexpr const char* kShadingSlideShininess = "40";
class CompareCommand {
public:
    explicit CompareCommand(CLI::App& app);
    bool chosen() const { return command_->parsed(); }
    int run();

private:
    CLI::App* command_;
    SceneOptions scene_;
    std::string what_ = "lighting";
    OutputOptions output_;
};

class ProbeCommand {
public:
    explicit ProbeCommand(CLI::App& app);
    bool chosen() const { return command_->parsed(); }
    int run();

private:
    CLI::App* command_;
    SceneOptions scene_;
    std::string pixel_;
    bool json_ = false;
};

class TurntableCommand {
public:
    explicit TurntableCommand(CLI::App& app);
    bool chosen() const { return command_->parsed(); }
    int run();

private:
    CLI::App* command_;
    SceneOptions scene_;
    int frames_ = 36;
    double fps_ = 12.0;
    std::string output_ = "turntable.gif";
    bool dither_ = false;
};

// Frame `frame` of the turntable: `camera` turned by 60°·frame/fps about its up axis through `at`.
Camera turntableCamera(const Camera& camera, int frame, double fps);

// `phong batch JOBS.jsonl`: many jobs over worker threads (batch_command.cpp, src/batch/).
class BatchCommand {
public:
    explicit BatchCommand(CLI::App& app);
    bool chosen() const { return command_->parsed(); }
    int run();

private:
    CLI::App* command_;
    std::string jobs_;
    int workers_ = 0;
    bool resume_ = false;
    bool failFast_ = false;
    bool allowAnyPath_ = false;
    long long cacheMb_ = 1024; // AssetCache::kDefaultBudget
};

} // namespace phong::cli
