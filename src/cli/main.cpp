// phong: the chapter's Phong lighting on OpenGL ES 3 and on its own CPU pipeline.
// Exit codes (DESIGN.md §3): 0 ok, 2 bad usage, 3 bad input file, 4 rendering failure.
#include "cli/commands.hpp"
#include "cli/suggest.hpp"

#include <phong/error.hpp>

#include <algorithm>
#include <csignal>
#include <iostream>
#include <new>
#include <optional>
#include <string>
#include <vector>

namespace {

constexpr const char* kExitCodes =
    "Exit codes: 0 success; 2 bad usage (the message names the option and what it accepts); 3 bad input file\n"
    "(FILE:LINE: what is wrong); 4 back end or output failure (what was tried and why it failed).";

// `phong help [COMMAND]` is `phong [COMMAND] --help`.
std::vector<std::string> argumentsOf(int argc, char** argv) {
    std::vector<std::string> args(argv, argv + argc);
    if (args.size() >= 2 && args[1] == "help") {
        args.erase(args.begin() + 1);
        args.insert(args.begin() + (args.size() >= 2 ? 2 : 1), "--help");
    }
    return args;
}

std::vector<std::string> commandNames(const CLI::App& app) {
    std::vector<std::string> names;
    for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; }))
        names.push_back(sub->get_name());
    return names;
}

// CLI11's "Could not convert: --frames = abc" in phong's words.
std::string conversionMessage(const std::string& what) {
    const std::string prefix = "Could not convert: ";
    std::size_t eq = what.find(" = ");
    if (what.rfind(prefix, 0) != 0 || eq == std::string::npos) return what;
    return what.substr(prefix.size(), eq - prefix.size()) + ": expected a number, got '" + what.substr(eq + 3) + "'";
}

int usage(const std::string& message) {
    std::cerr << "phong: " << message << "\n";
    return int(phong::ExitCode::Usage);
}

} // namespace

int main(int argc, char** argv) {
    // A file-size limit (ulimit -f) must fail the write with EFBIG, which writePng reports and
    // cleans up after, not kill the process mid-write with SIGXFSZ and leave its temporary file.
    std::signal(SIGXFSZ, SIG_IGN);
    CLI::App app{"phong renders lit, textured meshes with the Phong lighting model of chapter IX\n"
                 "(\"Lighting\") of J. Han's Introduction to Computer Graphics with OpenGL ES."};
    app.name("phong");
    app.set_version_flag("--version", std::string("phong ") + PHONG_VERSION);
    app.require_subcommand(1);
    phong::cli::RenderCommand render(app);
    phong::cli::BenchCommand bench(app);
    phong::cli::ViewCommand view(app);
    phong::cli::DoctorCommand doctor(app);
    phong::cli::CompareCommand compare(app);
    phong::cli::ProbeCommand probe(app);
    phong::cli::TurntableCommand turntable(app);
    phong::cli::BatchCommand batch(app);
    app.footer(std::string("phong help COMMAND shows a command's options.\n\n") + kExitCodes);
    for (CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; }))
        sub->footer(sub->get_footer() + (sub->get_footer().empty() ? "" : "\n\n") + kExitCodes);

    std::vector<std::string> args = argumentsOf(argc, argv);
    std::vector<std::string> names = commandNames(app);
    const std::string first = args.size() > 1 ? args[1] : "";
    if (!first.empty() && first[0] != '-' && std::count(names.begin(), names.end(), first) == 0) {
        std::optional<std::string> near = phong::cli::closest(first, names);
        std::string list;
        for (const std::string& n : names) list += (list.empty() ? "" : ", ") + n;
        return usage("unknown command '" + first + "'" + (near ? " (did you mean " + *near + "?)" : "") +
                     "; accepted: " + list + ", help (see phong --help)");
    }
    try {
        std::vector<std::string> reversed(args.rbegin(), args.rend() - 1); // CLI11 takes them last first
        app.parse(reversed);
    } catch (const CLI::ParseError& e) {
        if (e.get_exit_code() == 0) return app.exit(e); // --help, --version
        if (!first.empty() && first[0] != '-') {
            std::vector<std::string> rest(args.begin() + 2, args.end());
            if (std::optional<std::string> why = phong::cli::explainUsage(*app.get_subcommand(first), rest))
                return usage(*why);
        }
        return usage(conversionMessage(e.what()) + " (see phong " +
                     (first.empty() || first[0] == '-' ? "" : first + " ") + "--help)");
    }
    try {
        if (render.chosen()) return render.run();
        if (bench.chosen()) return bench.run();
        if (view.chosen()) return view.run();
        if (doctor.chosen()) return doctor.run();
        if (compare.chosen()) return compare.run();
        if (probe.chosen()) return probe.run();
        if (turntable.chosen()) return turntable.run();
        if (batch.chosen()) return batch.run();
    } catch (const phong::Error& e) {
        std::cerr << "phong: " << e.what() << "\n";
        return int(e.code());
    } catch (const std::bad_alloc&) {
        std::cerr << "phong: out of memory\n";
        return int(phong::ExitCode::Backend);
    } catch (const std::exception& e) {
        std::cerr << "phong: internal error: " << e.what() << "\n";
        return int(phong::ExitCode::Backend);
    }
    return int(phong::ExitCode::Usage);
}
