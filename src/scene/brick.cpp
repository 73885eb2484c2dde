// The brick colour map: consumes a size; produces an RGBA8 image (top row first) of red-brown
// bricks in running bond with light grey mortar, the built-in teapot's texture. Every number
// comes from an integer hash of the texel and brick coordinates, so the image is identical on
// every machine, and everything is periodic in the image size, so it tiles under REPEAT.
#include "scene/assets.hpp"

#include <phong/error.hpp>
#include <phong/texture.hpp>

#include <glm/common.hpp>
#include <glm/vec3.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>

namespace phong {
namespace {

// The wall's layout, in bricks per image side: integral, so that the edges meet under REPEAT;
// an even number of courses, so that the half-brick offset of running bond repeats too.
constexpr int kBricksAcross = 4;
constexpr int kCourses = 8;
constexpr float kMortarHalf = 0.06f; // half a joint, as a fraction of one course's height
constexpr float kBevel = 0.10f;      // brick edges darken over this fraction of a course

constexpr glm::vec3 kBrickColour{146.0f, 64.0f, 46.0f};    // red-brown, 8-bit units
constexpr glm::vec3 kMortarColour{188.0f, 186.0f, 180.0f}; // light, slightly warm grey

// A 32-bit integer mixer (Wellons' "lowbias32"): every input bit flips about half the output bits.
std::uint32_t mix(std::uint32_t x) {
    x ^= x >> 16;
    x *= 0x7feb352dU;
    x ^= x >> 15;
    x *= 0x846ca68bU;
    x ^= x >> 16;
    return x;
}

// Uniform in [−1, 1], from two lattice coordinates and a stream number.
float hashSigned(int a, int b, std::uint32_t stream) {
    const std::uint32_t h = mix(std::uint32_t(a) ^ mix(std::uint32_t(b) ^ mix(stream)));
    return float(h >> 8) / float(1 << 23) - 1.0f; // 24 bits of the hash
}

enum Stream : std::uint32_t { kBrightness = 1, kHue = 2, kGrain = 3, kSpeck = 4, kMottle = 5 };

// Smooth value noise on a `cells`×`cells` lattice over the image, wrapping at the edges.
float mottle(float x, float y, int cells) {
    const float fx = x * float(cells), fy = y * float(cells);
    const int x0 = int(std::floor(fx)), y0 = int(std::floor(fy));
    const float tx = glm::smoothstep(0.0f, 1.0f, fx - float(x0)), ty = glm::smoothstep(0.0f, 1.0f, fy - float(y0));
    auto at = [&](int i, int j) {
        return hashSigned((i % cells + cells) % cells, (j % cells + cells) % cells, kMottle);
    };
    const float top = glm::mix(at(x0, y0), at(x0 + 1, y0), tx);
    const float bottom = glm::mix(at(x0, y0 + 1), at(x0 + 1, y0 + 1), tx);
    return glm::mix(top, bottom, ty);
}

// The colour of the wall at texel (x, y) of a size×size image, 8-bit units before rounding.
glm::vec3 wall(int x, int y, int size) {
    const float u = (float(x) + 0.5f) / float(size), v = (float(y) + 0.5f) / float(size);
    const float fy = v * kCourses;
    const int course = int(fy);
    const float fx = u * kBricksAcross + (course % 2 == 1 ? 0.5f : 0.0f); // running bond
    const int column = int(std::floor(fx));
    const int brick = column % kBricksAcross; // the brick cut by the right edge goes on at the left

    // Distance to the nearest joint, in course heights (a brick is 2 courses wide: 4 × 8 on a square).
    const float aspect = float(kCourses) / float(kBricksAcross);
    const float lx = fx - float(column), ly = fy - float(course);
    const float toJoint = std::min(std::min(lx, 1.0f - lx) * aspect, std::min(ly, 1.0f - ly));

    const float grain = hashSigned(x, y, kGrain);
    if (toJoint < kMortarHalf) {
        const float shade = 0.9f + 0.1f * toJoint / kMortarHalf; // the joint's middle lies deeper
        return kMortarColour * shade + glm::vec3(10.0f * grain);
    }
    const float brightness = 1.0f + 0.12f * hashSigned(brick, course, kBrightness);
    const float hue = 0.07f * hashSigned(brick, course, kHue); // some bricks browner, some redder
    const float bevel = 0.8f + 0.2f * glm::smoothstep(kMortarHalf, kMortarHalf + kBevel, toJoint);
    const float speck = hashSigned(x, y, kSpeck) > 0.96f ? 0.75f : 1.0f; // dark grains of burnt clay
    const float cloud = 1.0f + 0.08f * mottle(u, v, 4 * kCourses);
    const glm::vec3 base = kBrickColour * glm::vec3(1.0f + hue, 1.0f - hue, 1.0f - hue);
    return base * (brightness * bevel * speck * cloud) + glm::vec3(8.0f * grain);
}

} // namespace

Image makeBrickImage(int size) {
    constexpr int kMinSize = 16, kMaxSize = 8192; // below 16 texels the joints vanish
    if (size < kMinSize || size > kMaxSize)
        throw usageError("brick texture size " + std::to_string(size) + ": must be " + std::to_string(kMinSize) + ".." +
                         std::to_string(kMaxSize));
    Image image(size, size);
    for (int y = 0; y < size; ++y) {
        for (int x = 0; x < size; ++x) {
            const glm::vec3 c = glm::clamp(wall(x, y, size), 0.0f, 255.0f);
            std::uint8_t* texel = image.at(x, y);
            for (int k = 0; k < 3; ++k) texel[k] = std::uint8_t(std::lround(c[k]));
            texel[3] = 255;
        }
    }
    return image;
}

std::shared_ptr<const Texture> brickTexture() {
    // A function-local static: built once, and C++ makes its initialisation thread-safe.
    static const std::shared_ptr<const Texture> brick =
        std::make_shared<const Texture>(Texture::fromImage(makeBrickImage(512), "builtin:brick"));
    return brick;
}

} // namespace phong
