#include "sim/watchdog.h"

#include <cmath>
#include <cstdio>

#include "common/format.h"

namespace debrisbox {

namespace {

std::string where(std::int32_t i, double x, double y, double t) {
  char b[160];
  std::snprintf(b, sizeof b, "particle #%d at (%.4g, %.4g) m, t = %.6g s", i, x, y, t);
  return b;
}

// The partner of a step event: "wall element #k (/geometry/walls/w)" or "particle #j".
std::string partner(const Simulation& sim, const StepEvent& e) {
  if (!e.partner_is_wall) return "particle #" + std::to_string(e.partner);
  const int wall = sim.segments()[static_cast<std::size_t>(e.partner)].wall;
  return "wall element #" + std::to_string(e.partner) + " (/geometry/walls/" + std::to_string(wall) + ")";
}

// A disk through a wall: nothing can be trusted after it. The spring stops a disk of mass m at speed v
// within its radius r (undamped) only if Kn >= m v^2 / r^2.
WatchdogTrip crossing_trip(const Simulation& sim, const StepEvent& e, const std::string& advice) {
  const ParticleState& s = sim.state();
  const auto i = static_cast<std::size_t>(e.particle);
  const double kn = s.mass[i] * e.speed * e.speed / (s.radius[i] * s.radius[i]);
  WatchdogTrip trip{"wall crossed", e.particle, e.x, e.y, e.time, ""};
  trip.message = "watchdog: the centre of " + where(e.particle, e.x, e.y, e.time) + ", moving at " +
                 format_double(e.speed, "%.4g") + " m/s, crossed " + partner(sim, e) +
                 ": it passed through the wall (tunnelling), which the contact spring could not stop within the " +
                 "disk's radius; raise /contact/particle_wall/kn to at least m v^2 / r^2 = " +
                 format_double(kn, "%.3g") + " N/m for this disk, or " + advice;
  return trip;
}

WatchdogTrip pass_through_trip(const Simulation& sim, const StepEvent& e, const std::string& advice) {
  WatchdogTrip trip{"pair crossed", e.particle, e.x, e.y, e.time, ""};
  trip.message = "watchdog: " + where(e.particle, e.x, e.y, e.time) + " and " + partner(sim, e) +
                 " passed through each other at a relative speed of " + format_double(e.speed, "%.4g") +
                 " m/s (their line of centres turned over in one step): the contact spring could not stop them; " +
                 "raise /contact/particle_particle/kn, or " + advice;
  return trip;
}

WatchdogTrip overlap_trip(const Simulation& sim, const StepEvent& e, double limit, const std::string& advice) {
  WatchdogTrip trip{"overlap", e.particle, e.x, e.y, e.time, ""};
  trip.message = "watchdog: overlap of " + format_double(e.ratio, "%.3g") + " of the radius (limit " +
                 format_double(limit, "%.3g") + ", /watchdog/max_overlap_ratio) of " +
                 where(e.particle, e.x, e.y, e.time) + " with " + partner(sim, e) + " at " +
                 format_double(e.speed, "%.4g") + " m/s; the contacts are too soft for the load or the impact " +
                 "speed: raise /contact/.../kn, or " + advice;
  return trip;
}

}  // namespace

Watchdog::Watchdog(const WatchdogSettings& settings, double critical_dt)
    : settings_(settings), critical_dt_(critical_dt) {}

std::optional<WatchdogTrip> Watchdog::check(const Simulation& sim) {
  const ParticleState& s = sim.state();
  const double t = sim.time();
  const std::string advice = "reduce /time/dt (now " + format_double(sim.terms().dt, "%.3g") + " s, critical " +
                             format_double(critical_dt_, "%.3g") + " s) or check the contact stiffness and masses";
  if (const auto& e = sim.event()) {  // seen by the step itself, before this look
    switch (e->kind) {
      case StepEvent::Kind::wall_crossing: return crossing_trip(sim, *e, advice);
      case StepEvent::Kind::pair_crossing: return pass_through_trip(sim, *e, advice);
      case StepEvent::Kind::deep_overlap: break;
    }
    return overlap_trip(sim, *e, settings_.max_overlap_ratio, advice);
  }
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (!s.alive[i]) continue;
    if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i]) || !std::isfinite(s.vx[i]) || !std::isfinite(s.vy[i]) ||
        !std::isfinite(s.omega[i])) {
      WatchdogTrip trip{"non-finite state", static_cast<std::int32_t>(i), s.x[i], s.y[i], t, ""};
      trip.message = "watchdog: non-finite position or velocity of " + where(trip.particle, s.x[i], s.y[i], t) +
                     "; " + advice;
      return trip;
    }
  }
  const ContactMeasure c = sim.measure_contacts();
  if (c.max_overlap_ratio > settings_.max_overlap_ratio) {
    const auto i = static_cast<std::size_t>(c.max_overlap_particle);
    WatchdogTrip trip{"overlap", c.max_overlap_particle, s.x[i], s.y[i], t, ""};
    trip.message = "watchdog: overlap of " + format_double(c.max_overlap_ratio, "%.3g") + " of the radius (limit " +
                   format_double(settings_.max_overlap_ratio, "%.3g") + ", /watchdog/max_overlap_ratio) for " +
                   where(trip.particle, s.x[i], s.y[i], t) + "; the contacts are too soft for the load or the " +
                   "impact speed: raise /contact/.../kn, or " + advice;
    return trip;
  }
  EnergyMeasure e = sim.measure_energy();
  e.elastic = c.elastic_energy;
  const double total = e.total();
  if (!memory_.started) {
    memory_ = {true, total, e.kinetic, e.elastic};
    return std::nullopt;
  }
  // Scale of the energy in play, from the checks passed so far (not from this state: a blow-up must not
  // raise its own threshold): the largest kinetic and elastic energies seen, and a floor of a millimetre's
  // fall of every particle (so a system at rest does not trip on round-off).
  double floor = 0.0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.mobile(i)) floor += s.mass[i];
  }
  floor *= std::hypot(sim.terms().gravity.x, sim.terms().gravity.y) * 1e-3;
  const double scale = std::max({memory_.kinetic_peak, memory_.elastic_peak, floor});
  const double rise = total - memory_.energy_min;
  if (rise > settings_.energy_tolerance * scale) {
    // Point at the fastest particle: where the instability shows first.
    std::size_t fastest = 0;
    double vmax = -1.0;
    for (std::size_t i = 0; i < s.size(); ++i) {
      if (!s.mobile(i)) continue;
      const double v = std::hypot(s.vx[i], s.vy[i]);
      if (v > vmax) {
        vmax = v;
        fastest = i;
      }
    }
    WatchdogTrip trip{"energy rise", static_cast<std::int32_t>(fastest), s.x[fastest], s.y[fastest], t, ""};
    trip.message = "watchdog: total mechanical energy rose by " + format_double(rise, "%.3g") + " J/m (" +
                   format_double(100.0 * rise / scale, "%.3g") + " % of its scale, limit " +
                   format_double(100.0 * settings_.energy_tolerance, "%.3g") + " %) with no source; fastest is " +
                   where(trip.particle, trip.x, trip.y, t) + " at " + format_double(vmax, "%.3g") + " m/s; " + advice;
    return trip;
  }
  memory_.energy_min = std::min(memory_.energy_min, total);
  memory_.kinetic_peak = std::max(memory_.kinetic_peak, e.kinetic);
  memory_.elastic_peak = std::max(memory_.elastic_peak, e.elastic);
  return std::nullopt;
}

}  // namespace debrisbox
