// The progress line of a long run: simulated time, steps/s, particle-steps/s, real-time factor, ETA.
// Drawn on stderr only when stderr is a terminal (and not --quiet); silent otherwise. An observer with no
// state to save: it describes this process, not the run.
#pragma once

#include <chrono>
#include <cstdint>
#include <string>

#include "observers/observer.h"

namespace debrisbox {

class Progress : public Observer {
 public:
  // From the simulation's time now to `t_end`.
  Progress(std::string label, const Simulation& sim, double t_end, bool enabled);

  std::string name() const override { return "progress"; }
  bool has_state() const override { return false; }
  bool every_step() const override { return enabled_; }
  // Cheap every step: looks at the clock only every 256 calls, redraws at most 4 times a second.
  void on_step(const Simulation& sim) override {
    if ((++calls_ & 255) == 0) redraw(sim, false);
  }
  void write_files(const Simulation& sim, Stage stage) override {
    if (enabled_ && stage == Stage::end) redraw(sim, true);
  }
  void save(BinaryWriter&) const override {}
  void restore(BinaryReader&) override {}

 private:
  void redraw(const Simulation& sim, bool final);
  std::string label_;
  double t_start_, t_end_;
  std::int64_t steps_start_;
  double particles_;
  bool enabled_;
  std::uint32_t calls_ = 0;
  std::chrono::steady_clock::time_point start_, last_;
};

bool stderr_is_terminal();

}  // namespace debrisbox
