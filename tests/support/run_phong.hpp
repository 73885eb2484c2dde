// Test support: run the `phong` binary as a user would, capturing its exit code and stderr.
#pragma once

#include <string>

namespace phong::testing {

struct RunResult {
    int exitCode = -1;
    std::string err; // everything written to stderr
    std::string out; // everything written to stdout
};

// `args` is appended to the binary's path as a shell command line (quote it yourself).
RunResult runPhong(const std::string& args);

// Reads a whole file (empty if missing).
std::string readFile(const std::string& path);
void writeFile(const std::string& path, const std::string& contents);

} // namespace phong::testing
