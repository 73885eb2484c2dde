// `phong turntable [MESH] --frames N --fps F -o out.gif|out.mp4|frame_%04d.png`: the chapter
// sample's camera orbit — 60°/s about the up axis through `at`, so frame k is the camera
// rotated by 60°·k/F — rendered frame by frame with a progress bar, into a looping GIF
// (giflib), an MP4 (the ffmpeg program, fed raw RGBA frames on a pipe) or numbered PNGs.
#include "cli/backend.hpp"
#include "cli/commands.hpp"
#include "cli/find_program.hpp"
#include "image/atomic_file.hpp"
#include "image/gif.hpp"
#include "image/image_writer.hpp"

#include <phong/error.hpp>

#include <glm/gtc/matrix_transform.hpp>

#include <cctype>
#include <cerrno>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

namespace phong::cli {

Camera turntableCamera(const Camera& camera, int frame, double fps) {
    constexpr double kDegreesPerSecond = 60.0; // the chapter's sample spins its camera at 60°/s
    float angle = float(glm::radians(kDegreesPerSecond * double(frame) / fps));
    glm::mat4 spin = glm::rotate(glm::mat4(1.0f), angle, glm::normalize(camera.up));
    Camera c = camera;
    c.eye = camera.at + glm::vec3(spin * glm::vec4(camera.eye - camera.at, 0.0f));
    return c;
}

namespace {

enum class Sink { Gif, Mp4, Pngs };

// A printf pattern for frame numbers: exactly one %d conversion (flags and width allowed), and
// any other % written as %%.
bool isFramePattern(const std::string& s) {
    int conversions = 0;
    for (std::size_t i = 0; i < s.size(); ++i) {
        if (s[i] != '%') continue;
        if (i + 1 < s.size() && s[i + 1] == '%') { ++i; continue; }
        std::size_t j = i + 1;
        while (j < s.size() && std::isdigit(static_cast<unsigned char>(s[j]))) ++j;
        if (j >= s.size() || s[j] != 'd' || j - i > 4) return false; // width ≤ 2 digits
        ++conversions;
        i = j;
    }
    return conversions == 1;
}

bool endsWith(const std::string& s, const std::string& end) {
    return s.size() >= end.size() && s.compare(s.size() - end.size(), end.size(), end) == 0;
}

Sink sinkFor(const std::string& output) {
    if (output.find('%') != std::string::npos) {
        if (!isFramePattern(output)) throw usageError("-o: a frame pattern needs exactly one %d, like frame_%04d.png");
        return Sink::Pngs;
    }
    if (endsWith(output, ".gif")) return Sink::Gif;
    if (endsWith(output, ".mp4")) return Sink::Mp4;
    throw usageError("-o: expected out.gif, out.mp4 or a frame pattern like frame_%04d.png, got '" + output + "'");
}

// ffmpeg reading raw RGBA frames on its standard input and writing an H.264 (or its default
// MP4 codec) file at `path`; yuv420p needs even sides, hence the pad.
class FfmpegPipe {
public:
    FfmpegPipe(const std::string& program, int width, int height, double fps, const std::string& path) {
        std::string size = std::to_string(width) + "x" + std::to_string(height), rate = std::to_string(fps);
        std::vector<std::string> args = {program, "-v", "error", "-y", "-f", "rawvideo", "-pix_fmt", "rgba", "-s", size,
                                         "-r", rate, "-i", "-", "-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2", "-pix_fmt",
                                         "yuv420p", "-f", "mp4", path};
        std::vector<char*> argv;
        for (std::string& a : args) argv.push_back(a.data());
        argv.push_back(nullptr);
        int fds[2];
        if (pipe(fds) != 0) throw backendError(std::string("ffmpeg: cannot make a pipe: ") + std::strerror(errno));
        posix_spawn_file_actions_t actions;
        posix_spawn_file_actions_init(&actions);
        posix_spawn_file_actions_adddup2(&actions, fds[0], STDIN_FILENO);
        posix_spawn_file_actions_addclose(&actions, fds[1]);
        int rc = posix_spawn(&pid_, program.c_str(), &actions, nullptr, argv.data(), environ);
        posix_spawn_file_actions_destroy(&actions);
        ::close(fds[0]);
        if (rc != 0) {
            ::close(fds[1]);
            throw backendError("ffmpeg: cannot start '" + program + "': " + std::strerror(rc));
        }
        fd_ = fds[1];
        std::signal(SIGPIPE, SIG_IGN); // ffmpeg dying must give us EPIPE, not kill phong
    }
    ~FfmpegPipe() {
        if (fd_ >= 0) finish();
    }
    bool write(const Image& frame) {
        const std::uint8_t* p = frame.pixels.data();
        for (std::size_t left = frame.pixels.size(); left > 0;) {
            ssize_t n = ::write(fd_, p, left);
            if (n < 0 && errno == EINTR) continue;
            if (n <= 0) return false;
            p += n, left -= std::size_t(n);
        }
        return true;
    }
    // Closes the pipe and waits: true when ffmpeg exited 0.
    bool finish() {
        ::close(fd_);
        fd_ = -1;
        int status = 0;
        while (waitpid(pid_, &status, 0) < 0 && errno == EINTR) {}
        return WIFEXITED(status) && WEXITSTATUS(status) == 0;
    }

private:
    pid_t pid_ = -1;
    int fd_ = -1;
};

class Progress {
public:
    explicit Progress(int total) : total_(total), terminal_(isatty(fileno(stderr)) != 0) {}
    void step(int done) {
        if (terminal_) {
            constexpr int kWidth = 30;
            int filled = done * kWidth / total_;
            std::cerr << "\r[" << std::string(std::size_t(filled), '#') << std::string(std::size_t(kWidth - filled), '.')
                      << "] " << done << "/" << total_ << (done == total_ ? "\n" : "") << std::flush;
        } else {
            std::cerr << "phong: turntable frame " << done << "/" << total_ << "\n";
        }
    }

private:
    int total_;
    bool terminal_;
};

std::string framePath(const std::string& pattern, int frame) {
    std::vector<char> buffer(pattern.size() + 32);
    std::snprintf(buffer.data(), buffer.size(), pattern.c_str(), frame);
    return buffer.data();
}

} // namespace

TurntableCommand::TurntableCommand(CLI::App& app) {
    command_ = app.add_subcommand("turntable", "Render the chapter's camera orbit (60 degrees/s) to a GIF, MP4 or PNGs");
    addSceneOptions(*command_, scene_);
    command_->add_option("--frames", frames_, "number of frames (1..10000)")->capture_default_str();
    command_->add_option("--fps", fps_, "frames per second: frame k is turned by 60*k/fps degrees")->capture_default_str();
    command_
        ->add_option("-o,--output", output_,
                     "out.gif, out.mp4 (needs ffmpeg) or a pattern like frame_%04d.png (or .jpg)")
        ->capture_default_str();
    command_->add_flag("--dither", dither_,
                       "GIF: Floyd-Steinberg dithering onto the animation's palette "
                       "(smoother gradients, grainier flat areas)");
}

int TurntableCommand::run() {
    if (frames_ < 1 || frames_ > 10000) throw usageError("--frames: expected 1 to 10000");
    if (!(fps_ > 0.0 && fps_ <= 1000.0)) throw usageError("--fps: expected a rate in (0, 1000]");
    Sink sink = sinkFor(output_);
    if (dither_ && sink != Sink::Gif)
        throw usageError("--dither: applies to GIF only; -o '" + output_ + "' is not .gif");
    constexpr ImageFormat kFrameFormats[] = {ImageFormat::Png, ImageFormat::Jpeg};
    ImageFormat frameFormat = sink == Sink::Pngs ? imageFormatFor("-o", output_, kFrameFormats) : ImageFormat::Png;
    if (sink == Sink::Gif && 100.0 / fps_ != std::round(100.0 / fps_)) // say it before the work
        std::cerr << "phong: GIF stores frame delays in 1/100 s: --fps " << fps_ << " is written as "
                  << gifDelayFor(fps_) << " cs per frame, i.e. " << 100.0 / gifDelayFor(fps_)
                  << " fps (MP4 and frame files keep the rate)\n";
    std::string ffmpeg = sink == Sink::Mp4 ? findProgram("ffmpeg") : "";
    if (sink == Sink::Mp4 && ffmpeg.empty())
        throw backendError("-o " + output_ + ": writing MP4 needs the ffmpeg program, which is not on PATH "
                           "(Debian: apt-get install ffmpeg); or write out.gif or frame_%04d.png");
    Scene scene = buildScene(scene_);
    RenderOptions options = buildRenderOptions(scene_);
    BackendChoice backend = chooseBackend(scene_.backend);
    if (scene_.verbose) std::cerr << "phong: " << backend.why << "\n";

    const Camera orbitStart = scene.camera;
    GifWriter gif(options.width, options.height, gifDelayFor(fps_), dither_);
    std::string temporary = sink == Sink::Mp4 ? temporaryPathBeside(output_, ".mp4") : "";
    std::unique_ptr<FfmpegPipe> pipe;
    if (sink == Sink::Mp4) pipe = std::make_unique<FfmpegPipe>(ffmpeg, options.width, options.height, fps_, temporary);
    Progress progress(frames_);
    for (int k = 0; k < frames_; ++k) {
        scene.camera = turntableCamera(orbitStart, k, fps_);
        Image frame = backend.renderer->render(scene, options);
        if (sink == Sink::Gif) gif.addFrame(frame);
        if (sink == Sink::Pngs) writeImage(frame, framePath(output_, k), frameFormat, {});
        if (pipe && !pipe->write(frame)) break; // ffmpeg stopped; finish() says so
        progress.step(k + 1);
    }
    if (sink == Sink::Gif) gif.finish(output_);
    if (pipe) {
        bool ok = pipe->finish();
        if (!ok || std::rename(temporary.c_str(), output_.c_str()) != 0) {
            std::remove(temporary.c_str());
            throw backendError("-o " + output_ + ": ffmpeg failed to encode the frames (see its message above)");
        }
    }
    if (scene_.verbose) std::cerr << "phong: wrote " << output_ << "\n";
    return 0;
}

} // namespace phong::cli
