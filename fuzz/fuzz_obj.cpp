// libFuzzer target: the OBJ and MTL readers (loadObj). The input is an OBJ file; a line
// `#---mtl` splits it, and what follows is written beside it as `m.mtl` (which the OBJ can
// name with `mtllib m.mtl`). `t.png`, a valid 2×2 texture, is there for map_Kd to find.
// Differential too: the file is read again in small chunks on 3 threads (chunk size from the
// first byte), and must give the same meshes, warnings and error as one chunk on one thread.
#include "fuzz_support.hpp"
#include "image/png.hpp"
#include "scene/assets.hpp"
#include "scene/obj_chunks.hpp"

#include <phong/error.hpp>

#include <cstring>

namespace {

struct Read {
    std::vector<phong::Object> objects;
    std::vector<std::string> warnings;
    std::string error;
};

Read readChunked(const std::string& path, phong::LoadOptions options, int threads, std::size_t chunkBytes) {
    Read r;
    options.threads = threads;
    options.onWarning = [&](const std::string& line) { r.warnings.push_back(line); };
    try {
        r.objects = phong::obj::loadObjChunked(path, options, chunkBytes);
    } catch (const phong::Error& e) {
        r.error = e.what();
    }
    return r;
}

template <class T> bool same(const std::vector<T>& a, const std::vector<T>& b) {
    return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

bool same(const Read& a, const Read& b) {
    if (a.error != b.error || a.warnings != b.warnings || a.objects.size() != b.objects.size()) return false;
    for (std::size_t i = 0; i < a.objects.size(); ++i) {
        const phong::Mesh &x = *a.objects[i].mesh, &y = *b.objects[i].mesh;
        if (x.name != y.name || !same(x.positions, y.positions) || !same(x.normals, y.normals) || !same(x.uvs, y.uvs) ||
            x.indices != y.indices)
            return false;
    }
    return true;
}

} // namespace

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
    phong::LoadOptions options; // lenient or strict by the first byte's parity; warnings discarded
    options.strict = size > 0 && (data[0] & 1);
    std::size_t small = size > 0 ? std::size_t(data[0] >> 1) % 32 + 1 : 1;
    if (!same(readChunked((dir / "m.obj").string(), options, 1, std::size_t(1) << 30),
              readChunked((dir / "m.obj").string(), options, 3, small)))
        __builtin_trap();
    try {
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
