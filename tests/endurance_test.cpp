// Endurance (issue 7): 5,000 renders in one process through the library API, alternating
// scenes (teapot, sphere, cube, each with its own material), sizes (32×32 … 160×120) and back
// ends (gl, soft). Resident memory may grow less than 5 % after a warm-up of 200 renders, and
// no frame may be blank or stale: each frame differs from the previous one (another scene)
// and is byte-identical to the first render of the same back end, scene and size.
//
// `make asan-test` runs it too, all 5,000 frames (about 6 s there), but without the
// resident-memory bound: AddressSanitizer keeps freed blocks in its quarantine (256 MiB by
// default) on purpose, so resident memory grows however phong behaves (213 → 461 MB measured);
// LeakSanitizer's check at exit looks for leaks there instead.
#include "support/scenes.hpp"

#include "scene/assets.hpp"

#include <phong/renderer.hpp>

#include <gtest/gtest.h>

#include <unistd.h>

#include <array>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <map>
#include <tuple>

namespace phong::testing {
namespace {

constexpr int kRenders = 5000;
constexpr int kWarmup = 200;
#if defined(__SANITIZE_ADDRESS__)
constexpr bool kAddressSanitizer = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr bool kAddressSanitizer = true;
#else
constexpr bool kAddressSanitizer = false;
#endif
#else
constexpr bool kAddressSanitizer = false;
#endif

// Resident set size in bytes (/proc/self/statm's second field is in pages).
std::size_t residentBytes() {
    std::ifstream statm("/proc/self/statm");
    std::size_t size = 0, resident = 0;
    statm >> size >> resident;
    return resident * std::size_t(::sysconf(_SC_PAGESIZE));
}

std::uint64_t checksum(const Image& image) { // FNV-1a over the size and the pixels
    std::uint64_t h = 1469598103934665603ull;
    auto mix = [&](std::uint8_t b) { h = (h ^ b) * 1099511628211ull; };
    for (int v : {image.width, image.height})
        for (int i = 0; i < 4; ++i) mix(std::uint8_t(v >> (8 * i)));
    for (std::uint8_t b : image.pixels) mix(b);
    return h;
}

// Pixels that are not the background: a blank frame has none.
int coveredPixels(const Image& image, const Scene& scene) {
    int covered = 0;
    std::uint8_t bg[3] = {std::uint8_t(scene.background.r * 255.0f + 0.5f), std::uint8_t(scene.background.g * 255.0f + 0.5f),
                          std::uint8_t(scene.background.b * 255.0f + 0.5f)};
    for (std::size_t i = 0; i < image.pixels.size(); i += 4)
        if (std::abs(image.pixels[i] - bg[0]) > 2 || std::abs(image.pixels[i + 1] - bg[1]) > 2 ||
            std::abs(image.pixels[i + 2] - bg[2]) > 2)
            ++covered;
    return covered;
}

std::array<Scene, 3> scenes() {
    // Low tessellations keep 5,000 frames within a minute on two cores; what is tested is the
    // back ends' state from frame to frame, not their triangle throughput.
    std::array<Scene, 3> s;
    const char* meshes[3] = {"builtin:teapot:4", "builtin:sphere:12", "builtin:cube"};
    for (int i = 0; i < 3; ++i) {
        s[std::size_t(i)].objects = loadMesh(meshes[i]);
        Material& m = s[std::size_t(i)].objects[0].material;
        if (i == 1) {
            m.diffuse = {0.2f, 0.6f, 1.0f};
            m.shininess = 40.0f;
        } else if (i == 2) {
            m.diffuseMap = nullptr; // untextured: the material's colour alone
            m.diffuse = {1.0f, 0.5f, 0.1f};
            m.emissive = {0.05f, 0.0f, 0.1f};
        }
    }
    s[2].camera.eye = {25.0f, 35.0f, 30.0f};
    return s;
}

TEST(Endurance, FiveThousandRendersNeitherLeakNorGoBlankOrStale) {
    std::array<Scene, 3> scene = scenes();
    const std::array<std::pair<int, int>, 4> sizes{{{32, 32}, {64, 48}, {96, 72}, {160, 120}}};
    std::unique_ptr<Renderer> backends[2] = {makeGlRenderer(), makeSoftRenderer()};
    std::map<std::tuple<int, int, int>, std::uint64_t> first; // (back end, scene, size) → checksum
    std::uint64_t previous = 0;
    std::size_t residentAfterWarmup = 0;
    int failures = 0;
    for (int i = 0; i < kRenders && failures < 10; ++i) {
        // Period 24: every (scene, size, back end) in turn, the scene changing every frame.
        int s = i % 3, z = i / 3 % 4, b = i / 12 % 2;
        RenderOptions options;
        options.width = sizes[std::size_t(z)].first;
        options.height = sizes[std::size_t(z)].second;
        options.threads = 2;
        Image image = backends[b]->render(scene[std::size_t(s)], options);
        std::uint64_t sum = checksum(image);
        auto [it, added] = first.try_emplace({b, s, z}, sum);
        bool blank = coveredPixels(image, scene[std::size_t(s)]) < options.width * options.height / 20;
        bool stale = !added && sum != it->second;
        bool repeated = i > 0 && sum == previous;
        if (blank || stale || repeated) {
            ++failures;
            ADD_FAILURE() << "render " << i << " (back end " << b << ", scene " << s << ", " << options.width << "x"
                          << options.height << "): " << (blank ? "blank " : "")
                          << (stale ? "differs from the first render of the same frame " : "")
                          << (repeated ? "same as the previous (another scene's) frame" : "");
        }
        previous = sum;
        if (i + 1 == kWarmup) residentAfterWarmup = residentBytes();
    }
    std::size_t residentAtEnd = residentBytes();
    RecordProperty("resident_after_warmup", std::to_string(residentAfterWarmup));
    RecordProperty("resident_at_end", std::to_string(residentAtEnd));
    if (!kAddressSanitizer) {
        EXPECT_LT(double(residentAtEnd), double(residentAfterWarmup) * 1.05)
            << "resident memory grew from " << residentAfterWarmup << " to " << residentAtEnd << " bytes";
    }
}

} // namespace
} // namespace phong::testing
