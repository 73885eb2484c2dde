// libFuzzer target: the STL reader (loadStl), through fuzz_support.hpp's meshFileTarget.
#include "fuzz_support.hpp"
#include "scene/mesh_formats.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    return phong::fuzz::meshFileTarget(
        "stl", "stl", [](const std::string& path, const phong::LoadOptions& o) { return phong::loadStl(path, o); },
        data, size);
}
