// What other tools load and phong used to refuse (issue 13): each case loads with exactly the
// documented warning line, and with LoadOptions::strict fails with that text as the exit-3
// error `FILE:LINE: what`.

#include "image/png.hpp"
#include "scene/assets.hpp"
#include "scene/obj_test_files.hpp"

#include <gtest/gtest.h>

namespace phong {
namespace {

using testing::errorMessage;
using testing::writeFiles;

constexpr const char* kTriangle = "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\n";

struct Lenient {
    const char* name;
    testing::TextFiles files; // m.obj is loaded
    const char* file;         // the file the warning names
    int line;
    const char* what; // after "FILE:LINE: warning: "
    int times = 1;    // the count the warning line reports
};

const Lenient kCases[] = {
    {"missing mtllib",
     {{"m.obj", std::string("mtllib gone.mtl\n") + kTriangle + "f 1 2 3\n"}},
     "m.obj",
     1,
     "cannot open material library 'gone.mtl': No such file or directory; its materials are drawn "
     "with the default material"},
    {"usemtl None (Blender)",
     {{"m.obj", std::string(kTriangle) + "usemtl None\nf 1 2 3\n"}},
     "m.obj",
     7,
     "unknown material 'None' (in no mtllib); drawn with the default material"},
    {"missing texture",
     {{"m.obj", std::string("mtllib a.mtl\n") + kTriangle + "usemtl m\nf 1/1 2/2 3/3\n"},
      {"a.mtl", "newmtl m\nmap_Kd nope.png\n"}},
     "a.mtl",
     2,
     "map_Kd 'nope.png': no such file; drawn without it"},
    {"BOM in the OBJ",
     {{"m.obj", std::string("\xEF\xBB\xBF") + kTriangle + "f 1 2 3\n"}},
     "m.obj",
     1,
     "UTF-8 byte-order mark ignored"},
    {"BOM in the MTL",
     {{"m.obj", std::string("mtllib a.mtl\n") + kTriangle + "usemtl m\nf 1 2 3\n"},
      {"a.mtl", "\xEF\xBB\xBFnewmtl m\n"}},
     "a.mtl",
     1,
     "UTF-8 byte-order mark ignored"},
    {"free-form statements",
     {{"m.obj", std::string(kTriangle) + "vp 0.5\ncstype bspline\nvp 0.25\nf 1 2 3\n"}},
     "m.obj",
     7,
     "free-form statement 'vp' skipped (only polygons are drawn)",
     2},
    {"usemap",
     {{"m.obj", std::string(kTriangle) + "usemap off\nf 1 2 3\n"}},
     "m.obj",
     7,
     "free-form statement 'usemap' skipped (only polygons are drawn)"},
    {"trailing slash",
     {{"m.obj", std::string(kTriangle) + "f 1/1/ 2/2/ 3/3/\n"}},
     "m.obj",
     7,
     "face vertex '1/1/' read as v/vt (a trailing '/')",
     3},
};

TEST(LoadObjLenient, EachCaseLoadsWithOneWarningAndStrictRefusesIt) {
    for (const Lenient& c : kCases) {
        SCOPED_TRACE(c.name);
        std::filesystem::path dir = writeFiles("obj-lenient", c.files);
        std::string obj = (dir / "m.obj").string();
        std::vector<std::string> warnings;
        LoadOptions lenient;
        lenient.onWarning = [&](const std::string& line) { warnings.push_back(line); };
        std::vector<Object> objects = loadObj(obj, lenient);
        EXPECT_EQ(objects.size(), 1u);
        std::string where = (dir / c.file).string() + ":" + std::to_string(c.line) + ": ";
        std::string count = c.times > 1 ? " (" + std::to_string(c.times) + " times, first here)" : "";
        // The first kind is the one under test (free-form: `vp` before `cstype`).
        ASSERT_FALSE(warnings.empty());
        EXPECT_EQ(warnings[0], where + "warning: " + c.what + count);
        LoadOptions strict;
        strict.strict = true;
        EXPECT_EQ(errorMessage([&] { loadObj(obj, strict); }, ExitCode::BadInput), where + c.what);
    }
}

TEST(LoadObjLenient, FreeFormWarningsAreOnePerKeyword) {
    std::filesystem::path dir =
        writeFiles("obj-free-form", {{"m.obj", std::string(kTriangle) + "vp 0.5\ncstype bspline\nvp 0.25\nf 1 2 3\n"}});
    std::vector<std::string> warnings;
    LoadOptions options;
    options.onWarning = [&](const std::string& line) { warnings.push_back(line); };
    loadObj((dir / "m.obj").string(), options);
    std::string obj = (dir / "m.obj").string();
    EXPECT_EQ(warnings,
              (std::vector<std::string>{
                  obj + ":7: warning: free-form statement 'vp' skipped (only polygons are drawn) (2 times, first here)",
                  obj + ":8: warning: free-form statement 'cstype' skipped (only polygons are drawn)"}));
}

TEST(LoadObjLenient, UsemtlBeforeItsMtllibFindsTheMaterial) {
    std::filesystem::path dir =
        writeFiles("obj-usemtl-first", {{"m.obj", std::string("usemtl red\n") + kTriangle + "f 1 2 3\nmtllib a.mtl\n"},
                                        {"a.mtl", "newmtl red\nKd 1 0 0\n"}});
    LoadOptions strict;
    strict.strict = true; // nothing to warn about
    std::vector<Object> objects = loadObj((dir / "m.obj").string(), strict);
    ASSERT_EQ(objects.size(), 1u);
    EXPECT_EQ(objects[0].material.diffuse, glm::vec3(1.0f, 0.0f, 0.0f));
}

// Texture names as Windows exporters write them find the file that is there, with a warning
// saying which file was read.
TEST(LoadObjLenient, TextureNamesFromOtherMachinesFindTheFile) {
    struct Name {
        const char* written; // in map_Kd
        const char* onDisk;  // the file that exists
        const char* note;    // after "found as 'DIR/onDisk'"
    };
    const Name kNames[] = {
        {"tex\\brick.png", "tex/brick.png", ""},
        {"C:\\Users\\artist\\Desktop\\brick.png", "brick.png", ""},
        {"TEX/Brick.PNG", "tex/brick.png", " (letter case differs)"},
    };
    for (const Name& n : kNames) {
        SCOPED_TRACE(n.written);
        std::filesystem::path dir = writeFiles(
            "obj-texture-names", {{"m.obj", std::string("mtllib a.mtl\n") + kTriangle + "usemtl m\nf 1/1 2/2 3/3\n"},
                                  {"a.mtl", std::string("newmtl m\nmap_Kd ") + n.written + "\n"}});
        std::filesystem::create_directories((dir / n.onDisk).parent_path());
        Image red(1, 1);
        red.pixels = {255, 0, 0, 255};
        writePng(red, (dir / n.onDisk).string());
        std::vector<std::string> warnings;
        LoadOptions options;
        options.onWarning = [&](const std::string& line) { warnings.push_back(line); };
        std::vector<Object> objects = loadObj((dir / "m.obj").string(), options);
        ASSERT_NE(objects.at(0).material.diffuseMap, nullptr);
        EXPECT_EQ(objects[0].material.diffuseMap->levels[0].pixels[0], 255);
        std::string what =
            std::string("map_Kd '") + n.written + "': found as '" + (dir / n.onDisk).string() + "'" + n.note;
        EXPECT_EQ(warnings, (std::vector<std::string>{(dir / "a.mtl").string() + ":2: warning: " + what}));
        LoadOptions strict;
        strict.strict = true;
        EXPECT_EQ(errorMessage([&] { loadObj((dir / "m.obj").string(), strict); }, ExitCode::BadInput),
                  (dir / "a.mtl").string() + ":2: " + what);
    }
}

} // namespace
} // namespace phong
