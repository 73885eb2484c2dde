// What the fuzz targets share: a private folder per process for the files a loader must read
// from disk, and the rule that a phong::Error is an answer while anything else is a bug.
#pragma once

#include "scene/assets.hpp"

#include <phong/error.hpp>
#include <phong/image.hpp>
#include <phong/texture.hpp>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>
#include <string_view>
#include <unistd.h>

namespace phong::fuzz {

// /tmp/phong-fuzz-<name>-<pid>/, made once; libFuzzer runs one input at a time per process.
inline const std::filesystem::path& scratchDir(const char* name) {
    static const std::filesystem::path dir = [&] {
        std::filesystem::path d = std::filesystem::temp_directory_path() /
                                  ("phong-fuzz-" + std::string(name) + "-" + std::to_string(::getpid()));
        std::filesystem::create_directories(d);
        return d;
    }();
    return dir;
}

inline void writeFile(const std::filesystem::path& path, std::string_view bytes) {
    std::FILE* f = std::fopen(path.c_str(), "wb");
    if (!f) std::abort();
    if (!bytes.empty() && std::fwrite(bytes.data(), 1, bytes.size(), f) != bytes.size()) std::abort();
    std::fclose(f);
}

inline std::string_view asText(const std::uint8_t* data, std::size_t size) {
    return {reinterpret_cast<const char*>(data), size};
}

// Inputs that name files outside the scratch folder (absolute paths, `..`, devices) make a
// loader read the fuzzing machine's files: /dev/zero would stream a whole kMaxFileBytes.
// Those paths are the user's own choice on a command line and are tested on their own.
inline bool namesOutsideFiles(std::string_view text) {
    return text.find("..") != std::string_view::npos || text.find("/dev") != std::string_view::npos ||
           text.find("/proc") != std::string_view::npos || text.find("/sys") != std::string_view::npos ||
           text.find(" /") != std::string_view::npos || text.find("\t/") != std::string_view::npos ||
           text.find("\"/") != std::string_view::npos || text.find("file:") != std::string_view::npos;
}

// The body of a mesh-file target (PLY, STL): writes the input as `m.EXT`, loads it leniently
// or strictly (the first byte's parity picks), warnings discarded, and traps unless the
// objects keep what every loader promises: whole triangles, indices in range, a normal per
// position, uvs per position or none.
template <class Load>
int meshFileTarget(const char* name, const char* ext, Load load, const std::uint8_t* data, std::size_t size) {
    const std::filesystem::path& dir = scratchDir(name);
    std::filesystem::path file = dir / (std::string("m.") + ext);
    writeFile(file, asText(data, size));
    phong::LoadOptions options;
    options.strict = size > 0 && (data[0] & 1);
    options.onWarning = [](const std::string&) {};
    try {
        for (const phong::Object& object : load(file.string(), options)) {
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

// The body of an image-reader target: writes the input as `input.EXT` (TGA is known by its
// name), reads it with `read`, and traps unless the image holds the pixels its size says; a
// small one goes on into the mip chain both back ends sample (Texture::fromImage).
template <class Read>
int imageFileTarget(const char* name, const char* ext, Read read, const std::uint8_t* data, std::size_t size) {
    const std::filesystem::path path = scratchDir(name) / (std::string("input") + ext);
    writeFile(path, asText(data, size));
    try {
        phong::Image image = read(path.string());
        if (image.width <= 0 || image.height <= 0 ||
            image.pixels.size() != std::size_t(image.width) * std::size_t(image.height) * 4)
            __builtin_trap();
        if (image.width <= 256 && image.height <= 256) phong::Texture::fromImage(std::move(image), "input");
    } catch (const phong::Error&) {
        // A refused file is the right answer.
    }
    return 0;
}

} // namespace phong::fuzz
