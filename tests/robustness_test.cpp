// Hostile input and faults (issue 7, docs/robustness.md): every limit is a one-line error
// naming the limit and its value with exit 2 (an option) or 3 (a file), never a crash or an
// allocation failure; every failed write is exit 4 with the reason, the existing file kept
// byte for byte and no temporary left behind; `phong doctor` answers even without EGL.
#include "scene/assets.hpp"
#include "scene/scene_file.hpp"
#include "support/error_expect.hpp"
#include "support/image_expect.hpp"
#include "support/run_phong.hpp"
#include "support/test_files.hpp"

#include <phong/limits.hpp>
#include <phong/renderer.hpp>

#include <gtest/gtest.h>

#include <sys/mount.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>

namespace phong::testing {
namespace {

namespace fs = std::filesystem;

bool has(const std::string& text, const std::string& needle) { return text.find(needle) != std::string::npos; }
int lines(const std::string& text) { return int(std::count(text.begin(), text.end(), '\n')); }

// Exit `code`, one line on stderr holding every needle.
void expectRefused(const std::string& args, int code, std::initializer_list<std::string> needles) {
    RunResult r = runPhong(args);
    EXPECT_EQ(r.exitCode, code) << args << "\n" << r.err;
    EXPECT_EQ(lines(r.err), 1) << args << "\n" << r.err;
    for (const std::string& needle : needles) EXPECT_TRUE(has(r.err, needle)) << args << ": " << r.err;
}

// [SECTION] Output safety

// A target with known bytes, to check that a failed write leaves it exactly as it was.
struct ExistingTarget {
    fs::path dir, path;
    std::string bytes = "the old picture, byte for byte";
    explicit ExistingTarget(const fs::path& folder) : dir(folder), path(folder / "out.png") { writeFile(path, bytes); }
    void expectUntouched() const {
        EXPECT_EQ(readFile(path.string()), bytes);
        for (const std::string& name : entries(dir)) EXPECT_FALSE(has(name, ".tmp")) << "temporary left: " << name;
    }
};

TEST(Robustness, FileSizeLimitLikeAFullDiskIsExitFourAndKeepsTheOldFile) {
    ExistingTarget target(freshTempDir("robust-fsize"));
    // `ulimit -f 4`: 4 blocks of 512 bytes, far below a 256x256 PNG. SIGXFSZ is ignored by
    // phong itself, so the write fails with EFBIG instead of killing it mid-file.
    std::string command = "sh -c 'ulimit -f 4; exec " + std::string(PHONG_BINARY) +
                          " render --backend soft --size 256x256 -o " + target.path.string() + "' 2>" +
                          (target.dir / "err.txt").string();
    int status = std::system(command.c_str());
    std::string err = readFile((target.dir / "err.txt").string());
    fs::remove(target.dir / "err.txt");
    ASSERT_TRUE(WIFEXITED(status)) << "killed by a signal: " << err;
    EXPECT_EQ(WEXITSTATUS(status), 4) << err;
    EXPECT_TRUE(has(err, "cannot write PNG") && has(err, "File too large")) << err;
    target.expectUntouched();
}

TEST(Robustness, FullTmpfsIsExitFourAndKeepsTheOldFile) {
    fs::path mountPoint = freshTempDir("robust-tmpfs");
    if (::mount("tmpfs", mountPoint.c_str(), "tmpfs", 0, "size=16k") != 0)
        GTEST_SKIP() << "cannot mount a tmpfs here (not root, or no CAP_SYS_ADMIN): the ulimit -f test covers it";
    {
        ExistingTarget target(mountPoint);
        RunResult r = runPhong("render --backend soft --size 256x256 -o " + target.path.string());
        EXPECT_EQ(r.exitCode, 4) << r.err;
        EXPECT_TRUE(has(r.err, "No space left on device")) << r.err;
        target.expectUntouched();
    }
    ::umount(mountPoint.c_str());
}

TEST(Robustness, ImmutableTargetIsExitFourAndKeepsTheOldFile) {
    ExistingTarget target(freshTempDir("robust-immutable"));
    // Root ignores file modes, but not the immutable attribute (ext4, xfs, btrfs, tmpfs).
    if (std::system(("chattr +i " + target.path.string() + " 2>/dev/null").c_str()) != 0)
        GTEST_SKIP() << "chattr +i is not supported on this file system";
    RunResult r = runPhong("render --backend soft --size 32x32 -o " + target.path.string());
    std::system(("chattr -i " + target.path.string()).c_str());
    EXPECT_EQ(r.exitCode, 4) << r.err;
    EXPECT_TRUE(has(r.err, "cannot write PNG") && has(r.err, "Operation not permitted")) << r.err;
    target.expectUntouched();
}

TEST(Robustness, UnwritableOrReadOnlyPlacesAreExitFourWithTheReason) {
    expectRefused("render --backend soft --size 8x8 -o /nonexistent-folder/out.png", 4,
                  {"cannot write PNG", "No such file or directory"});
    expectRefused("render --backend soft --size 8x8 -o /proc/phong-out.png", 4, {"cannot write PNG"});
    // (a name without .png would be exit 2 now: the extension picks the format, README)
    expectRefused("render --backend soft --size 8x8 -o /proc/self/status.png", 4, {"cannot write PNG"});
    // A folder as the target: rename(2) refuses, and the folder keeps its contents.
    fs::path dir = freshTempDir("robust-folder-target");
    fs::create_directories(dir / "target.png");
    writeFile((dir / "target.png" / "keep").string(), "keep");
    expectRefused("render --backend soft --size 8x8 -o " + (dir / "target.png").string(), 4, {"cannot write PNG"});
    EXPECT_EQ(readFile((dir / "target.png" / "keep").string()), "keep");
    EXPECT_EQ(entries(dir), std::set<std::string>{"target.png"});
}

// [SECTION] Limits

TEST(Robustness, ImageSizeLimitsAreUsageErrors) {
    expectRefused("render --size 16385x8", 2, {"--size", "16384"});
    // 16384x16384 is within the side limit but needs 2 GiB of framebuffer.
    expectRefused("render --size 16384x16384", 2, {"--size", "kMaxFramebufferBytes", "1073741824"});
    expectRefused("render --size 99999999999x1", 2, {"--size"});
    RenderOptions options;
    options.width = options.height = 16384;
    EXPECT_TRUE(has(errorMessage([&] { makeSoftRenderer()->render(Scene{}, options); }, ExitCode::Usage),
                    "kMaxFramebufferBytes"));
}

TEST(Robustness, OversizedTextureHeaderIsExitThree) {
    fs::path dir = freshTempDir("robust-texture");
    // A PNG signature and an IHDR claiming 100000x100000: refused before a pixel is allocated.
    Bytes png = {0x89, 'P', 'N', 'G', 0x0D, 0x0A, 0x1A, 0x0A, 0, 0, 0, 13, 'I', 'H', 'D', 'R',
                 0, 1, 0x86, 0xA0, 0, 1, 0x86, 0xA0, 8, 6, 0, 0, 0, 0xA8, 0x52, 0x0B, 0xC8};
    writeBytes(dir / "huge.png", png);
    expectRefused("render --texture " + (dir / "huge.png").string() + " -o " + (dir / "o.png").string(), 3,
                  {"huge.png", "over the limit of 16384 per side"});
    EXPECT_FALSE(fs::exists(dir / "o.png"));
}

TEST(Robustness, MeshFileOverTheFileSizeLimitIsExitThree) {
    fs::path dir = freshTempDir("robust-file-size");
    fs::path big = dir / "big.obj";
    writeFile(big.string(), "v 0 0 0\n");
    fs::resize_file(big, kMaxFileBytes + 1); // sparse: no disk is used
    expectRefused("render " + big.string() + " -o " + (dir / "o.png").string(), 3,
                  {"big.obj", "kMaxFileBytes", "1073741824"});
    fs::remove(big);
}

// A glTF whose accessor has no bufferView (all zeros, glTF says) costs no file bytes, so only
// the count limit stands between `count: 4294967295` and a 48 GB allocation.
TEST(Robustness, GltfAccessorCountOverTheLimitIsExitThree) {
    fs::path dir = freshTempDir("robust-gltf-count");
    writeFile((dir / "a.gltf").string(),
              R"({"asset":{"version":"2.0"},"nodes":[{"mesh":0}],"meshes":[{"primitives":[{"attributes":{"POSITION":0}}]}],
                  "accessors":[{"componentType":5126,"count":4294967295,"type":"VEC3"}]})");
    expectRefused("render " + (dir / "a.gltf").string() + " -o " + (dir / "o.png").string(), 3,
                  {"a.gltf", "/accessors/0/count", "kMaxIndices"});
}

// Instances: each node drawing the same mesh counts its triangles again.
TEST(Robustness, GltfInstancesOverTheTriangleLimitAreExitThree) {
    fs::path dir = freshTempDir("robust-gltf-instances");
    std::size_t count = 3 * (kMaxTriangles / 32 + 1); // 33 instances of this go over
    std::string nodes;
    for (int i = 0; i < 33; ++i) nodes += std::string(i ? "," : "") + R"({"mesh":0})";
    writeFile((dir / "a.gltf").string(),
              R"({"asset":{"version":"2.0"},"nodes":[)" + nodes +
                  R"(],"meshes":[{"primitives":[{"attributes":{"POSITION":0,"NORMAL":0}}]}],
                  "accessors":[{"componentType":5126,"count":)" + std::to_string(count) + R"(,"type":"VEC3"}]})");
    expectRefused("render " + (dir / "a.gltf").string() + " -o " + (dir / "o.png").string(), 3,
                  {"a.gltf", "kMaxTriangles", std::to_string(kMaxTriangles)});
}

