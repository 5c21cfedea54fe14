// The stability watchdog: stops a run that has gone wrong, saying which particle, where, when,
// and what to change. Checks every `check_every` steps (cheap against the step itself):
//  - a non-finite position, velocity or spin;
//  - what the step itself saw since the last look (Simulation::event): a disk's centre through a wall element
//    (tunnelling), or an overlap above max_overlap_ratio (watched every step, so that a fast disk cannot
//    pass through another between two looks);
//  - an overlap above max_overlap_ratio of the smaller radius (contacts far too soft, or dt too large);
//  - total mechanical energy (kinetic + gravitational + elastic) rising above its running minimum by
//    more than energy_tolerance of its scale. With only dissipative terms besides springs and gravity,
//    that energy can only fall; a rise means the integration is unstable. The scale is what earlier checks
//    saw (the largest kinetic and elastic energies, a floor of a millimetre's fall of every disk), never
//    the state being judged, so a blow-up cannot raise its own threshold.
#pragma once

#include <optional>
#include <string>

#include "scene/scene.h"
#include "sim/simulation.h"

namespace debrisbox {

struct WatchdogTrip {
  std::string reason;      // "wall crossed", "non-finite state", "overlap", "energy rise", "implausible departure"
  std::int32_t particle = -1;
  double x = 0.0, y = 0.0; // m
  double time = 0.0;       // s
  std::string message;     // the full sentence for the user, advice included
};

// What the energy check remembers between checks (saved in checkpoints for bit-identical resumes).
struct WatchdogMemory {
  bool started = false;
  double energy_min = 0.0;
  double kinetic_peak = 0.0;  // the largest kinetic energy of the checks passed so far
  double elastic_peak = 0.0;  // the largest elastic energy of the checks passed so far
};

class Watchdog {
 public:
  Watchdog(const WatchdogSettings& settings, double critical_dt);
  bool due(std::int64_t steps) const { return steps % settings_.check_every == 0; }
  std::optional<WatchdogTrip> check(const Simulation& sim);
  const WatchdogMemory& memory() const { return memory_; }
  void restore(const WatchdogMemory& m) { memory_ = m; }
  // Particles were removed: their energy left with them, so the running minimum starts again.
  void rebase() { memory_.started = false; }

 private:
  WatchdogSettings settings_;
  double critical_dt_;
  WatchdogMemory memory_;
};

}  // namespace debrisbox
