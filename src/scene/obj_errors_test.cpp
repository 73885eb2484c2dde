// Tests that every malformed OBJ line is an input error (exit 3) whose message is exactly
// `FILE:LINE: what is wrong`.

#include "scene/assets.hpp"
#include "scene/obj_test_files.hpp"

#include <gtest/gtest.h>

namespace phong {
namespace {

using testing::errorMessage;
using testing::writeFiles;

struct BadLine {
    const char* line; // written as line 5, after four good lines
    const char* what; // the message after "m.obj:5: "
};

// Three positions, one uv, one normal: the lines before the bad one.
constexpr const char* kHead = "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\n";

const BadLine kBadLines[] = {
    {"v 1 2", "'v' needs 3 or 4 numbers (6 with a vertex colour), got 2"},
    {"v 1 2 3 4 5", "'v' needs 3 or 4 numbers (6 with a vertex colour), got 5"},
    {"v 1 2 3x", "bad number '3x'"},
    {"v 1 , 3", "bad number ','"},
    {"v 0x10 0 0", "bad number '0x10'"},
    {"v 1 nan 3", "number 'nan' is not finite"},
    {"v 1 -inf 3", "number '-inf' is not finite"},
    {"v 1e999 0 0", "number '1e999' is not finite"},
    {"vt 1", "'vt' needs 2 or 3 numbers, got 1"},
    {"vt 1 2 3 4", "'vt' needs 2 or 3 numbers, got 4"},
    {"vn 1 0", "'vn' needs 3 numbers, got 2"},
    {"f 1 2", "'f' needs at least 3 vertices, got 2"},
    {"f 0 1 2", "index 0 in face vertex '0' (OBJ indices start at 1)"},
    {"f 1 2 4", "position index 4 out of range (3 defined so far)"},
    {"f -4 1 2", "position index -4 out of range (3 defined so far)"},
    {"f 1/2 2/1 3/1", "texture coordinate index 2 out of range (1 defined so far)"},
    {"f 1//1 2//1 3//1", "normal index 1 out of range (0 defined so far)"},
    {"f 1/2/3/4 2 3", "bad face vertex '1/2/3/4' (accepted: v, v/vt, v//vn, v/vt/vn)"},
    {"f 1// 2// 3//", "bad face vertex '1//' (accepted: v, v/vt, v//vn, v/vt/vn)"},
    {"f 1/ 2/ 3/", "bad face vertex '1/' (accepted: v, v/vt, v//vn, v/vt/vn)"},
    {"f /1 2 3", "bad face vertex '/1' (accepted: v, v/vt, v//vn, v/vt/vn)"},
    {"f 1x 2 3", "bad index '1x' in face vertex '1x'"},
    {"f 1.0 2 3", "bad index '1.0' in face vertex '1.0'"},
    {"f 1/1 2 3", "face mixes vertex forms 'v/vt' and 'v'"},
    {"usemtl", "'usemtl' needs a material name"},
    {"mtllib", "'mtllib' needs a file name"},
    {"frobnicate", "unsupported statement 'frobnicate'"},
};

TEST(LoadObjErrors, EveryMalformedLineNamesFileLineAndProblem) {
    std::filesystem::path dir = testing::freshTempDir("obj-errors");
    for (const BadLine& bad : kBadLines) {
        SCOPED_TRACE(bad.line);
        std::string path = (dir / "m.obj").string();
        testing::writeText(path, std::string(kHead) + bad.line + "\nf 1 2 3\n");
        EXPECT_EQ(errorMessage([&] { loadObj(path); }, ExitCode::BadInput), path + ":5: " + bad.what);
    }
}

// mtllib with several names first asks whether the whole rest of the line names a file; a
// name over 255 bytes made std::filesystem throw there (found by fuzz_obj). Strict: a missing
// library is the error it was before LoadOptions' leniency.
TEST(LoadObjErrors, MaterialLibraryNameTooLongForTheFileSystemIsAnInputError) {
    std::filesystem::path dir = testing::freshTempDir("obj-errors-long-name");
    std::string path = (dir / "m.obj").string();
    testing::writeText(path, std::string(kHead) + "mtllib a.mtl " + std::string(300, 'x') + "\nf 1 2 3\n");
    LoadOptions strict;
    strict.strict = true;
    EXPECT_EQ(errorMessage([&] { loadObj(path, strict); }, ExitCode::BadInput),
              path + ":5: cannot open material library 'a.mtl': No such file or directory; its materials are drawn "
                     "with the default material");
}

TEST(LoadObjErrors, LineNumbersCountPhysicalLinesAndNameAContinuedLinesFirst) {
    std::filesystem::path dir = writeFiles("obj-errors-lines", {{"m.obj", "# one\n\nv 0 0 \\\n 0 \\\n 1 2 3 4\n"}});
    std::string path = (dir / "m.obj").string();
    EXPECT_EQ(errorMessage([&] { loadObj(path); }, ExitCode::BadInput),
              path + ":3: 'v' needs 3 or 4 numbers (6 with a vertex colour), got 7");
}

TEST(LoadObjErrors, FileWithoutFacesIsAnError) {
    std::filesystem::path dir = writeFiles("obj-errors-empty", {{"m.obj", "# nothing\nv 0 0 0\n"}});
    std::string path = (dir / "m.obj").string();
    EXPECT_EQ(errorMessage([&] { loadObj(path); }, ExitCode::BadInput), path + ": contains no faces");
}

TEST(LoadObjErrors, MissingFileIsAnInputError) {
    std::string path = (testing::freshTempDir("obj-errors-missing") / "nope.obj").string();
    EXPECT_EQ(errorMessage([&] { loadObj(path); }, ExitCode::BadInput),
              path + ": cannot open: No such file or directory");
}

} // namespace
} // namespace phong
