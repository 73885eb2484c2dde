// `phong doctor [--json]`: why phong renders the way it does on this machine. Consumes the
// report of doctor_report.hpp; produces it on stdout in sections:
//
//   [egl]       every EGL platform and device tried, and what each answered
//   [gl]        GL_VENDOR, GL_RENDERER, GL_VERSION, GL_SHADING_LANGUAGE_VERSION, EGL version
//   [backend]   what `--backend auto` will choose, and why (chooseBackend's own reasoning)
//   [cpu]       the x86 features the soft back end can dispatch to, and what it uses
//   [libraries] libpng, libjpeg-turbo, libwebp, giflib, OpenEXR, FreeType, GLFW, Dear ImGui, GLM, compiler
//   [display]   whether `phong view` can open a window
//   [programs]  ffmpeg (turntable's MP4), xvfb-run
//   [problems]  each failed probe and what to install or set
//
// or, with --json, one object: {"egl": {key: value}, ..., "problems": [{"what", "fix"}]}.
// A failure is an answer, not an error: doctor exits 0 whatever it finds, so that it can be
// run exactly where rendering fails (headless servers, containers).
#include "cli/commands.hpp"
#include "cli/doctor_report.hpp"

#include <nlohmann/json.hpp>

#include <iostream>

namespace phong::cli {

namespace {

void printText(std::ostream& out, const DoctorReport& report) {
    for (const DoctorReport::Section& s : report.sections) {
        out << "[" << s.name << "]\n";
        for (const auto& [key, value] : s.entries) out << "  " << key << ": " << value << "\n";
    }
    out << "[problems]\n";
    if (report.problems.empty()) out << "  none\n";
    for (const DoctorReport::Problem& p : report.problems) out << "  " << p.what << "\n    fix: " << p.fix << "\n";
}

void printJson(std::ostream& out, const DoctorReport& report) {
    nlohmann::ordered_json j = nlohmann::ordered_json::object();
    for (const DoctorReport::Section& s : report.sections) {
        nlohmann::ordered_json section = nlohmann::ordered_json::object();
        for (const auto& [key, value] : s.entries) section[key] = value;
        j[s.name] = section;
    }
    j["problems"] = nlohmann::ordered_json::array();
    for (const DoctorReport::Problem& p : report.problems) j["problems"].push_back({{"what", p.what}, {"fix", p.fix}});
    out << j.dump(2) << "\n";
}

} // namespace

DoctorCommand::DoctorCommand(CLI::App& app) {
    command_ = app.add_subcommand("doctor", "Report EGL/GL, the back end auto picks and why, CPU features, libraries, "
                                            "display, helper programs, and how to fix what is missing");
    command_->add_flag("--json", json_, "print one JSON object instead of text");
}

int DoctorCommand::run() {
    DoctorReport report = examineMachine();
    json_ ? printJson(std::cout, report) : printText(std::cout, report);
    return 0;
}

} // namespace phong::cli
