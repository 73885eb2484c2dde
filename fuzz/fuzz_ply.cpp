// libFuzzer target: the PLY reader (loadPly). The input is written as `m.ply` and loaded,
// leniently and then strictly (the first byte's parity picks), with warnings discarded.
#include "fuzz_support.hpp"
#include "scene/mesh_formats.hpp"

#include <phong/error.hpp>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::filesystem::path& dir = phong::fuzz::scratchDir("ply");
    phong::fuzz::writeFile(dir / "m.ply", phong::fuzz::asText(data, size));
    phong::LoadOptions options;
    options.strict = size > 0 && (data[0] & 1);
    options.onWarning = [](const std::string&) {};
    try {
        for (const phong::Object& object : phong::loadPly((dir / "m.ply").string(), options)) {
            // What every loader promises: whole triangles, indices in range, a normal per position.
            const phong::Mesh& mesh = *object.mesh;
            if (mesh.indices.size() % 3 != 0 || mesh.normals.size() != mesh.positions.size() ||
                (!mesh.uvs.empty() && mesh.uvs.size() != mesh.positions.size()))
                __builtin_trap();
            for (std::uint32_t i : mesh.indices)
                if (i >= mesh.positions.size()) __builtin_trap();
        }
    } catch (const phong::Error&) {
        // A refused file is the right answer.
    }
    return 0;
}
