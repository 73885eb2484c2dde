// What `phong doctor` finds on this machine, gathered once and printed as text or JSON:
// sections of key: value lines, and the problems found, each with what to install or set.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace phong::cli {

struct DoctorReport {
    struct Section {
        std::string name;                                         // "egl", "gl", "backend", ...
        std::vector<std::pair<std::string, std::string>> entries; // key, value (keys unique)
        void add(std::string key, std::string value) { entries.emplace_back(std::move(key), std::move(value)); }
    };
    struct Problem {
        std::string what; // what failed, one line
        std::string fix;  // what to install or set, one line
    };
    std::vector<Section> sections;
    std::vector<Problem> problems;
};

// Probes EGL/GL, the back end auto picks, the CPU, the libraries linked in, the display and
// the helper programs. Never throws for what it finds: a failure is an entry and a problem.
DoctorReport examineMachine();

} // namespace phong::cli
