#include "app/run/progress.h"

#include <unistd.h>

#include <cstdio>

namespace debrisbox {

bool stderr_is_terminal() { return isatty(STDERR_FILENO) == 1; }

Progress::Progress(std::string label, const Simulation& sim, double t_end, bool enabled)
    : label_(std::move(label)),
      t_start_(sim.time()),
      t_end_(t_end),
      steps_start_(sim.steps()),
      particles_(static_cast<double>(sim.alive_count())),
      enabled_(enabled),
      start_(std::chrono::steady_clock::now()),
      last_(start_) {}

void Progress::redraw(const Simulation& sim, bool final) {
  const auto now = std::chrono::steady_clock::now();
  if (!final && now - last_ < std::chrono::milliseconds(250)) return;
  last_ = now;
  const double wall = std::chrono::duration<double>(now - start_).count();
  if (wall <= 0.0) return;
  const double t = sim.time();
  const double steps = static_cast<double>(sim.steps() - steps_start_);
  const double rtf = (t - t_start_) / wall;
  const double eta = rtf > 0.0 ? (t_end_ - t) / rtf : 0.0;
  std::fprintf(stderr, "\r\033[K%s  t = %.3f / %.3f s  %.0f steps/s  %.2f M particle-steps/s  %.3g x real time  %s %.0f s",
               label_.c_str(), t, t_end_, steps / wall, steps * particles_ / wall / 1e6, rtf, final ? "took" : "ETA",
               final ? wall : eta);
  if (final) std::fputc('\n', stderr);
  std::fflush(stderr);
}

}  // namespace debrisbox
