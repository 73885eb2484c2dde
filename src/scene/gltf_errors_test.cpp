// Tests of loadGltf on malformed and hostile files: each gives its exact message, exit 3.

#include "image/png.hpp"
#include "scene/assets.hpp"
#include "scene/gltf_test_files.hpp"
#include "support/run_phong.hpp"

#include <gtest/gtest.h>

namespace phong {
namespace {

using testing::Container;
using testing::errorMessage;
using testing::GltfBuilder;
using testing::triangleGltf;

// Writes `b` into a fresh folder and returns loadGltf's message (and path, for expectations).
struct Failure {
    std::string path, message;
};

Failure fail(const GltfBuilder& b, const std::string& folder, Container c = Container::DataUri, LoadOptions o = {}) {
    std::filesystem::path dir = testing::freshTempDir(folder);
    std::string path = b.write(dir, c == Container::Glb ? "a.glb" : "a.gltf", c);
    return {path, errorMessage([&] { loadGltf(path, o); }, ExitCode::BadInput)};
}

TEST(LoadGltfErrors, MissingFile) {
    EXPECT_EQ(errorMessage([] { loadGltf("no/such/file.gltf"); }, ExitCode::BadInput),
              "no/such/file.gltf: cannot open: No such file or directory");
}

TEST(LoadGltfErrors, TruncatedGlbAndBadMagicAndBadChunks) {
    std::filesystem::path dir = testing::freshTempDir("gltf-glb-errors");
    std::string path = triangleGltf().write(dir, "a.glb", Container::Glb);
    Bytes whole = testing::readBytes(path);
    auto message = [&](Bytes bytes) {
        testing::writeBytes(path, bytes);
        return errorMessage([&] { loadGltf(path); }, ExitCode::BadInput);
    };
    EXPECT_EQ(message(Bytes(whole.begin(), whole.begin() + 8)), path + ": truncated GLB: 8 bytes, header needs 12");
    EXPECT_EQ(message(Bytes(whole.begin(), whole.end() - 4)),
              path + ": truncated GLB: header says " + std::to_string(whole.size()) + " bytes, file has " +
                  std::to_string(whole.size() - 4));
    Bytes badMagic = whole;
    badMagic[0] = 'x';
    EXPECT_EQ(message(badMagic), path + ": not a binary glTF file (bad magic: expected 'glTF')");
    Bytes version1 = whole;
    version1[4] = 1;
    EXPECT_EQ(message(version1), path + ": GLB version 1 is not supported (only 2)");
    Bytes longChunk = whole;
    longChunk[12 + 3] = 0x7f; // the JSON chunk claims ~2 GB
    EXPECT_EQ(message(longChunk).substr(0, path.size() + 34), path + ": truncated GLB: chunk 0 says 2130");
}

TEST(LoadGltfErrors, InvalidJsonNamesItsLine) {
    std::filesystem::path dir = testing::freshTempDir("gltf-bad-json");
    testing::writeText(dir / "a.gltf", "{\n  \"asset\": {\"version\": \"2.0\"},\n  oops\n}");
    std::string path = (dir / "a.gltf").string();
    EXPECT_EQ(errorMessage([&] { loadGltf(path); }, ExitCode::BadInput),
              path + ":3: invalid JSON: syntax error while parsing object key - invalid literal; last read: "
                     "'\"2.0\"},<U+000A>  o'; expected string literal");
}

TEST(LoadGltfErrors, AccessorPastItsBufferView) {
    GltfBuilder b = triangleGltf();
    b.json["accessors"][0]["count"] = 4; // 4 × 12 bytes from a 36-byte view
    Failure f = fail(b, "gltf-accessor-past-view");
    EXPECT_EQ(f.message, f.path + ": /accessors/0: reads 48 bytes, past the end of its bufferView (36 bytes)");
    b = triangleGltf();
    b.json["accessors"][0]["byteOffset"] = 4;
    f = fail(b, "gltf-accessor-offset");
    EXPECT_EQ(f.message, f.path + ": /accessors/0: reads 40 bytes, past the end of its bufferView (36 bytes)");
    b = triangleGltf();
    b.json["accessors"][0]["count"] = 100000000; // far more than the file holds
    f = fail(b, "gltf-accessor-huge");
    EXPECT_EQ(f.message, f.path + ": /accessors/0: reads 1200000000 bytes, past the end of its bufferView (36 bytes)");
}

TEST(LoadGltfErrors, BufferViewPastItsBuffer) {
    GltfBuilder b = triangleGltf();
    b.json["bufferViews"][1]["byteOffset"] = 100;
    Failure f = fail(b, "gltf-view-past-buffer", Container::ExternalBin);
    EXPECT_EQ(f.message, f.path + ": /bufferViews/1: byteOffset 100 + byteLength 36 is past the end of buffer 0 "
                                  "(104 bytes)");
}

TEST(LoadGltfErrors, MisalignedAndTooSmallStridesAndZeroCounts) {
    GltfBuilder b = triangleGltf();
    b.json["accessors"][0]["byteOffset"] = 2;
    Failure f = fail(b, "gltf-misaligned");
    EXPECT_EQ(f.message, f.path + ": /accessors/0: byteOffset is not aligned to its 4-byte components");
    b = triangleGltf();
    b.json["bufferViews"][0]["byteStride"] = 8;
    f = fail(b, "gltf-stride");
    EXPECT_EQ(f.message, f.path + ": /accessors/0: byteStride 8 is smaller than an element (12 bytes)");
    b = triangleGltf();
    b.json["accessors"][0]["count"] = 0;
    f = fail(b, "gltf-count0");
    EXPECT_EQ(f.message, f.path + ": /accessors/0/count: expected an integer ≥ 1");
    b = triangleGltf();
    b.json["meshes"][0]["primitives"][0]["attributes"]["POSITION"] = 9;
    f = fail(b, "gltf-accessor-index");
    EXPECT_EQ(f.message, f.path + ": /meshes/0/primitives/0/attributes/POSITION: index 9 out of range (4 accessors)");
    b = triangleGltf();
    b.json["accessors"][0]["componentType"] = 5123;
    f = fail(b, "gltf-component");
    EXPECT_EQ(f.message, f.path + ": /accessors/0/componentType: componentType 5123 is not allowed here");
}

TEST(LoadGltfErrors, IndexPastTheVertexCount) {
    GltfBuilder b = triangleGltf();
    b.json["accessors"][3]["count"] = 4; // the padding index 0 is fine; make it 3
    std::vector<std::uint16_t> indices{0, 1, 2, 3, 1, 2};
    b.json["accessors"][3]["bufferView"] = b.view(indices.data(), 12);
    b.json["accessors"][3]["count"] = 6;
    Failure f = fail(b, "gltf-index-past");
    EXPECT_EQ(f.message, f.path + ": /meshes/0/primitives/0/indices: index 3 (element 3) is past the vertex count 3");
}

TEST(LoadGltfErrors, UnsupportedRequiredExtension) {
    GltfBuilder b = triangleGltf();
    b.json["extensionsRequired"] = {"KHR_lights_punctual", "KHR_draco_mesh_compression"};
    Failure f = fail(b, "gltf-extension");
    EXPECT_EQ(f.message, f.path + ": /extensionsRequired/1: required extension 'KHR_draco_mesh_compression' is not "
                                  "supported (supported: KHR_lights_punctual, KHR_materials_emissive_strength)");
}

TEST(LoadGltfErrors, VersionAndNoTriangles) {
    GltfBuilder b = triangleGltf();
    b.json["asset"]["version"] = "1.0";
    Failure f = fail(b, "gltf-version");
    EXPECT_EQ(f.message, f.path + ": /asset/version: glTF version '1.0' is not supported (only 2.x)");
    b = triangleGltf();
    b.json["nodes"] = nlohmann::json::array();
    f = fail(b, "gltf-empty");
    EXPECT_EQ(f.message, f.path + ": contains no triangles to draw");
}

TEST(LoadGltfErrors, TextureTooLarge) {
    std::filesystem::path dir = testing::freshTempDir("gltf-texture-large");
    writePng(Image(16385, 1), (dir / "wide.png").string());
    GltfBuilder b = triangleGltf();
    b.json["images"] = {{{"uri", "wide.png"}}};
    b.json["textures"] = {{{"source", 0}}};
    b.json["materials"] = {{{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}}}}};
    b.json["meshes"][0]["primitives"][0]["material"] = 0;
    std::string path = b.write(dir, "a.gltf", Container::DataUri);
    EXPECT_EQ(errorMessage([&] { loadGltf(path); }, ExitCode::BadInput),
              path + ": /images/0/uri: " + (dir / "wide.png").string() +
                  ": image is 16385x1 pixels, over the limit of 16384 per side and 67108864 in all");
    // The same image embedded in the .glb: the message names the glTF, not a temporary file.
    Bytes png = testing::readBytes(dir / "wide.png");
    b.json["images"] = {{{"bufferView", b.view(png.data(), png.size())}, {"mimeType", "image/png"}}};
    path = b.write(dir, "a.glb", Container::Glb);
    EXPECT_EQ(errorMessage([&] { loadGltf(path); }, ExitCode::BadInput),
              path + ": /images/0: image is 16385x1 pixels, over the limit of 16384 per side and 67108864 in all");
}

