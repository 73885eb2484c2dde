// The parallel OBJ reader (obj_chunks.hpp, obj_loader.cpp) gives what the sequential one
// gives, whatever the thread count and wherever the chunk boundaries fall: the same meshes
// bit for bit, the same warnings, and the same first error (in file order) with its line.
// The reference is one chunk holding a statement that is not plain (mtllib): it is read
// statement by statement, as before the parallel reader. Chunks of 1 byte make every line a
// chunk of its own.

#include "scene/assets.hpp"
#include "scene/obj_chunks.hpp"
#include "scene/obj_test_files.hpp"

#include <gtest/gtest.h>

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <random>

namespace phong {
namespace {

using testing::writeFiles;

constexpr std::size_t kWhole = std::size_t(1) << 30; // one chunk: the reference path
constexpr std::size_t kChunkSizes[] = {1, 7, 64, 512, kWhole};

// Every statement kind the reader knows, plain or not: v with 3, 4 and 6 numbers, vt with 2
// and 3, vn (one zero), faces of all four forms, negative indices, a quad, a pentagon,
// ignored statements, usemtl back and forth, a continued line, comments after statements,
// a trailing slash and a free-form statement (warnings), "+1" and an underflow.
const std::string kEveryKind = "\xEF\xBB\xBFmtllib m.mtl\n"
                               "# a comment\n\n"
                               "v 0 0 0\nv 1 0 0 1\nv 1 1 0 0.5 0.5 0.5\nv 0 1 0\nv 2 0.5 0\n"
                               "vt 0 0\nvt 1 0 0\nvt 1 1\nvt 0 1\n"
                               "vn 0 0 1\nvn 0 0 0\nvn +1 1e-50 0.25\n"
                               "g group\no object\ns 1\n"
                               "f 1 2 3\nf 1/1 2/2 3/3\nf 1//1 2//1 3//1\nf 1/1/1 2/2/1 3/3/3\n"
                               "usemtl red\n"
                               "f -5 -4 -3 -2\n"
                               "f 1 2 5 3 4\n" // a pentagon
                               "usemtl blue\n"
                               "f 1/1/2 2/2/2 4/4/2\n"
                               "v 3 3 \\\n 3\n"
                               "f 6 1 2 # after a statement\n"
                               "usemtl red\n"
                               "f 1/1/ 2/2/ 3/3/\n" // trailing slashes: a warning
                               "curv 0 1 1 2\n"     // free-form: a warning
                               "usemtl none\n"      // in no library: a warning at the end
                               "f 2//3 3//3 4//3\n";

const char* kMtl = "newmtl red\nKd 1 0 0\nnewmtl blue\nKd 0 0 1\n";

struct Load {
    std::vector<Object> objects;
    std::vector<std::string> warnings;
    std::string error;
};

Load load(const std::string& path, int threads, std::size_t chunkBytes) {
    Load out;
    LoadOptions options;
    options.threads = threads;
    options.onWarning = [&](const std::string& line) { out.warnings.push_back(line); };
    try {
        out.objects = obj::loadObjChunked(path, options, chunkBytes);
    } catch (const Error& e) {
        out.error = e.what();
    }
    return out;
}

template <class T> bool sameBits(const std::vector<T>& a, const std::vector<T>& b) {
    return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

void expectSame(const Load& a, const Load& b) {
    EXPECT_EQ(a.error, b.error);
    EXPECT_EQ(a.warnings, b.warnings);
    ASSERT_EQ(a.objects.size(), b.objects.size());
    for (std::size_t i = 0; i < a.objects.size(); ++i) {
        const Mesh &ma = *a.objects[i].mesh, &mb = *b.objects[i].mesh;
        EXPECT_EQ(ma.name, mb.name);
        EXPECT_TRUE(sameBits(ma.positions, mb.positions)) << ma.name;
        EXPECT_TRUE(sameBits(ma.normals, mb.normals)) << ma.name;
        EXPECT_TRUE(sameBits(ma.uvs, mb.uvs)) << ma.name;
        EXPECT_TRUE(sameBits(ma.colours, mb.colours)) << ma.name;
        EXPECT_EQ(ma.indices, mb.indices) << ma.name;
        EXPECT_EQ(a.objects[i].material.diffuse, b.objects[i].material.diffuse) << ma.name;
    }
}

TEST(ObjParallel, EveryStatementKindGivesTheSameMeshesForAnyThreadsAndChunks) {
    std::filesystem::path dir = writeFiles("obj-parallel-kinds", {{"m.obj", kEveryKind}, {"m.mtl", kMtl}});
    std::string path = (dir / "m.obj").string();
    Load reference = load(path, 1, kWhole);
    ASSERT_EQ(reference.error, "");
    ASSERT_EQ(reference.objects.size(), 4u); // default, red, blue, none
    EXPECT_EQ(reference.objects[1].mesh->triangleCount(), 2u + 3u + 1u);
    ASSERT_EQ(reference.warnings.size(), 4u); // BOM, trailing slash, free-form, unknown material
    EXPECT_EQ(reference.warnings[0], path + ":1: warning: UTF-8 byte-order mark ignored");
    // v 3 had a colour: every mesh has colours, white but for the vertices made from v 3.
    for (const Object& o : reference.objects) EXPECT_EQ(o.mesh->colours.size(), o.mesh->positions.size());
    for (int threads : {1, 2, 3})
        for (std::size_t chunk : kChunkSizes) {
            SCOPED_TRACE("threads " + std::to_string(threads) + ", chunks of " + std::to_string(chunk));
            expectSame(load(path, threads, chunk), reference);
        }
}

// A larger plain file (a grid, no mtllib) in many chunks: the plain path on every chunk but
// the first, against the same file with a comment-free mtllib line… read whole.
TEST(ObjParallel, PlainChunksGiveWhatTheStatementReaderGives) {
    std::string grid;
    const int n = 24;
    for (int i = 0; i <= n; ++i)
        for (int j = 0; j <= n; ++j) grid += "v " + std::to_string(i * 0.37) + " " + std::to_string(j / 3.0) + " 0\n";
    for (int i = 0; i <= n; ++i)
        grid += "vt " + std::to_string(i / 7.0) + " 0.125\nvn 0 0." + std::to_string(i) + " 1\n";
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
            int a = i * (n + 1) + j + 1, b = a + 1, c = a + n + 1, t = i % (n + 1) + 1;
            grid += "f " + std::to_string(a) + "/" + std::to_string(t) + "/" + std::to_string(t) + " " +
                    std::to_string(b) + "/1/1 " + std::to_string(c) + "/-1/-2\n";
            grid += "f " + std::to_string(b) + " " + std::to_string(c + 1) + " " + std::to_string(c) + "\n";
        }
    std::filesystem::path dir =
        writeFiles("obj-parallel-plain", {{"plain.obj", grid}, {"ref.obj", "mtllib x.mtl\n" + grid}});
    Load reference = load((dir / "ref.obj").string(), 1, kWhole);
    ASSERT_EQ(reference.error, "");
    reference.warnings.clear(); // the missing x.mtl
    for (auto& o : reference.objects) std::const_pointer_cast<Mesh>(o.mesh)->name = "plain";
    for (int threads : {1, 2, 3})
        for (std::size_t chunk : {std::size_t(1), std::size_t(100), std::size_t(4096), obj::kChunkBytes}) {
            SCOPED_TRACE("threads " + std::to_string(threads) + ", chunks of " + std::to_string(chunk));
            expectSame(load((dir / "plain.obj").string(), threads, chunk), reference);
        }
}

// A vertex colour in the middle of a plain file: chunks before it are plain (no colour yet),
// chunks after it plain again (white), the coloured v's chunk is read statement by statement.
TEST(ObjParallel, AColouredVertexAmongPlainChunksColoursOnlyItsVertices) {
    std::string text;
    for (int i = 0; i < 60; ++i) {
        text += "v " + std::to_string(i) + " 0 0" + (i == 31 ? " 0.25 0.5 1\n" : "\n");
        text += "v " + std::to_string(i) + " 1 0\n";
    }
    for (int i = 0; i + 1 < 60; ++i)
        text +=
            "f " + std::to_string(2 * i + 1) + " " + std::to_string(2 * i + 3) + " " + std::to_string(2 * i + 2) + "\n";
    std::filesystem::path dir = writeFiles("obj-parallel-colour", {{"c.obj", text}});
    std::string path = (dir / "c.obj").string();
    Load reference = load(path, 1, kWhole);
    ASSERT_EQ(reference.error, "");
    const Mesh& mesh = *reference.objects.at(0).mesh;
    ASSERT_EQ(mesh.colours.size(), mesh.positions.size());
    int coloured = 0;
    for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
        bool isIt = mesh.positions[i] == glm::vec3(31, 0, 0);
        EXPECT_EQ(mesh.colours[i], isIt ? glm::vec3(0.25f, 0.5f, 1.0f) : glm::vec3(1.0f)) << i;
        coloured += isIt;
    }
    EXPECT_EQ(coloured, 1);
    for (int threads : {1, 2, 3})
        for (std::size_t chunk : {std::size_t(1), std::size_t(64), std::size_t(300)}) {
            SCOPED_TRACE("threads " + std::to_string(threads) + ", chunks of " + std::to_string(chunk));
            expectSame(load(path, threads, chunk), reference);
        }
}

// Chunk boundaries are sought in a few KB read around them; lines longer than that (a long
// comment, a long continued `g`, a long material name) make the search fall back to the whole
// text, and must split the file where the in-window search would.
TEST(ObjParallel, LinesLongerThanTheBoundaryWindowSplitTheSame) {
    std::string text = "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nf 1 2 3\n";
    text += "# " + std::string(9000, 'c') + "\n";
    text += "g " + std::string(5000, 'g') + " \\\n " + std::string(5000, 'h') + "\n";
    text += "usemtl " + std::string(6000, 'm') + "\n";
    for (int i = 0; i < 300; ++i) text += "v " + std::to_string(i) + " 1 0\nf 1 2 -1\n";
    text += "usemtl short\nf 1/1 2/1 3/1\n";
    std::filesystem::path dir = writeFiles("obj-parallel-long", {{"l.obj", text}});
    std::string path = (dir / "l.obj").string();
    Load reference = load(path, 1, kWhole);
    ASSERT_EQ(reference.error, "");
    ASSERT_EQ(reference.objects.size(), 3u);
    EXPECT_EQ(reference.objects[1].mesh->triangleCount(), 300u);
    EXPECT_EQ(reference.warnings.size(), 1u); // materials in no library (one warning of that kind)
    for (int threads : {1, 2})
        for (std::size_t chunk : {std::size_t(1), std::size_t(64), std::size_t(4000), std::size_t(4097),
                                  std::size_t(9000), std::size_t(15000)}) {
            SCOPED_TRACE("threads " + std::to_string(threads) + ", chunks of " + std::to_string(chunk));
            expectSame(load(path, threads, chunk), reference);
        }
}

// Two errors far apart: the first in file order is the one reported, with its line, whichever
// chunk or thread meets it first; also errors that only the counts of earlier chunks reveal
// (an index to a v defined later).
TEST(ObjParallel, TheFirstErrorInFileOrderIsReportedForAnyThreadsAndChunks) {
    std::string head = "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nf 1 2 3\n";
    std::string filler;
    for (int i = 0; i < 40; ++i) filler += "v 0.5 0.5 0\nf 1 2 3\n";
    const std::pair<const char*, const char*> kCases[] = {
        {"f 1 2 60", "position index 60 out of range (3 defined so far)"},
        {"f -4 1 2", "position index -4 out of range (3 defined so far)"},
        // The largest indices the chunk parser reads (9 digits, 32-bit raw indices).
        {"f 1 2 999999999", "position index 999999999 out of range (3 defined so far)"},
        {"f 1/1 2/-999999999 3/1", "texture coordinate index -999999999 out of range (1 defined so far)"},
        {"v 1 2 3x", "bad number '3x'"},
        {"f 1/2 2/1 3/1", "texture coordinate index 2 out of range (1 defined so far)"},
        {"f 1/1 2 3", "face mixes vertex forms 'v/vt' and 'v'"},
        {"vn 1 0", "'vn' needs 3 numbers, got 2"},
        {"usemtl", "'usemtl' needs a material name"},
        {"frobnicate", "unsupported statement 'frobnicate'"},
    };
    std::filesystem::path dir = testing::freshTempDir("obj-parallel-errors");
    std::string path = (dir / "m.obj").string();
    for (const auto& [bad, what] : kCases) {
        SCOPED_TRACE(bad);
        // The bad line at line 6; a second error near the end must never win.
        testing::writeText(path, head + bad + "\n" + filler + "v 1 2\n" + filler);
        for (int threads : {1, 2, 3})
            for (std::size_t chunk : kChunkSizes) {
                SCOPED_TRACE("threads " + std::to_string(threads) + ", chunks of " + std::to_string(chunk));
                EXPECT_EQ(load(path, threads, chunk).error, path + ":6: " + what);
            }
    }
    // Only the later error: its line, 6 + 80 + 1.
    testing::writeText(path, head + "g x\n" + filler + "v 1 2\n" + filler);
    for (int threads : {1, 3})
        for (std::size_t chunk : kChunkSizes)
            EXPECT_EQ(load(path, threads, chunk).error,
                      path + ":87: 'v' needs 3 or 4 numbers (6 with a vertex colour), got 2");
}

// The chunk parser's own fast decimals are bit for bit std::from_chars (the reference path's).
TEST(ObjParallel, NumbersAreExactlyWhatFromCharsReads) {
    std::mt19937 random(13);
    std::uniform_real_distribution<double> value(-3.0, 3.0);
    std::vector<std::string> tokens = {"0",         "-0",         "-0.000000", "16777216", "16777217", "0.1",
                                       "123456789", "1.00000001", "99999.9",   "3e2",      "-7.5E-3",  "0.333333343"};
    char text[64];
    for (int i = 0; i < 3000; ++i) {
        double x = value(random) * std::pow(10.0, int(random() % 9) - 4);
        const char* formats[] = {"%.6f", "%.9f", "%.3f", "%.8g", "%g", "%.0f"};
        std::snprintf(text, sizeof text, formats[i % 6], x);
        tokens.push_back(text);
    }
    std::size_t count = tokens.size() / 3;
    std::string file;
    for (std::size_t i = 0; i < count; ++i)
        file += "v " + tokens[3 * i] + " " + tokens[3 * i + 1] + " " + tokens[3 * i + 2] + "\n";
    for (std::size_t i = 1; i <= count; ++i) // a face per v, so that each reaches the mesh
        file += "f " + std::to_string(i) + " " + std::to_string(i) + " " + std::to_string(i) + "\n";
    std::filesystem::path dir = writeFiles("obj-parallel-numbers", {{"n.obj", file}});
    Load got = load((dir / "n.obj").string(), 2, 256);
    ASSERT_EQ(got.error, "");
    const Mesh& all = *got.objects[0].mesh;
    ASSERT_EQ(all.positions.size(), count);
    for (std::size_t i = 0; i < count * 3; ++i) {
        float expected = 0.0f;
        const std::string& t = tokens[i];
        std::from_chars(t.data(), t.data() + t.size(), expected);
        float actual = all.positions[i / 3][int(i % 3)];
        EXPECT_EQ(std::memcmp(&expected, &actual, sizeof(float)), 0) << t;
    }
}

} // namespace
} // namespace phong
