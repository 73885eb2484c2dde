// libFuzzer target: the OBJ and MTL readers (loadObj). The input is an OBJ file; a line
// `#---mtl` splits it, and what follows is written beside it as `m.mtl` (which the OBJ can
// name with `mtllib m.mtl`). `t.png`, a valid 2×2 texture, is there for map_Kd to find.
#include "fuzz_support.hpp"
#include "image/png.hpp"
#include "scene/assets.hpp"

#include <phong/error.hpp>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    std::string_view text = phong::fuzz::asText(data, size);
    if (phong::fuzz::namesOutsideFiles(text)) return -1; // not added to the corpus
    const std::filesystem::path& dir = phong::fuzz::scratchDir("obj");
    static bool textureWritten = [&] {
        phong::Image texture(2, 2);
        for (std::uint8_t& byte : texture.pixels) byte = 200;
        phong::writePng(texture, (dir / "t.png").string());
        return true;
    }();
    (void)textureWritten;
    std::size_t split = text.find("#---mtl");
    phong::fuzz::writeFile(dir / "m.obj", text.substr(0, split));
    phong::fuzz::writeFile(dir / "m.mtl", split == std::string_view::npos ? "" : text.substr(split));
    try {
        phong::LoadOptions options; // lenient or strict by the first byte's parity; warnings discarded
        options.strict = size > 0 && (data[0] & 1);
        options.onWarning = [](const std::string&) {};
        std::vector<phong::Object> objects = phong::loadObj((dir / "m.obj").string(), options);
        // What the loader promises (DESIGN.md §2): whole triangles, indices in range, a normal
        // and a uv per position.
        for (const phong::Object& object : objects) {
            const phong::Mesh& mesh = *object.mesh;
            if (mesh.indices.size() % 3 != 0 || mesh.normals.size() != mesh.positions.size() ||
                mesh.uvs.size() != mesh.positions.size())
                __builtin_trap();
            for (std::uint32_t i : mesh.indices)
                if (i >= mesh.positions.size()) __builtin_trap();
        }
    } catch (const phong::Error&) {
        // A refused file is the right answer.
    }
    return 0;
}
