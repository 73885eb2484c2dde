// Tests of the MTL side of loadObj: values mapped to the chapter's names, map_Kd read
// relative to the .mtl's folder and shared, ignored statements, and exact error messages.

#include "image/png.hpp"
#include "scene/assets.hpp"
#include "scene/obj_test_files.hpp"

#include <gtest/gtest.h>

namespace phong {
namespace {

using testing::errorMessage;
using testing::writeFiles;

// An OBJ using material `name` of library `mtl` (relative to the OBJ).
std::string objUsing(const std::string& mtl, const std::string& name) {
    return "mtllib " + mtl + "\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl " + name + "\nf 1 2 3\n";
}

Material loadMaterial(const std::string& folder, const std::string& mtlText, const std::string& name = "m") {
    std::filesystem::path dir = writeFiles(folder, {{"a.obj", objUsing("a.mtl", name)}, {"a.mtl", mtlText}});
    std::vector<Object> objects = loadObj((dir / "a.obj").string());
    EXPECT_EQ(objects.size(), 1u);
    return objects.at(0).material;
}

TEST(LoadMtl, ValuesMapToTheChaptersMaterialTerms) {
    Material m = loadMaterial("mtl-values", "newmtl m\nKa 0.1 0.2 0.3\nKd 0.4 0.5 0.6\nKs 0.7\nKe 0 0.05 1\nNs 32\n");
    EXPECT_EQ(m.ambient, glm::vec3(0.1f, 0.2f, 0.3f));   // ma
    EXPECT_EQ(m.diffuse, glm::vec3(0.4f, 0.5f, 0.6f));   // md factor
    EXPECT_EQ(m.specular, glm::vec3(0.7f));              // ms: one number is grey
    EXPECT_EQ(m.emissive, glm::vec3(0.0f, 0.05f, 1.0f)); // me
    EXPECT_EQ(m.shininess, 32.0f);                       // sh
    EXPECT_EQ(m.diffuseMap, nullptr);
}

TEST(LoadMtl, MissingStatementsKeepPhongsDefaultsAndNs0BecomesOne) {
    Material m = loadMaterial("mtl-defaults", "newmtl m\nNs 0\n");
    Material defaults;
    EXPECT_EQ(m.ambient, defaults.ambient);
    EXPECT_EQ(m.diffuse, defaults.diffuse);
    EXPECT_EQ(m.specular, defaults.specular);
    EXPECT_EQ(m.emissive, defaults.emissive);
    EXPECT_EQ(m.shininess, 1.0f);
}

TEST(LoadMtl, StatementsTheModelHasNoTermForAreIgnored) {
    Material m = loadMaterial("mtl-ignored", "illum 2\nnewmtl m\nKd 0.5 0.5 0.5\nillum 2\nNi 1.45\n"
                                             "Tf 1 1 1\nmap_Ka a.png\nmap_Bump -bm 1 n.png\nbump n.png\n"
                                             "map_d a.png\nPr 0.5\nPm 1\n");
    EXPECT_EQ(m.diffuse, glm::vec3(0.5f));
}

TEST(LoadMtl, ColourMapIsReadRelativeToTheMtlFolderAndShared) {
    std::filesystem::path dir = writeFiles(
        "mtl-map", {{"scene/a.obj", "mtllib ../mats/a.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\n"
                                    "usemtl one\nf 1 2 3\nusemtl two\nf 1 2 3\nusemtl three\nf 1 2 3\n"},
                    {"mats/a.mtl", "newmtl one\nmap_Kd tex/brick map.png\nnewmtl two\nmap_Kd tex/../tex/brick map.png\n"
                                   "newmtl three\nKd 1 0 0\nnewmtl unused\nmap_Kd missing.png\n"}});
    Image texel(2, 2);
    for (std::size_t i = 0; i < texel.pixels.size(); ++i) texel.pixels[i] = std::uint8_t(i * 10);
    std::filesystem::create_directories(dir / "mats" / "tex");
    writePng(texel, (dir / "mats" / "tex" / "brick map.png").string()); // a name with a space

    std::vector<Object> objects = loadObj((dir / "scene" / "a.obj").string());
    ASSERT_EQ(objects.size(), 3u);
    ASSERT_NE(objects[0].material.diffuseMap, nullptr);
    EXPECT_EQ(objects[0].material.diffuseMap->levels.at(0).pixels, texel.pixels);
    EXPECT_EQ(objects[0].material.diffuseMap->levels.size(), 2u);              // 2×2 and 1×1
    EXPECT_EQ(objects[1].material.diffuseMap, objects[0].material.diffuseMap); // one texture for one file
    EXPECT_EQ(objects[2].material.diffuseMap, nullptr);
    // "unused" names a missing map: not an error, since no face uses it.
}

TEST(LoadMtl, SeveralLibrariesOnOneLineAndRepeatsAreRead) {
    std::filesystem::path dir =
        writeFiles("mtl-libraries", {{"a.obj", "mtllib x.mtl y.mtl\nmtllib x.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\n"
                                               "usemtl fromY\nf 1 2 3\nusemtl fromX\nf 1 2 3\n"},
                                     {"x.mtl", "newmtl fromX\nKd 1 0 0\n"},
                                     {"y.mtl", "newmtl fromY\nKd 0 1 0\n"}});
    std::vector<Object> objects = loadObj((dir / "a.obj").string());
    ASSERT_EQ(objects.size(), 2u);
    EXPECT_EQ(objects[0].material.diffuse, glm::vec3(0, 1, 0));
    EXPECT_EQ(objects[1].material.diffuse, glm::vec3(1, 0, 0));
}

struct BadMtl {
    const char* text; // the library; its line 2 is the bad one unless said otherwise
    int line;
    const char* what;
};

const BadMtl kBadMtls[] = {
    {"newmtl m\nKd 1 2", 2, "'Kd' needs 1 or 3 numbers, got 2"},
    {"newmtl m\nKa 1 x 1", 2, "bad number 'x'"},
    {"newmtl m\nKs 1 inf 1", 2, "number 'inf' is not finite"},
    {"newmtl m\nKd -1 0 0", 2, "'Kd' must not be negative"},
    {"newmtl m\nKe spectral e.rfl", 2, "'Ke spectral' is not supported (only RGB)"},
    {"newmtl m\nNs -3", 2, "'Ns' must not be negative"},
    {"newmtl m\nNs 3 4", 2, "'Ns' needs 1 number, got 2"},
    {"Kd 1 1 1\nnewmtl m", 1, "'Kd' before any 'newmtl'"},
    {"newmtl\nnewmtl m", 1, "'newmtl' needs a material name"},
    {"newmtl m\nnewmtl m", 2, "material 'm' is defined twice"},
    {"newmtl m\nmap_Kd -frob 2 t.png", 2, "'map_Kd' option '-frob' is unknown"},
    {"newmtl m\nmap_Ks -s 2 2 2", 2, "'map_Ks' option '-s' needs 1 value(s) and a file name after it"},
    {"newmtl m\nmap_Ke -clamp maybe t.png", 2, "'map_Ke' option '-clamp' needs on or off"},
    {"newmtl m\nmap_Kd", 2, "'map_Kd' needs a file name"},
    {"newmtl m\nd 1.5", 2, "'d' must be in [0, 1]"},
    {"newmtl m\nTr 0.1 0.2", 2, "'Tr' needs 1 number, got 2"},
    {"newmtl m\nfrobnicate 1", 2, "unsupported statement 'frobnicate'"},
};

TEST(LoadMtlErrors, EveryMalformedLineNamesTheMtlFileAndLine) {
    for (const BadMtl& bad : kBadMtls) {
        SCOPED_TRACE(bad.text);
        std::filesystem::path dir = writeFiles("mtl-errors", {{"a.obj", objUsing("a.mtl", "m")}, {"a.mtl", bad.text}});
        std::string mtl = (dir / "a.mtl").string();
        EXPECT_EQ(errorMessage([&] { loadObj((dir / "a.obj").string()); }, ExitCode::BadInput),
                  mtl + ":" + std::to_string(bad.line) + ": " + bad.what);
    }
}

TEST(LoadMtlErrors, UnreadableColourMapNamesTheMtlLineAndTheImagesProblem) {
    std::filesystem::path dir = writeFiles("mtl-errors-map", {{"a.obj", objUsing("a.mtl", "m")},
                                                              {"a.mtl", "newmtl m\nKd 1 1 1\nmap_Kd nope.png\n"},
                                                              {"text.png", "not an image"}});
    std::string mtl = (dir / "a.mtl").string();
    LoadOptions strict; // a missing map is a warning (obj_lenient_test.cpp); strict, an error
    strict.strict = true;
    EXPECT_EQ(errorMessage([&] { loadObj((dir / "a.obj").string(), strict); }, ExitCode::BadInput),
              mtl + ":3: map_Kd 'nope.png': no such file; drawn without it");
    testing::writeText(dir / "a.mtl", "newmtl m\nmap_Kd text.png\n");
    EXPECT_EQ(errorMessage([&] { loadObj((dir / "a.obj").string()); }, ExitCode::BadInput),
              mtl + ":2: map_Kd: " + (dir / "text.png").string() +
                  ": not a PNG, JPEG, BMP, WebP or TGA image (a TGA file is known by its .tga name)");
}

} // namespace
} // namespace phong
