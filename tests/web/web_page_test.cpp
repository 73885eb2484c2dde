// The browser viewer (build/web) in headless chromium, driven by viewer_page.mjs: its canvas
// must show the teapot as the headless gl back end renders it (PSNR ≥ 35 dB; SwiftShader is
// not llvmpipe), a higher shininess must shrink the highlight as (r·v)^sh predicts, and an
// OBJ (+ MTL + PNG) given to the file input must be drawn with its texture; the wheel must
// zoom by a step, not jump; a dropped .glb must load; the page must show a loading indicator,
// each control's value, a save button that downloads the view, no sideways overflow at
// 1280×800 and no failed request (favicon). Skips, saying why, where emscripten, chromium or
// playwright-core could not be installed.
#include "image/compare.hpp"
#include "image/png.hpp"
#include "support/image_expect.hpp"
#include "support/run_phong.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstdlib>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <string>
#include <sys/file.h>
#include <unistd.h>

namespace phong::testing {
namespace {

namespace fs = std::filesystem;

// NAME.rgba as viewer_page.mjs writes it.
Image readRgba(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::uint32_t size[2] = {0, 0};
    in.read(reinterpret_cast<char*>(size), sizeof size);
    if (!in || size[0] == 0 || size[1] == 0 || size[0] > 4096 || size[1] > 4096) return {};
    Image image(static_cast<int>(size[0]), static_cast<int>(size[1]));
    in.read(reinterpret_cast<char*>(image.pixels.data()), std::streamsize(image.pixels.size()));
    return in ? image : Image{};
}

// Pixels the specular term saturates: every channel ≥ 230 (the brick's red never is, alone).
int brightPixels(const Image& image) {
    int n = 0;
    for (std::size_t i = 0; i + 3 < image.pixels.size(); i += 4)
        n += image.pixels[i] >= 230 && image.pixels[i + 1] >= 230 && image.pixels[i + 2] >= 230;
    return n;
}

// Pixels that are not the background (0.1 grey = 26): what the object covers.
int coveredPixels(const Image& image) {
    int n = 0;
    for (std::size_t i = 0; i + 3 < image.pixels.size(); i += 4)
        n += std::abs(image.pixels[i] - 26) > 3 || std::abs(image.pixels[i + 1] - 26) > 3 ||
             std::abs(image.pixels[i + 2] - 26) > 3;
    return n;
}

class WebPage : public ::testing::Test {
  protected:
    static void SetUpTestSuite() {
        fs::path page = fs::path(PHONG_WEB_DIR) / "index.html";
        if (!fs::exists(page)) skip_ = "no " + page.string() + " (emscripten missing: scripts/install-deps.sh --web)";
        else if (!fs::exists("/usr/bin/chromium")) skip_ = "no /usr/bin/chromium (scripts/install-deps.sh --web)";
        else if (!fs::exists(fs::path(PHONG_SOURCE_DIR) / "node_modules/playwright-core"))
            skip_ = "no node_modules/playwright-core (npm ci in the source folder)";
        if (!skip_.empty()) return;
        // ctest runs each test in its own process, maybe two at once. The page is driven once
        // per build of it: the first process runs the script under a lock, the others wait
        // for it and judge the same captures (each run of the page takes ~30 s).
        out_ = fs::path(PHONG_WEB_DIR).parent_path() / "web-page-test";
        int lock = ::open((out_.string() + ".lock").c_str(), O_CREAT | O_RDWR | O_CLOEXEC, 0666);
        if (lock >= 0) ::flock(lock, LOCK_EX);
        if (!capturesAreFresh()) {
            fs::remove_all(out_);
            fs::create_directories(out_);
            std::string command = "node '" PHONG_SOURCE_DIR "/tests/web/viewer_page.mjs' '" PHONG_WEB_DIR "' '" +
                                  out_.string() + "' 2>&1";
            writeFile((out_ / "status").string(), std::to_string(std::system(command.c_str())));
        }
        status_ = std::stoi("0" + readFile((out_ / "status").string()));
        if (lock >= 0) ::close(lock); // releases the lock
    }
    // Captures made after the page, its script and the test program last changed.
    static bool capturesAreFresh() {
        std::error_code ec;
        auto made = fs::last_write_time(out_ / "status", ec);
        if (ec) return false;
        for (fs::path input : {fs::path(PHONG_WEB_DIR) / "index.html", fs::path(PHONG_WEB_DIR) / "index.wasm",
                               fs::path(PHONG_SOURCE_DIR) / "tests/web/viewer_page.mjs", fs::path("/proc/self/exe")})
            if (fs::last_write_time(fs::canonical(input, ec), ec) > made || ec) return false;
        return true;
    }
    void SetUp() override {
        if (!skip_.empty()) GTEST_SKIP() << skip_;
        ASSERT_EQ(status_, 0) << readFile((out_ / "result.json").string());
    }
    static Image capture(const std::string& name) { return readRgba(out_ / (name + ".rgba")); }

