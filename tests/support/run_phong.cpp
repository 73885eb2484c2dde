#include "run_phong.hpp"

#include "image_expect.hpp"

#include <sys/wait.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

namespace phong::testing {

std::string readFile(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

void writeFile(const std::string& path, const std::string& contents) {
    std::ofstream(path, std::ios::binary) << contents;
}

RunResult runPhong(const std::string& args) {
    static int counter = 0;
    std::filesystem::path dir = outputDir();
    std::string tag = std::to_string(::getpid()) + "-" + std::to_string(counter++);
    std::string outPath = (dir / ("run-" + tag + ".out")).string();
    std::string errPath = (dir / ("run-" + tag + ".err")).string();
    std::string command = std::string(PHONG_BINARY) + " " + args + " >" + outPath + " 2>" + errPath + " </dev/null";
    int status = std::system(command.c_str());
    RunResult r;
    r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    r.out = readFile(outPath);
    r.err = readFile(errPath);
    std::filesystem::remove(outPath);
    std::filesystem::remove(errPath);
    return r;
}

} // namespace phong::testing