TEST(LoadGltfErrors, PathsMustStayInsideTheAssetsFolder) {
    std::filesystem::path dir = testing::freshTempDir("gltf-sandbox");
    std::filesystem::create_directories(dir / "asset");
    GltfBuilder b = triangleGltf();
    std::string path = b.write(dir / "asset", "a.gltf", Container::ExternalBin);
    std::filesystem::rename(dir / "asset" / "a.gltf.bin", dir / "outside.bin");
    auto setUri = [&](const std::string& uri) {
        nlohmann::json doc = nlohmann::json::parse(testing::readFile(path));
        doc["buffers"][0]["uri"] = uri;
        testing::writeText(path, doc.dump());
    };
    auto withUri = [&](const std::string& uri) {
        setUri(uri);
        return errorMessage([&] { loadGltf(path); }, ExitCode::BadInput);
    };
    EXPECT_EQ(withUri("../outside.bin"),
              path + ": /buffers/0/uri: '../outside.bin' is outside the asset's folder (--allow-any-path permits it)");
    EXPECT_EQ(withUri("sub/%2E%2E/../outside.bin"), path + ": /buffers/0/uri: 'sub/%2E%2E/../outside.bin' is outside "
                                                           "the asset's folder (--allow-any-path permits it)");
    std::string absolute = (dir / "outside.bin").string();
    EXPECT_EQ(withUri(absolute), path + ": /buffers/0/uri: '" + absolute +
                                     "' is an absolute path (only paths inside the asset's folder are read; "
                                     "--allow-any-path permits it)");
    EXPECT_EQ(withUri("file:///etc/passwd"),
              path + ": /buffers/0/uri: 'file:///etc/passwd': only data: URIs and relative paths are supported");
    std::filesystem::create_symlink(dir / "outside.bin", dir / "asset" / "link.bin");
    EXPECT_EQ(withUri("link.bin"),
              path + ": /buffers/0/uri: 'link.bin' is outside the asset's folder (--allow-any-path permits it)");
    // With the option, the same files load.
    setUri("../outside.bin");
    EXPECT_EQ(loadGltf(path, {true}).objects.size(), 1u);
    setUri("link.bin");
    EXPECT_EQ(loadGltf(path, {true}).objects.size(), 1u);
}

TEST(LoadGltfErrors, BadDataUris) {
    GltfBuilder b = triangleGltf();
    std::filesystem::path dir = testing::freshTempDir("gltf-data-uri");
    std::string path = b.write(dir, "a.gltf", Container::DataUri);
    nlohmann::json doc = nlohmann::json::parse(testing::readFile(path));
    doc["buffers"][0]["uri"] = "data:application/octet-stream;base64,AAA*";
    testing::writeText(path, doc.dump());
    EXPECT_EQ(errorMessage([&] { loadGltf(path); }, ExitCode::BadInput),
              path + ": /buffers/0/uri: data: URI has invalid base64");
    doc["buffers"][0]["uri"] = "data:application/octet-stream;base64,AAAA";
    testing::writeText(path, doc.dump());
    EXPECT_EQ(errorMessage([&] { loadGltf(path); }, ExitCode::BadInput),
              path + ": /buffers/0: byteLength is 104 but the data has 3 bytes");
}

} // namespace
} // namespace phong
