// libFuzzer target: the PLY reader (loadPly), through fuzz_support.hpp's meshFileTarget.
#include "fuzz_support.hpp"
#include "scene/mesh_formats.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    return phong::fuzz::meshFileTarget(
        "ply", "ply", [](const std::string& path, const phong::LoadOptions& o) { return phong::loadPly(path, o); },
        data, size);
}
