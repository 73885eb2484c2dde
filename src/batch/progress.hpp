// Batch progress for people: consumes Progress reports (batch_run.hpp); produces, on a
// terminal, one bar redrawn in place (done/total, images per second, time left), and
// elsewhere (a log, CI) one line per 5 % so that a log of a million jobs stays short.
#pragma once

#include <phong/batch.hpp>

#include <chrono>
#include <cstdio>
#include <string>

namespace phong::batch {

class ProgressReport {
  public:
    // `terminal`: redraw a bar in place (isatty); else lines.
    ProgressReport(std::FILE* out, bool terminal) : out_(out), terminal_(terminal) {}
    void update(const Progress& p);
    void finish(); // ends the bar's line

  private:
    std::FILE* out_;
    bool terminal_;
    int lastStep_ = 0; // the last 5 % step reported as a line
    std::chrono::steady_clock::time_point lastDraw_{};
    bool drawn_ = false;
};

// "120/2000 jobs, 95.3 images/s, 0:19 left": the words both forms share.
std::string progressText(const Progress& p);

} // namespace phong::batch