TEST(Robustness, SceneOverTheTriangleLimitIsRefusedByBothBackEnds) {
    auto mesh = std::make_shared<Mesh>(makeCube());
    std::vector<std::uint32_t> one = mesh->indices;
    while (mesh->indices.size() < 3 * (kMaxTriangles / 16 + 1))
        mesh->indices.insert(mesh->indices.end(), one.begin(), one.end());
    Scene scene;
    for (int i = 0; i < 16; ++i) scene.objects.push_back({mesh, Material{}, glm::mat4(1.0f)});
    RenderOptions options;
    options.width = options.height = 8;
    EXPECT_TRUE(has(errorMessage([&] { makeSoftRenderer()->render(scene, options); }, ExitCode::Usage), "kMaxTriangles"));
    EXPECT_TRUE(has(errorMessage([&] { makeGlRenderer()->render(scene, options); }, ExitCode::Usage), "kMaxTriangles"));
}

TEST(Robustness, BuiltinTessellationOverTheLimitIsAUsageError) {
    expectRefused("render builtin:sphere:4096", 2, {"builtin:sphere:4096", "2..2048"});
    expectRefused("render builtin:teapot:257", 2, {"builtin:teapot:257", "1..256"});
}

TEST(Robustness, JsonNestingDeeperThanTheLimitIsExitThree) {
    fs::path dir = freshTempDir("robust-json-depth");
    std::string deep = std::string(100000, '[') + std::string(100000, ']');
    writeFile((dir / "a.gltf").string(), R"({"asset":{"version":"2.0"},"extras":)" + deep + "}");
    expectRefused("render " + (dir / "a.gltf").string() + " -o " + (dir / "o.png").string(), 3,
                  {"a.gltf", "nested deeper than 128"});
    writeFile((dir / "s.json").string(), R"({"objects":)" + deep + "}");
    EXPECT_TRUE(has(errorMessage([&] { loadSceneFile((dir / "s.json").string()); }, ExitCode::BadInput),
                    "nested deeper than 128"));
}

