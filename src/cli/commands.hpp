// The subcommands of `phong`, one file each. Each registers itself on the app and runs
// when chosen; run() returns the exit code and throws phong::Error for failures.
#pragma once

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
    std::string output_ = "phong.png";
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
    bool json_ = false;
};

} // namespace phong::cli
