#include "sim/departures.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "common/format.h"

namespace debrisbox {

namespace {

bool outside(const Domain& d, double x, double y) { return x < d.min.x || x > d.max.x || y < d.min.y || y > d.max.y; }

// The largest g.x over the domain's corners: where the potential -m g.x is lowest inside the domain.
double lowest_corner(Vec2d g, const Domain& d) {
  double lowest = -std::numeric_limits<double>::infinity();
  for (const Vec2d c : {d.min, d.max, Vec2d{d.min.x, d.max.y}, Vec2d{d.max.x, d.min.y}}) {
    lowest = std::max(lowest, g.x * c.x + g.y * c.y);
  }
  return lowest;
}

// Kinetic and elastic energy now, plus what gravity can still give every mobile particle down to the
// domain's lowest corner.
double available_energy(const Simulation& sim, const Domain& d) {
  const ParticleState& s = sim.state();
  const Vec2d g = sim.terms().gravity;
  const double lowest = lowest_corner(g, d);
  EnergyMeasure e = sim.measure_energy();
  double fall = 0.0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.mobile(i)) fall += s.mass[i] * std::max(0.0, lowest - (g.x * s.x[i] + g.y * s.y[i]));
  }
  return e.kinetic + sim.measure_contacts().elastic_energy + fall;
}

}  // namespace

Departures::Departures(const Simulation& sim, Domain domain)
    : domain_(domain), energy_(available_energy(sim, domain)) {}

std::optional<WatchdogTrip> Departures::record(const Simulation& sim) {
  const ParticleState& s = sim.state();
  const Vec2d g = sim.terms().gravity;
  const double lowest = lowest_corner(g, domain_);
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (!s.alive[i] || !outside(domain_, s.x[i], s.y[i])) continue;
    const double v2 = s.vx[i] * s.vx[i] + s.vy[i] * s.vy[i];
    const Departure d{static_cast<std::int32_t>(i), sim.time(), s.x[i], s.y[i], std::sqrt(v2)};
    // The particle is seen outside only at the next look, up to check_every steps after it left: by then
    // gravity may have done work on it beyond the domain's lowest corner too (a disk falling out through the
    // bottom), g.x - lowest per unit mass, which E does not hold.
    const double beyond = std::max(0.0, g.x * s.x[i] + g.y * s.y[i] - lowest);
    // A relative 1e-9 for rounding: a lone disk flying out with its whole energy sits at the bound.
    const double bound2 = s.mass[i] > 0.0 ? 2.0 * (energy_ / s.mass[i] + beyond) * (1.0 + 1e-9) : 0.0;
    if (!s.fixed[i] && v2 > bound2) {
      WatchdogTrip trip{"implausible departure", d.particle, d.x, d.y, d.time, ""};
      trip.message = "watchdog: particle #" + std::to_string(i) + " left the domain at (" + format_double(d.x, "%.4g") +
                     ", " + format_double(d.y, "%.4g") + ") m, t = " + format_double(d.time) + " s, at " +
                     format_double(d.speed, "%.4g") + " m/s, faster than all the energy of the scene could make it (" +
                     format_double(std::sqrt(bound2), "%.4g") +
                     " m/s): a numerical blow-up, not a departure; reduce /time/dt, or look for a term too stiff for "
                     "it (check the scene with `debrisbox check`)";
      return trip;
    }
    list_.push_back(d);
  }
  return std::nullopt;
}

void Departures::save(BinaryWriter& out) const {
  out.f64(energy_);
  out.u64(list_.size());
  for (const Departure& d : list_) {
    out.i32(d.particle);
    for (double v : {d.time, d.x, d.y, d.speed}) out.f64(v);
  }
}

void Departures::restore(BinaryReader& in) {
  energy_ = in.f64();
  const std::uint64_t n = in.u64();
  if (n > in.remaining() / 36) throw std::runtime_error("departures: corrupt count");
  list_.resize(static_cast<std::size_t>(n));
  for (Departure& d : list_) {
    d.particle = in.i32();
    for (double* v : {&d.time, &d.x, &d.y, &d.speed}) *v = in.f64();
  }
}

}  // namespace debrisbox
