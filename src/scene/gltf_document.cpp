// The glTF container (see gltf_document.hpp). The GLB layout (glTF 2.0 §4.4):
//
//   header   magic "glTF" | version 2 | total length          (3 × uint32, little-endian)
//   chunk    length | type "JSON" | JSON text, space-padded to 4 bytes
//   chunk    length | type "BIN\0" | buffer 0's bytes          (optional)
//
// Every length is checked against what is left of the file before it is used.

#include "scene/gltf_document.hpp"

#include "scene/obj_parse.hpp"

#include <bit>
#include <cstring>
#include <filesystem>

namespace phong::gltf {
namespace {

static_assert(std::endian::native == std::endian::little, "glTF data is little-endian; so must the host be");

constexpr std::uint32_t kGlbMagic = 0x46546C67; // "glTF"
constexpr std::uint32_t kChunkJson = 0x4E4F534A;
constexpr std::uint32_t kChunkBin = 0x004E4942;
constexpr std::size_t kHeaderBytes = 12, kChunkHeaderBytes = 8;

std::uint32_t u32(const Bytes& bytes, std::size_t at) {
    std::uint32_t value;
    std::memcpy(&value, bytes.data() + at, 4);
    return value;
}

} // namespace

GltfDocument::GltfDocument(const std::string& path, bool allowAnyPath) : path_(path) {
    folder_ = {std::filesystem::path(path).parent_path().string(), allowAnyPath};
    std::string text, reason;
    if (!obj::readWholeFile(path, text, reason)) throw error("cannot open: " + reason);
    Bytes bytes(text.begin(), text.end());
    bool looksBinary = bytes.size() >= 4 && u32(bytes, 0) == kGlbMagic;
    std::string extension = std::filesystem::path(path).extension().string();
    bool glbName = extension.size() == 4 && (extension == ".glb" || extension == ".GLB");
    if (glbName && !looksBinary) throw error("not a binary glTF file (bad magic: expected 'glTF')");
    if (looksBinary) readGlb(bytes);
    else json_ = json::parse(path_, text);
    checkAsset();
    buffers_.resize(count("buffers"));
}

void GltfDocument::readGlb(const Bytes& file) {
    if (file.size() < kHeaderBytes) throw error("truncated GLB: " + std::to_string(file.size()) + " bytes, header needs 12");
    std::uint32_t version = u32(file, 4), length = u32(file, 8);
    if (version != 2) throw error("GLB version " + std::to_string(version) + " is not supported (only 2)");
    if (length != file.size())
        throw error((length > file.size() ? "truncated GLB: header says " : "GLB header says ") + std::to_string(length) +
                    " bytes, file has " + std::to_string(file.size()));
    std::size_t at = kHeaderBytes;
    for (int chunk = 0; at < file.size(); ++chunk) {
        if (file.size() - at < kChunkHeaderBytes) throw error("truncated GLB: chunk " + std::to_string(chunk) + " header");
        std::uint32_t chunkLength = u32(file, at), type = u32(file, at + 4);
        at += kChunkHeaderBytes;
        if (chunkLength > file.size() - at)
            throw error("truncated GLB: chunk " + std::to_string(chunk) + " says " + std::to_string(chunkLength) +
                        " bytes, " + std::to_string(file.size() - at) + " are left");
        const char* data = reinterpret_cast<const char*>(file.data() + at);
        if (chunk == 0 && type != kChunkJson) throw error("GLB's first chunk is not JSON");
        if (chunk == 0) json_ = json::parse(path_, std::string_view(data, chunkLength));
        else if (type == kChunkBin && !bin_) bin_ = Bytes(file.begin() + std::ptrdiff_t(at), file.begin() + std::ptrdiff_t(at + chunkLength));
        // Other chunk types are for extensions; the spec says to skip them.
        at += chunkLength;
    }
    if (json_.is_null()) throw error("GLB has no JSON chunk");
}

void GltfDocument::checkAsset() const {
    json::Value top = root().expectObject();
    json::Value version = top.get("asset").get("version");
    if (version.string().rfind("2.", 0) != 0)
        throw version.error("glTF version '" + version.string() + "' is not supported (only 2.x)");
    if (std::optional<json::Value> min = top.get("asset").find("minVersion"); min && min->string() != "2.0")
        throw min->error("requires glTF " + min->string() + " (supported: 2.0)");
    std::optional<json::Value> required = top.find("extensionsRequired");
    for (std::size_t i = 0; required && i < required->size(); ++i) {
        std::string name = (*required)[i].string();
        bool known = false;
        for (const char* supported : kSupportedExtensions) known = known || name == supported;
        if (!known)
            throw (*required)[i].error("required extension '" + name +
                                        "' is not supported (supported: KHR_lights_punctual, "
                                        "KHR_materials_emissive_strength)");
    }
}

std::size_t GltfDocument::count(const char* name) const {
    std::optional<json::Value> list = root().find(name);
    return list ? list->size() : 0;
}

const Bytes& GltfDocument::buffer(std::size_t i) {
    if (buffers_.at(i)) return *buffers_[i];
    json::Value b = item("buffers", i);
    std::size_t length = b.get("byteLength").index();
    if (length == 0) throw b.get("byteLength").error("expected an integer ≥ 1");
    Bytes bytes;
    if (std::optional<json::Value> uri = b.find("uri")) {
        bytes = readAssetUri(folder_, uri->string(), path_, uri->pointer());
    } else {
        if (i != 0 || !bin_) throw b.error("has no uri, and only buffer 0 of a .glb may use the BIN chunk");
        bytes = *bin_;
    }
    // A GLB's BIN chunk may carry up to 3 bytes of padding past byteLength; less is damage.
    if (bytes.size() < length)
        throw b.error("byteLength is " + std::to_string(length) + " but the data has " + std::to_string(bytes.size()) +
                      " bytes");
    bytes.resize(length);
    buffers_[i] = std::move(bytes);
    return *buffers_[i];
}

} // namespace phong::gltf
