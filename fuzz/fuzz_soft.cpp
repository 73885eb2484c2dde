// libFuzzer target: the soft pipeline (makeSoftRenderer()->render) fed hostile triangles on
// tiny images. The input's bytes become, in order: the image size (1..64 per side), the
// shading mode, cull, a world matrix (16 floats: w ≤ 0, NaN, 1e30 all reachable), then
// positions (x, y, z floats) and finally indices (uint16, so that most land in range and
// some do not). A few special values are mixed in by byte tags so that NaN, ±Inf, 1e30,
// -0 and exact duplicates (zero-area triangles) are common instead of rare.
#include "fuzz_support.hpp"

#include <phong/error.hpp>
#include <phong/renderer.hpp>

#include <cmath>
#include <cstring>
#include <limits>
#include <memory>

namespace {

class Bytes {
  public:
    Bytes(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}
    bool empty() const { return at_ >= size_; }
    std::uint8_t byte() { return at_ < size_ ? data_[at_++] : 0; }
    float number() {
        switch (byte() % 12) {
        case 0: return std::numeric_limits<float>::quiet_NaN();
        case 1: return std::numeric_limits<float>::infinity();
        case 2: return -std::numeric_limits<float>::infinity();
        case 3: return 1e30f;
        case 4: return -1e30f;
        case 5: return 0.0f;
        case 6: return -0.0f;
        case 7: return std::numeric_limits<float>::denorm_min();
        case 8: return float(std::int8_t(byte())); // small integers: shared edges and vertices
        default: {
            float f = 0.0f;
            std::uint8_t raw[4] = {byte(), byte(), byte(), byte()};
            std::memcpy(&f, raw, sizeof f);
            return f;
        }
        }
    }

  private:
    const std::uint8_t* data_;
    std::size_t size_;
    std::size_t at_ = 0;
};

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static std::unique_ptr<phong::Renderer> renderer = phong::makeSoftRenderer();
    Bytes in(data, size);
    phong::RenderOptions options;
    options.width = 1 + in.byte() % 64;
    options.height = 1 + in.byte() % 64;
    options.threads = 1 + in.byte() % 2;
    std::uint8_t modes = in.byte();
    options.shading = phong::Shading(modes % 4);
    options.cull = phong::Cull(modes / 4 % 3);
    options.twoSided = modes & 0x40;
    options.specular = phong::SpecularModel(modes >> 7);

    auto mesh = std::make_shared<phong::Mesh>();
    phong::Object object;
    if (in.byte() & 1)
        for (int i = 0; i < 16; ++i) object.world[i / 4][i % 4] = in.number();
    std::size_t vertexCount = in.byte() % 32;
    for (std::size_t i = 0; i < vertexCount; ++i) mesh->positions.push_back({in.number(), in.number(), in.number()});
    std::uint8_t attributes = in.byte();
    if (attributes & 1)
        for (std::size_t i = 0; i < vertexCount; ++i) mesh->normals.push_back({in.number(), in.number(), in.number()});
    if (attributes & 2)
        for (std::size_t i = 0; i < vertexCount; ++i) mesh->uvs.push_back({in.number(), in.number()});
    while (!in.empty()) {
        std::uint16_t index = std::uint16_t(in.byte() | (in.byte() << 8));
        mesh->indices.push_back(vertexCount && index < 0xF000 ? index % vertexCount : index);
    }
    // Huge index counts: the same triangles repeated, so that binning and the per-tile lists grow.
    if (attributes & 4 && mesh->indices.size() >= 3) {
        std::vector<std::uint32_t> triangles(mesh->indices.begin(), mesh->indices.begin() + std::ptrdiff_t(mesh->indices.size() / 3 * 3));
        while (mesh->indices.size() < 60000) mesh->indices.insert(mesh->indices.end(), triangles.begin(), triangles.end());
        mesh->indices.resize(mesh->indices.size() / 3 * 3 + (attributes & 8 ? 1 : 0)); // and a partial one
    }
    object.mesh = mesh;
    phong::Scene scene;
    scene.objects.push_back(std::move(object));
    try {
        phong::Image image = renderer->render(scene, options);
        if (image.width != options.width || image.height != options.height ||
            image.pixels.size() != std::size_t(image.width) * std::size_t(image.height) * 4)
            __builtin_trap();
    } catch (const phong::Error&) {
        // Refusing a mesh (an index out of range, a partial triangle) is allowed; crashing is not.
    }
    return 0;
}
