// The progress line of a long run: simulated time, steps/s, real-time factor, ETA.
// Drawn on stderr only when stderr is a terminal (and not --quiet); silent otherwise.
#pragma once

#include <chrono>
#include <cstdint>
#include <string>

namespace debrisbox {

class Progress {
 public:
  Progress(std::string label, double t_start, double t_end, bool enabled);
  // Cheap to call every step: looks at the clock only every 256 calls, redraws at most 4 times a second.
  void update(double t, std::int64_t steps_done, double particle_steps_done) {
    if (!enabled_ || (++calls_ & 255) != 0) return;
    redraw(t, steps_done, particle_steps_done, false);
  }
  void finish(double t, std::int64_t steps_done, double particle_steps_done);

 private:
  void redraw(double t, std::int64_t steps, double particle_steps, bool final);
  std::string label_;
  double t_start_, t_end_;
  bool enabled_;
  std::uint32_t calls_ = 0;
  std::chrono::steady_clock::time_point start_, last_;
};

bool stderr_is_terminal();

}  // namespace debrisbox
