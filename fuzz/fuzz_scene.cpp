// libFuzzer target: scene JSON files (loadSceneFile), nesting-depth limit included. The input
// is written as `s.json`; `m.obj` (a triangle) and `t.png` sit beside it for its paths.
#include "fuzz_support.hpp"

#include "image/png.hpp"
#include "scene/scene_file.hpp"

#include <phong/error.hpp>

#include <cctype>

namespace {

// A built-in with a big tessellation level (builtin:sphere:2048 is 16 M triangles, allowed)
// takes seconds to build: inside the limits, but no use to a fuzzer running 1000 inputs/s.
bool namesBigBuiltin(std::string_view text) {
    for (std::size_t at = text.find("builtin:"); at != std::string_view::npos; at = text.find("builtin:", at + 1)) {
        std::size_t colon = text.find(':', at + 8);
        if (colon == std::string_view::npos) break;
        std::size_t digits = 0;
        while (colon + 1 + digits < text.size() && std::isdigit(static_cast<unsigned char>(text[colon + 1 + digits])))
            ++digits;
        if (digits >= 3) return true;
    }
    return false;
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    std::string_view text = phong::fuzz::asText(data, size);
    if (phong::fuzz::namesOutsideFiles(text) || namesBigBuiltin(text)) return -1;
    const std::filesystem::path& dir = phong::fuzz::scratchDir("scene");
    static bool filesWritten = [&] {
        phong::Image texture(2, 2);
        for (std::uint8_t& byte : texture.pixels) byte = 200;
        phong::writePng(texture, (dir / "t.png").string());
        phong::fuzz::writeFile(dir / "m.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
        return true;
    }();
    (void)filesWritten;
    phong::fuzz::writeFile(dir / "s.json", text);
    try {
        phong::SceneFile file = phong::loadSceneFile((dir / "s.json").string());
        if (file.scene.lights.size() > 64) __builtin_trap(); // far over any light limit
    } catch (const phong::Error&) {
    }
    return 0;
}
