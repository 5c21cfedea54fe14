// What the hard-case tests share: the total mechanical energy the watchdog judges, scene text for listed disks,
// a settled state written back as a list at rest, and the run loop's looks (overlaps watched every step;
// departures, removal and the watchdog at its cadence), for tests that link the core only (src/app/run/run_loop.cpp is
// not linked here).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "physics/physics_fixture.h"
#include "sim/departures.h"
#include "sim/watchdog.h"

namespace debrisbox::hard {

// Kinetic + gravitational + elastic, J/m: what the watchdog's energy check sums.
inline double total_energy(const Simulation& sim) {
  EnergyMeasure e = sim.measure_energy();
  e.elastic = sim.measure_contacts().elastic_energy;
  return e.total();
}

inline double kinetic_energy(const Simulation& sim) { return sim.measure_energy().kinetic; }

struct Disk {
  double x = 0.0, y = 0.0, r = 0.0;
  double vx = 0.0, vy = 0.0;
  bool fixed = false;
};

// A `particles.list` array, every number written so that it reads back bit for bit.
inline std::string disk_list(const std::vector<Disk>& disks) {
  std::string out = "[";
  char item[256];
  for (std::size_t k = 0; k < disks.size(); ++k) {
    const Disk& d = disks[k];
    std::snprintf(item, sizeof item,
                  "%s{\"position\": [%.17g, %.17g], \"radius\": %.17g, \"velocity\": [%.17g, %.17g]%s}", k ? ",\n" : "",
                  d.x, d.y, d.r, d.vx, d.vy, d.fixed ? ", \"fixed\": true" : "");
    out += item;
  }
  return out + "]";
}

// The state's alive disks as a list (velocities and spins dropped: a packing handed over at rest).
inline std::vector<Disk> at_rest(const ParticleState& s) {
  std::vector<Disk> out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.alive[i]) out.push_back({s.x[i], s.y[i], s.radius[i], 0.0, 0.0, s.fixed[i] != 0});
  }
  return out;
}

inline double max_speed(const ParticleState& s) {
  double v = 0.0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.mobile(i)) v = std::max(v, std::hypot(s.vx[i], s.vy[i]));
  }
  return v;
}

// The run loop's looks at a simulation (src/app/run/run_loop.cpp, RunLoop and RunLoop::check), for the core-only tests:
// overlaps above the watchdog's limit watched by every step (Simulation::watch_overlaps); a look every
// `check_every` steps, or at once after a step that reported an event (Simulation::event); a look is the departures
// first (a trip for an implausible one) unless the step reported an event, then the removal of the particles
// outside the domain (the watchdog rebased), then the watchdog, which reports the step's event before anything
// else. `trip` keeps the first trip; once tripped, nothing more is looked at.
class Looks {
 public:
  Looks(Simulation& sim, const Scene& scene, Domain domain, double critical_dt)
      : dog_(scene.watchdog, critical_dt), departures_(sim, domain), domain_(domain) {
    sim.watch_overlaps(scene.watchdog.max_overlap_ratio);
  }

  // Call after each step; returns false once tripped.
  bool after_step(Simulation& sim) {
    if (trip_) return false;
    if (!dog_.due(sim.steps()) && !sim.event()) return true;
    return look(sim);
  }

  bool look(Simulation& sim) {
    if (trip_) return false;
    if (!sim.event() && (trip_ = departures_.record(sim))) return false;
    if (!sim.event() && sim.remove_outside(domain_.min, domain_.max) > 0) dog_.rebase();
    trip_ = dog_.check(sim);
    return !trip_;
  }

  const std::optional<WatchdogTrip>& trip() const { return trip_; }
  const Departures& departures() const { return departures_; }
  const Watchdog& watchdog() const { return dog_; }

 private:
  Watchdog dog_;
  Departures departures_;
  Domain domain_;
  std::optional<WatchdogTrip> trip_;
};

// A domain far around everything (the tests that are not about departures).
inline Domain wide_domain() { return Domain{{-1e6, -1e6}, {1e6, 1e6}}; }

}  // namespace debrisbox::hard
