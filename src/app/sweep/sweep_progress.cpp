#include "app/sweep/sweep_progress.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "app/run/progress.h"

namespace debrisbox {

namespace {

double seconds_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

}  // namespace

std::string format_duration(double seconds) {
  const long s = std::lround(std::max(0.0, seconds));
  char text[48];
  if (s < 60) {
    std::snprintf(text, sizeof text, "%ld s", s);
  } else if (s < 3600) {
    std::snprintf(text, sizeof text, "%ld min %02ld s", s / 60, s % 60);
  } else {
    std::snprintf(text, sizeof text, "%ld h %02ld min", s / 3600, (s % 3600) / 60);
  }
  return text;
}

SweepProgress::SweepProgress(std::size_t total, bool enabled)
    : total_(total), enabled_(enabled), terminal_(enabled && stderr_is_terminal()),
      start_(std::chrono::steady_clock::now()), last_(start_) {}

std::string SweepProgress::line(std::size_t running) const {
  const double elapsed = seconds_since(start_);
  std::string s = "sweep: " + std::to_string(done_) + "/" + std::to_string(total_) + " runs done, " +
                  std::to_string(failed_) + " failed";
  if (running > 0) s += ", " + std::to_string(running) + " running";
  s += ", " + format_duration(elapsed) + " elapsed";
  if (done_ > 0 && done_ < total_) {
    s += ", about " + format_duration(elapsed / static_cast<double>(done_) * static_cast<double>(total_ - done_)) + " left";
  }
  return s;
}

void SweepProgress::finished(const std::string& folder, int status, bool failed, std::size_t running) {
  ++done_;
  if (failed) ++failed_;
  if (!enabled_) return;
  if (terminal_) {
    tick(running);
    return;
  }
  std::fprintf(stderr, "%s: exit %d; %s\n", folder.c_str(), status, line(running).c_str());
}

void SweepProgress::tick(std::size_t running) {
  if (!terminal_) return;
  const auto now = std::chrono::steady_clock::now();
  if (drawn_ && now - last_ < std::chrono::milliseconds(250) && done_ < total_) return;
  last_ = now;
  drawn_ = true;
  std::fprintf(stderr, "\r%s\033[K", line(running).c_str());
  std::fflush(stderr);
}

void SweepProgress::close() {
  if (terminal_ && drawn_) std::fprintf(stderr, "\n");
  drawn_ = false;
}

}  // namespace debrisbox
