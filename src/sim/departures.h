// Particles leaving the domain. A particle whose centre leaves the domain is removed and counted, and
// summary.json lists where, when and how fast. But a departure faster than any energy source in the scene
// can explain is not a departure: it is a numerical blow-up carrying the particle out, and the run stops
// (exit 3) instead of removing it.
//
// The bound is the scene's energy at the start of the run, all of which one particle could at most receive:
// the kinetic and elastic energy plus the work gravity can do on every particle down to the lowest point of
// the domain; and, for the particle judged, the work gravity did on it beyond that point (it is seen outside
// only at the next look, possibly further down: a disk falling out through the bottom). Only dissipative
// terms act besides (dashpots, friction, drag, damping), so a particle of mass m found where gravity has done
// the work w per unit mass beyond the lowest corner can never reach v^2 > 2 (E / m + w). Loose for big scenes
// (then the watchdog's energy check catches blow-ups first), exact in the sense that nothing above it can be
// physics.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "io/binary_stream.h"
#include "scene/scene.h"
#include "sim/simulation.h"
#include "sim/watchdog.h"

namespace debrisbox {

struct Departure {
  std::int32_t particle = -1;
  double time = 0.0;       // s
  double x = 0.0, y = 0.0;  // m, where its centre was when it was found outside
  double speed = 0.0;      // m/s
};

class Departures {
 public:
  // The energy bound is taken from `sim` as it is now (the start of a run; a resumed run restores it).
  Departures(const Simulation& sim, Domain domain);

  // The particles outside the domain now, recorded; a trip for the first that left faster than the bound.
  // Call before removing them.
  std::optional<WatchdogTrip> record(const Simulation& sim);

  const std::vector<Departure>& list() const { return list_; }
  double energy_bound() const { return energy_; }  // J/m

  void save(BinaryWriter& out) const;
  void restore(BinaryReader& in);

 private:
  Domain domain_;
  double energy_ = 0.0;
  std::vector<Departure> list_;
};

}  // namespace debrisbox
