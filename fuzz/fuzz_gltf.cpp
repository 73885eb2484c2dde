// libFuzzer target: the glTF loader (loadGltf). The input is written as `a.gltf`; the loader
// tells GLB from JSON by its magic bytes. `b.bin` (64 bytes of floats and indices) and `t.png`
// sit beside it for buffer and image URIs to find.
#include "fuzz_support.hpp"

#include "image/png.hpp"
#include "scene/assets.hpp"

#include <phong/error.hpp>

#include <cstring>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    std::string_view text = phong::fuzz::asText(data, size);
    if (phong::fuzz::namesOutsideFiles(text)) return -1;
    const std::filesystem::path& dir = phong::fuzz::scratchDir("gltf");
    static bool filesWritten = [&] {
        phong::Image texture(2, 2);
        for (std::uint8_t& byte : texture.pixels) byte = 200;
        phong::writePng(texture, (dir / "t.png").string());
        // A triangle: 3 positions (36 bytes) and 3 uint16 indices (6 bytes + 2 of padding), 64 bytes in all.
        float positions[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
        std::uint16_t indices[4] = {0, 1, 2, 0};
        char bin[64] = {};
        std::memcpy(bin, positions, sizeof positions);
        std::memcpy(bin + 36, indices, sizeof indices);
        phong::fuzz::writeFile(dir / "b.bin", std::string_view(bin, sizeof bin));
        return true;
    }();
    (void)filesWritten;
    phong::fuzz::writeFile(dir / "a.gltf", text);
    try {
        phong::LoadedAsset asset = phong::loadGltf((dir / "a.gltf").string());
        for (const phong::Object& object : asset.objects)
            for (std::uint32_t i : object.mesh->indices)
                if (i >= object.mesh->positions.size()) __builtin_trap();
    } catch (const phong::Error&) {
    }
    return 0;
}