    static inline std::string skip_;
    static inline fs::path out_;
    static inline int status_ = -1;
};

TEST_F(WebPage, CanvasShowsTheTeapotAsTheHeadlessRenderDoes) {
    Image canvas = capture("teapot");
    ASSERT_EQ(canvas.width, 256);
    ASSERT_EQ(canvas.height, 256);
    fs::path ref = out_ / "render.png";
    RunResult r = runPhong("render --backend gl --size 256x256 -o '" + ref.string() + "'");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_TRUE(imagesMatch(canvas, readPng(ref.string()), Tolerance{35.0, 255, 0.0}, "web_teapot"));
}

TEST_F(WebPage, HigherShininessGivesASmallerHighlight) {
    int at3 = brightPixels(capture("teapot")), at60 = brightPixels(capture("shininess60"));
    EXPECT_GT(at3, 20) << "the chapter's sh = 3 shows a broad highlight";
    EXPECT_LT(at60, at3 / 2) << "sh = 60 narrows (r·v)^sh's lobe";
}

TEST_F(WebPage, ObjFromTheFileInputIsDrawnWithItsTexture) {
    std::string status = readFile((out_ / "result.json").string());
    EXPECT_NE(status.find("loaded box.obj"), std::string::npos) << status;
    Image obj = capture("obj"), teapot = capture("teapot");
    ASSERT_FALSE(obj.empty());
    EXPECT_LT(compare(obj, teapot).psnr, 20.0) << "the canvas changed";
    int green = 0; // the square's map_Kd is pure green, lit by the sun
    for (std::size_t i = 0; i + 3 < obj.pixels.size(); i += 4)
        green += obj.pixels[i + 1] > 60 && obj.pixels[i + 1] > 3 * obj.pixels[i] && obj.pixels[i + 1] > 3 * obj.pixels[i + 2];
    EXPECT_GT(green, 256 * 256 / 10) << "the textured square fills a good part of the auto-framed view";
}

TEST_F(WebPage, WheelZoomsOneStepEachWayAndKeepsTheTeapotInView) {
    int before = coveredPixels(capture("teapot")), in = coveredPixels(capture("wheelIn")),
        out = coveredPixels(capture("wheelOut"));
    // One notch: distance × 0.9, so the teapot's area grows by about 1/0.81; it was one
    // notch = 100 pixels = 100 steps before, which put the camera inside the teapot.
    EXPECT_GT(in, before * 11 / 10) << "wheel up zooms in";
    EXPECT_LT(in, before * 14 / 10) << "by one step, not a jump";
    EXPECT_LT(out, before * 10 / 11) << "wheel down zooms out, as on the desktop";
    EXPECT_GT(out, before * 6 / 10) << "by one step: the teapot is still there";
}

TEST_F(WebPage, DroppedGlbIsLoadedAndDrawn) {
    std::string status = readFile((out_ / "result.json").string());
    EXPECT_NE(status.find("\"dropStatus\": \"loaded square.glb\""), std::string::npos) << status;
    Image glb = capture("glb");
    ASSERT_FALSE(glb.empty());
    int blue = 0; // baseColorFactor (0,0,1), lit by the sun
    for (std::size_t i = 0; i + 3 < glb.pixels.size(); i += 4)
        blue += glb.pixels[i + 2] > 60 && glb.pixels[i + 2] > 3 * glb.pixels[i] &&
                glb.pixels[i + 2] > 3 * glb.pixels[i + 1];
    EXPECT_GT(blue, 256 * 256 / 10) << "the blue square fills a good part of the view";
}

TEST_F(WebPage, SaveButtonDownloadsTheView) {
    std::string status = readFile((out_ / "result.json").string());
    EXPECT_NE(status.find("\"savedName\": \"phong.png\""), std::string::npos) << status;
    Image saved = readPng((out_ / "saved.png").string()), glb = capture("glb");
    ASSERT_EQ(saved.width, 256);
    EXPECT_TRUE(imagesMatch(saved, glb, Tolerance{45.0, 255, 0.0}, "web_saved"));
}

TEST_F(WebPage, LoadingIndicatorShowsUntilReadyThenGoes) {
    std::string status = readFile((out_ / "result.json").string());
    EXPECT_NE(status.find("\"loadingBefore\": {\n    \"hidden\": false"), std::string::npos) << status;
    EXPECT_NE(status.find("loading phong"), std::string::npos) << status;
    EXPECT_NE(status.find("\"loadingAfter\": {\n    \"hidden\": true"), std::string::npos) << status;
}

TEST_F(WebPage, ControlsShowTheirValues) {
    std::string status = readFile((out_ / "result.json").string());
    EXPECT_NE(status.find("\"shownShininess\": \"60.0\""), std::string::npos) << status;
    EXPECT_NE(status.find("\"shownSd\": \"0.90, 0.90, 0.90\""), std::string::npos) << status;
}

TEST_F(WebPage, NoSidewaysOverflowAt1280x800AndNoFailedRequest) {
    std::string status = readFile((out_ / "result.json").string());
    EXPECT_NE(status.find("\"overflow\": []"), std::string::npos) << status;
    EXPECT_NE(status.find("\"failedRequests\": []"), std::string::npos) << "a 404 (the favicon?): " << status;
}

} // namespace
} // namespace phong::testing
