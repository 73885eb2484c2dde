// PLY (ascii, binary little- and big-endian) and STL (ascii, binary): what each reads, that
// the encodings agree, and each kind of damage with its exact message (exit 3).
#include "scene/mesh_formats.hpp"
#include "scene/obj_test_files.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cstring>

namespace phong {
namespace {

using testing::errorMessage;

constexpr const char* kPlyHead = "ply\nformat %s 1.0\ncomment a unit quad\nelement vertex 4\n"
                                 "property float x\nproperty float y\nproperty float z\n"
                                 "property float nx\nproperty float ny\nproperty float nz\n"
                                 "property float s\nproperty float t\n"
                                 "element face 1\nproperty list uchar int vertex_indices\nend_header\n";
const float kQuad[4][8] = {
    {0, 0, 0, 0, 0, 2, 0, 0}, {1, 0, 0, 0, 0, 1, 1, 0}, {1, 1, 0, 0, 0, 1, 1, 1}, {0, 1, 0, 0, 0, 1, 0, 1}};

std::string header(const char* format) {
    char buffer[512];
    std::snprintf(buffer, sizeof buffer, kPlyHead, format);
    return buffer;
}

std::string asciiPly() {
    std::string text = header("ascii");
    for (const auto& v : kQuad) {
        for (float x : v) text += std::to_string(x) + " ";
        text += "\n";
    }
    return text + "4 0 1 2 3\n";
}

std::string binaryPly(bool bigEndian) {
    std::string text = header(bigEndian ? "binary_big_endian" : "binary_little_endian");
    auto put = [&](const void* p, std::size_t n) {
        std::string bytes(static_cast<const char*>(p), n);
        if (bigEndian != (std::endian::native == std::endian::big)) std::reverse(bytes.begin(), bytes.end());
        text += bytes;
    };
    for (const auto& v : kQuad)
        for (float x : v) put(&x, 4);
    text += char(4);
    for (std::int32_t i : {0, 1, 2, 3}) put(&i, 4);
    return text;
}

std::string write(const std::string& name, const std::string& text) {
    std::filesystem::path dir = testing::freshTempDir("ply-stl-" + name); // one folder per name
    testing::writeText(dir / name, text);
    return (dir / name).string();
}

TEST(LoadPly, AsciiQuadHasItsNormalsUvsAndTwoTriangles) {
    std::vector<Object> objects = loadPly(write("q.ply", asciiPly()));
    ASSERT_EQ(objects.size(), 1u);
    const Mesh& m = *objects[0].mesh;
    EXPECT_EQ(m.positions, (std::vector<glm::vec3>{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}}));
    EXPECT_EQ(m.indices, (std::vector<std::uint32_t>{0, 1, 2, 0, 2, 3}));
    EXPECT_EQ(m.normals[0], glm::vec3(0, 0, 1));                                // normalized
    EXPECT_EQ(m.uvs, (std::vector<glm::vec2>{{0, 1}, {1, 1}, {1, 0}, {0, 0}})); // (u, 1 − v)
}

TEST(LoadPly, BinaryEncodingsReadTheSameMesh) {
    const Mesh ascii = *loadPly(write("a.ply", asciiPly()))[0].mesh;
    for (bool big : {false, true}) {
        SCOPED_TRACE(big ? "big endian" : "little endian");
        const Mesh binary = *loadPly(write("b.ply", binaryPly(big)))[0].mesh;
        EXPECT_EQ(binary.positions, ascii.positions);
        EXPECT_EQ(binary.normals, ascii.normals);
        EXPECT_EQ(binary.uvs, ascii.uvs);
        EXPECT_EQ(binary.indices, ascii.indices);
    }
}

TEST(LoadPly, VertexColoursAreReadAndScaledByTheirTypesLargestValue) {
    std::string path =
        write("c.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                       "property float z\nproperty uchar red\nproperty ushort green\nproperty float blue\n"
                       "property uchar alpha\nelement face 1\nproperty list uchar uint vertex_index\nend_header\n"
                       "0 0 0 255 0 0 9\n1 0 0 0 65535 0 9\n0 1 0 51 0 0.5 9\n3 0 1 2\n");
    std::vector<std::string> warnings;
    LoadOptions options;
    options.onWarning = [&](const std::string& line) { warnings.push_back(line); };
    const Mesh mesh = *loadPly(path, options)[0].mesh; // a copy: the vector is a temporary
    EXPECT_TRUE(warnings.empty());
    EXPECT_EQ(mesh.colours, (std::vector<glm::vec3>{{1, 0, 0}, {0, 1, 0}, {0.2f, 0, 0.5f}})); // alpha ignored
}

TEST(LoadPly, AnIncompleteOrNegativeColourIsAWarningOrAnError) {
    std::string head = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                       "property float z\nproperty float red\nproperty float %s\n"
                       "element face 1\nproperty list uchar uint vertex_index\nend_header\n"
                       "0 0 0 1 1\n1 0 0 1 1\n0 1 0 -1 1\n3 0 1 2\n";
    char text[512];
    std::snprintf(text, sizeof text, head.c_str(), "green"); // no blue
    std::string path = write("c2.ply", text);
    std::vector<std::string> warnings;
    LoadOptions options;
    options.onWarning = [&](const std::string& line) { warnings.push_back(line); };
    EXPECT_FALSE(loadPly(path, options)[0].mesh->hasColours());
    EXPECT_EQ(warnings,
              (std::vector<std::string>{path + ": warning: vertex colours need red, green and blue: not drawn"}));
    options.strict = true;
    EXPECT_EQ(errorMessage([&] { loadPly(path, options); }, ExitCode::BadInput),
              path + ": vertex colours need red, green and blue: not drawn");
    std::string withBlue = text;
    withBlue.replace(withBlue.find("property float green"), 20, "property float green\nproperty float blue");
    withBlue.replace(withBlue.find("0 1 0 -1 1"), 10, "0 1 0 -1 1 1");
    withBlue.replace(withBlue.find("0 0 0 1 1\n"), 10, "0 0 0 1 1 1\n");
    withBlue.replace(withBlue.find("1 0 0 1 1\n"), 10, "1 0 0 1 1 1\n");
    path = write("c3.ply", withBlue);
    EXPECT_EQ(errorMessage([&] { loadPly(path); }, ExitCode::BadInput),
              path + ":15: a vertex colour in vertex 2 is below 0 or past float's range");
}

TEST(LoadPly, DamageIsAnErrorNamingWhere) {
    std::string text = asciiPly();
    struct Case {
        std::string text, what;
    };
    std::string badIndex = text.substr(0, text.size() - 10) + "4 0 1 2 7\n";
    std::string badValue = text;
    badValue.replace(badValue.find("1.000000 0.000000 0.000000"), 8, "1.0x0000");
    std::string binary = binaryPly(false);
    // ASCII integers beyond their type's range (the fuzzer's 2e31 reached a cast to an integer).
    std::string hugeIndex = text.substr(0, text.size() - 10) + "4 0 1 2 2e31\n";
    std::string hugeCount = text.substr(0, text.size() - 10) + "300 0 1 2\n";
    const Case cases[] = {
        {hugeIndex, ":20: bad value '2e31' in face 0"},
        {hugeCount, ":20: bad value '300' in face 0"},
        {"plx\n", ":1: not a PLY file (expected 'ply')"},
        {"ply\nelement vertex 1\nproperty float x\nend_header\n", ":2: the header has no 'format' line"},
        {"ply\nformat ascii 1.0\nelement vertex 1\nproperty half x\nend_header\n", ":4: unknown property type 'half'"},
        {"ply\nformat ascii 1.0\nelement vertex 1\n", ":3: the header has no end_header"},
        {badIndex, ":20: vertex index 7 in face 0 out of range (4 vertices)"},
        {badValue, ":17: bad value '1.0x0000' in vertex 1"},
        {binary.substr(0, binary.size() - 3), ": a list in face 0 is longer than the rest of the file"},
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(c.what);
        std::string path = write("bad.ply", c.text);
        EXPECT_EQ(errorMessage([&] { loadPly(path); }, ExitCode::BadInput), path + c.what);
    }
}

std::string binaryStl(const std::vector<float>& corners, std::uint32_t count) {
    std::string text(80, ' ');
    text.append(reinterpret_cast<const char*>(&count), 4);
    for (std::size_t t = 0; t * 9 < corners.size(); ++t) {
        text.append(12, '\0'); // a zero normal, as many exporters write
        text.append(reinterpret_cast<const char*>(&corners[t * 9]), 36);
        text.append(2, '\0');
    }
    return text;
}

TEST(LoadStl, AsciiAndBinaryGiveTheSameFlatTriangle) {
    std::string ascii = write("a.stl", "solid t\n facet normal 0 0 0\n  outer loop\n   vertex 0 0 0\n   vertex 1 0 0\n"
                                       "   vertex 0 1 0\n  endloop\n endfacet\nendsolid t\n");
    std::string binary = write("b.stl", binaryStl({0, 0, 0, 1, 0, 0, 0, 1, 0}, 1));
    for (const std::string& path : {ascii, binary}) {
        SCOPED_TRACE(path);
        const Mesh m = *loadStl(path)[0].mesh;
        EXPECT_EQ(m.positions, (std::vector<glm::vec3>{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}));
        EXPECT_EQ(m.normals, (std::vector<glm::vec3>(3, {0, 0, 1}))); // from the corners, not the stored zero
        EXPECT_EQ(m.indices, (std::vector<std::uint32_t>{0, 1, 2}));
    }
}

TEST(LoadStl, DamageIsAnErrorNamingWhere) {
    std::string shortBinary = binaryStl({0, 0, 0, 1, 0, 0, 0, 1, 0}, 2);
    std::string path = write("s.stl", shortBinary);
    EXPECT_EQ(errorMessage([&] { loadStl(path); }, ExitCode::BadInput),
              path + ": binary STL of 2 triangles needs 184 bytes, the file has 134");
    path = write("t.stl", "solid t\n facet normal 0 0 1\n  outer loop\n   vertex 0 0 0\n   vertex 1 0 0\n  endloop\n");
    EXPECT_EQ(errorMessage([&] { loadStl(path); }, ExitCode::BadInput),
              path + ":6: expected 'vertex X Y Z', got 'endloop'");
    path = write("u.stl", "solid t\n facet normal 0 0 1\n  outer loop\n   vertex 0 0 nan\n");
    EXPECT_EQ(errorMessage([&] { loadStl(path); }, ExitCode::BadInput), path + ":4: number 'nan' is not finite");
}

} // namespace
} // namespace phong