TEST(Robustness, LightCountOverTheLimitIsAUsageError) {
    std::string nine;
    for (int i = 0; i < 9; ++i) nine += " --light point:pos=0," + std::to_string(10 + i) + ",0";
    expectRefused("render" + nine, 2, {"--light", "at most 8 lights"});
}

TEST(Robustness, ObjFaceIndicesOutOfRangeOrHugeAreExitThree) {
    fs::path dir = freshTempDir("robust-obj-index");
    writeFile((dir / "a.obj").string(), "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 99999999999999999999\n");
    expectRefused("render " + (dir / "a.obj").string() + " -o " + (dir / "o.png").string(), 3, {"a.obj:4:"});
    writeFile((dir / "b.obj").string(), "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 -4\n");
    expectRefused("render " + (dir / "b.obj").string() + " -o " + (dir / "o.png").string(), 3,
                  {"b.obj:4:", "out of range"});
    writeFile((dir / "c.obj").string(), "v nan 0 0\nv 1e999 0 0\nv 0 1 0\nf 1 2 3\n");
    expectRefused("render " + (dir / "c.obj").string() + " -o " + (dir / "o.png").string(), 3, {"c.obj:1:"});
}

// [SECTION] phong doctor

TEST(Doctor, ReportsEverySectionAndExitsZero) {
    RunResult r = runPhong("doctor");
    EXPECT_EQ(r.exitCode, 0) << r.err;
    for (const char* section : {"[egl]", "[gl]", "[backend]", "[cpu]", "[libraries]"})
        EXPECT_TRUE(has(r.out, section)) << section << "\n" << r.out;
    for (const char* line : {"tried ", "GL_RENDERER: ", "GL_SHADING_LANGUAGE_VERSION: ", "EGL_VERSION: ",
                             "auto chooses: ", "why: ", "sse2: ", "avx2: ", "avx512f: ", "soft uses: ", "libpng: ", "libjpeg-turbo: ",
                             "GLM: ", "compiler: "})
        EXPECT_TRUE(has(r.out, line)) << line << "\n" << r.out;
}

TEST(Doctor, WithoutEglItStillExitsZeroAndSaysAutoPicksSoft) {
    // glvnd finds no vendor library, so every EGL call fails: the headless server's complaint.
    ::setenv("__EGL_VENDOR_LIBRARY_FILENAMES", "/nonexistent.json", 1);
    RunResult r = runPhong("doctor");
    ::unsetenv("__EGL_VENDOR_LIBRARY_FILENAMES");
    EXPECT_EQ(r.exitCode, 0) << r.err;
    EXPECT_TRUE(has(r.out, "auto chooses: soft")) << r.out;
    EXPECT_TRUE(has(r.out, "because EGL gave no context")) << r.out;
    EXPECT_TRUE(has(r.out, "unavailable: ")) << r.out;
    EXPECT_TRUE(has(r.out, "[cpu]") && has(r.out, "[libraries]")) << r.out;
}

} // namespace
} // namespace phong::testing
