// Test support for the glTF tests: builds small glTF documents in memory (JSON + one binary
// buffer) and writes them as .gltf with a data: URI, .gltf + external .bin, or .glb.
#pragma once

#include "scene/asset_files.hpp"
#include "scene/obj_test_files.hpp"

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

#include <cstring>
#include <string>
#include <vector>

namespace phong::testing {

enum class Container { DataUri, ExternalBin, Glb };

struct GltfBuilder {
    nlohmann::json json = {{"asset", {{"version", "2.0"}}}};
    Bytes bin;

    // Appends `bytes` (4-byte aligned) as a new bufferView; returns its index.
    std::size_t view(const void* data, std::size_t size, std::size_t stride = 0) {
        while (bin.size() % 4 != 0) bin.push_back(0);
        nlohmann::json v = {{"buffer", 0}, {"byteOffset", bin.size()}, {"byteLength", size}};
        if (stride) v["byteStride"] = stride;
        const auto* p = static_cast<const std::uint8_t*>(data);
        bin.insert(bin.end(), p, p + size);
        json["bufferViews"].push_back(v);
        return json["bufferViews"].size() - 1;
    }
    std::size_t accessor(std::size_t viewIndex, int componentType, std::size_t count, const char* type,
                         bool normalized = false) {
        nlohmann::json a = {{"bufferView", viewIndex}, {"componentType", componentType}, {"count", count}, {"type", type}};
        if (normalized) a["normalized"] = true;
        json["accessors"].push_back(a);
        return json["accessors"].size() - 1;
    }
    template <class T> std::size_t data(const std::vector<T>& values, int componentType, const char* type,
                                        bool normalized = false) {
        std::size_t components = std::string(type) == "SCALAR" ? 1 : std::size_t(type[3] - '0');
        std::size_t v = view(values.data(), values.size() * sizeof(T));
        return accessor(v, componentType, values.size() * sizeof(T) / (components * componentSize(componentType)),
                        type, normalized);
    }
    static std::size_t componentSize(int t) { return t == 5120 || t == 5121 ? 1 : t == 5122 || t == 5123 ? 2 : 4; }

    // A mesh of one primitive; returns the mesh index. `attributes` maps names to accessors.
    std::size_t mesh(const nlohmann::json& primitive) {
        json["meshes"].push_back({{"primitives", {primitive}}});
        return json["meshes"].size() - 1;
    }
    std::size_t node(const nlohmann::json& n) {
        json["nodes"].push_back(n);
        return json["nodes"].size() - 1;
    }
    // One scene holding `roots`.
    void scene(const std::vector<std::size_t>& roots) {
        json["scenes"] = {{{"nodes", roots}}};
        json["scene"] = 0;
    }

    // Writes DIR/NAME (+ NAME.bin for ExternalBin); returns the glTF's path.
    std::string write(const std::filesystem::path& dir, const std::string& name, Container container) const {
        nlohmann::json doc = json;
        if (!bin.empty()) doc["buffers"] = {{{"byteLength", bin.size()}}};
        std::filesystem::path path = dir / name;
        if (container == Container::Glb) {
            std::string text = doc.dump();
            while (text.size() % 4 != 0) text += ' ';
            Bytes padded = bin;
            while (padded.size() % 4 != 0) padded.push_back(0);
            Bytes out;
            auto u32 = [&](std::uint32_t x) {
                for (int i = 0; i < 4; ++i) out.push_back(std::uint8_t(x >> (8 * i)));
            };
            std::size_t total = 12 + 8 + text.size() + (padded.empty() ? 0 : 8 + padded.size());
            u32(0x46546C67), u32(2), u32(std::uint32_t(total));
            u32(std::uint32_t(text.size())), u32(0x4E4F534A);
            out.insert(out.end(), text.begin(), text.end());
            if (!padded.empty()) {
                u32(std::uint32_t(padded.size())), u32(0x004E4942);
                out.insert(out.end(), padded.begin(), padded.end());
            }
            writeBytes(path, out);
            return path.string();
        }
        if (!bin.empty() && container == Container::DataUri)
            doc["buffers"][0]["uri"] = "data:application/octet-stream;base64," + base64(bin);
        if (!bin.empty() && container == Container::ExternalBin) {
            doc["buffers"][0]["uri"] = name + ".bin";
            writeBytes(dir / (name + ".bin"), bin);
        }
        writeText(path, doc.dump(2));
        return path.string();
    }

    static std::string base64(const Bytes& bytes) {
        static const char* abc = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
        std::string out;
        for (std::size_t i = 0; i < bytes.size(); i += 3) {
            unsigned n = unsigned(bytes[i]) << 16;
            if (i + 1 < bytes.size()) n |= unsigned(bytes[i + 1]) << 8;
            if (i + 2 < bytes.size()) n |= bytes[i + 2];
            out += abc[(n >> 18) & 63];
            out += abc[(n >> 12) & 63];
            out += i + 1 < bytes.size() ? abc[(n >> 6) & 63] : '=';
            out += i + 2 < bytes.size() ? abc[n & 63] : '=';
        }
        return out;
    }
};

// A unit right triangle in z = 0 facing +z, indexed (uint16), with normals and uvs; one node.
inline GltfBuilder triangleGltf() {
    GltfBuilder b;
    std::vector<float> positions{0, 0, 0, 1, 0, 0, 0, 1, 0};
    std::vector<float> normals{0, 0, 1, 0, 0, 1, 0, 0, 1};
    std::vector<float> uvs{0, 0, 1, 0, 0, 1};
    std::vector<std::uint16_t> indices{0, 1, 2, 0}; // the last is padding: count 3
    std::size_t p = b.data(positions, 5126, "VEC3");
    std::size_t n = b.data(normals, 5126, "VEC3");
    std::size_t t = b.data(uvs, 5126, "VEC2");
    std::size_t i = b.data(indices, 5123, "SCALAR");
    b.json["accessors"][i]["count"] = 3;
    b.mesh({{"attributes", {{"POSITION", p}, {"NORMAL", n}, {"TEXCOORD_0", t}}}, {"indices", i}});
    b.node({{"mesh", 0}});
    return b;
}

} // namespace phong::testing
