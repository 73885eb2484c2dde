// phong: the chapter's Phong lighting on OpenGL ES 3 and on its own CPU pipeline.
// Exit codes (DESIGN.md §3): 0 ok, 2 bad usage, 3 bad input file, 4 rendering failure.
#include "cli/commands.hpp"

#include <phong/error.hpp>

#include <csignal>
#include <iostream>
#include <string>
#include <new>

int main(int argc, char** argv) {
    // A file-size limit (ulimit -f) must fail the write with EFBIG, which writePng reports and
    // cleans up after, not kill the process mid-write with SIGXFSZ and leave its temporary file.
    std::signal(SIGXFSZ, SIG_IGN);
    CLI::App app{"phong renders lit, textured meshes with the Phong lighting model of chapter IX\n"
                 "(\"Lighting\") of J. Han's Introduction to Computer Graphics with OpenGL ES."};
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
    std::string first = argc > 1 ? argv[1] : "";
    if (!first.empty() && first[0] != '-' && first != "render" && first != "bench" && first != "view" && first != "doctor" &&
        first != "compare" && first != "probe" && first != "turntable" && first != "batch") {
        std::cerr << "phong: unknown command '" << argv[1] << "' (accepted: render, bench, view, doctor, compare, probe, turntable, batch; see phong --help)\n";
        return int(phong::ExitCode::Usage);
    }
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        if (e.get_exit_code() == 0) return app.exit(e); // --help, --version
        std::cerr << "phong: " << e.what() << " (see phong --help)\n";
        return int(phong::ExitCode::Usage);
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
