// Batch progress (see progress.hpp).
#include "batch/progress.hpp"

#include <cmath>

namespace phong::batch {
namespace {

std::string duration(double seconds) {
    long s = std::lround(std::max(seconds, 0.0));
    char text[32];
    if (s >= 3600)
        std::snprintf(text, sizeof text, "%ld:%02ld:%02ld", s / 3600, s / 60 % 60, s % 60);
    else
        std::snprintf(text, sizeof text, "%ld:%02ld", s / 60, s % 60);
    return text;
}

} // namespace

std::string progressText(const Progress& p) {
    double rate = p.seconds > 0.0 ? double(p.done) / p.seconds : 0.0;
    double images = p.seconds > 0.0 ? double(p.rendered) / p.seconds : 0.0;
    std::string left = rate > 0.0 ? duration(double(p.total - p.done) / rate) : "?";
    char text[128];
    std::snprintf(text, sizeof text, "%zu/%zu jobs, %.1f images/s, %s left", p.done, p.total, images, left.c_str());
    return text;
}

void ProgressReport::update(const Progress& p) {
    if (p.total == 0) return;
    if (!terminal_) {
        int step = int(p.done * 20 / p.total); // 5 % steps
        if (step <= lastStep_) return;
        lastStep_ = step;
        std::fprintf(out_, "phong: batch %3d%% %s\n", step * 5, progressText(p).c_str());
        std::fflush(out_);
        return;
    }
    auto now = std::chrono::steady_clock::now();
    if (drawn_ && p.done < p.total && now - lastDraw_ < std::chrono::milliseconds(100)) return; // ~10 redraws/s
    lastDraw_ = now;
    drawn_ = true;
    constexpr int kWidth = 30;
    int filled = int(p.done * kWidth / p.total);
    std::string bar = std::string(std::size_t(filled), '#') + std::string(std::size_t(kWidth - filled), '.');
    std::fprintf(out_, "\r[%s] %s\x1b[K", bar.c_str(), progressText(p).c_str());
    std::fflush(out_);
}

void ProgressReport::finish() {
    if (terminal_ && drawn_) std::fputc('\n', out_);
    std::fflush(out_);
}

} // namespace phong::batch
