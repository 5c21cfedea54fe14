// The optional rolling-resistance term (contact.<class>.rolling_resistance = mu_r) against its closed forms.
// The torque on a touching disk is mu_r R fn against its relative rotation, R = r for a wall and
// r_i r_j / (r_i + r_j) for a pair (model/contact_law.h). With the contact point at the lever l = r - d/2
// (d the overlap, fn = kn d) and a disk of I = m r^2 / 2:
//   spinning in place, no friction:  I dw/dt = -mu_r R fn, so w falls linearly to 0 and stays there;
//   rolling on a level wall:         a = -mu_r (r / l) g / (1 + I / (m l^2))  (= -(2/3) mu_r g for l = r);
//   rolling down an incline:         a = g (sin θ - mu_r (r / l) cos θ) / (1 + I / (m l^2));
//   held on an incline:              when tan θ < mu_r r / l (and mu >= tan θ), a = 0.
// Accelerations are least-squares slopes of the velocity over a window after the contact transient.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "common/line_fit.h"
#include "physics_fixture.h"

namespace debrisbox {
namespace {

constexpr double kG = 9.81, kR = 0.3, kKn = 9e6, kDensity = 2500.0;
const double kMass = kDensity * M_PI * kR * kR;

// The least-squares slope of v against t (the one line fit, common/line_fit.h).
double slope_of(const std::vector<double>& t, const std::vector<double>& v) { return fit_line(t, v).slope; }

// One disk of radius kR resting (at its static overlap) on a straight wall through the origin at angle
// theta below the x axis, with gravity -g y; initial velocity v0 down the wall and spin w0.
std::unique_ptr<Simulation> disk_on_wall(double theta, double mu, double mu_r, double v0, double w0, double dt) {
  const double ux = std::cos(theta), uy = -std::sin(theta);
  const double nx = -uy, ny = ux;
  const double overlap = kMass * kG * std::cos(theta) / kKn;
  const double px = 2.0 * ux + (kR - overlap) * nx, py = 2.0 * uy + (kR - overlap) * ny;
  char json[2048];
  std::snprintf(json, sizeof json, R"({
    "particles": {"list": [{"position": [%.17g, %.17g], "radius": %g, "velocity": [%.17g, %.17g],
                            "angular_velocity": %.17g}]},
    "geometry": {"walls": [{"name": "bed", "points": [[-10, %.17g], [%.17g, %.17g]], "element_length": 1000}]},
    "contact": {"particle_particle": {"kn": 9e6, "ks": 3e6, "mu": %g, "restitution": 0.05},
                "particle_wall": {"kn": %g, "ks": 3e6, "mu": %g, "restitution": 0.05, "rolling_resistance": %g}},
    "time": {"dt": %g, "end": 10, "output_interval": 0.01}})",
                px, py, kR, v0 * ux, v0 * uy, w0, -10.0 * uy / ux, 60.0 * ux, 60.0 * uy, mu, kKn, mu, mu_r, dt);
  return testing::make_simulation(json);
}

struct Track {
  std::vector<double> t, v, w;
};

Track run(Simulation& sim, double theta, double until, double from) {
  const double ux = std::cos(theta), uy = -std::sin(theta);
  Track tr;
  const ParticleState& s = sim.state();
  while (sim.time() < until - 1e-9) {
    sim.step();
    if (sim.time() >= from - 1e-9) {
      tr.t.push_back(sim.time());
      tr.v.push_back(s.vx[0] * ux + s.vy[0] * uy);
      tr.w.push_back(s.omega[0]);
    }
  }
  return tr;
}

// The lever l = r - d/2 at the static overlap d = m g cos θ / kn, and the closed-form acceleration.
double rolling_acceleration(double theta, double mu_r) {
  const double lever = kR - 0.5 * kMass * kG * std::cos(theta) / kKn;
  const double inertia = 0.5 * kMass * kR * kR;
  return kG * (std::sin(theta) - mu_r * (kR / lever) * std::cos(theta)) / (1.0 + inertia / (kMass * lever * lever));
}

TEST(RollingResistance, DiskRollsDownAnInclineAtTheReducedAcceleration) {
  const double theta = 30.0 * M_PI / 180.0;
  for (double mu_r : {0.0, 0.1, 0.3}) {
    auto sim = disk_on_wall(theta, 0.8, mu_r, 0.0, 0.0, 1e-4);
    const Track tr = run(*sim, theta, 1.2, 0.2);
    const double want = rolling_acceleration(theta, mu_r);
    EXPECT_NEAR(slope_of(tr.t, tr.v), want, 0.01 * want) << "mu_r = " << mu_r;
    EXPECT_NEAR(-slope_of(tr.t, tr.w) * kR, want, 0.01 * want) << "mu_r = " << mu_r;  // rolling: alpha r = a
  }
}

// Held, up to the cap's creep: each step the cap cancels the spin it sees, and the friction torque l m g sin θ
// (static friction carries gravity's pull) adds dt l m g sin θ / I again before the next, so the disk rolls on at
// v = l^2 m g sin θ dt / I = 2 g sin θ dt (l ≈ r): first order in dt, 1 mm/s here, against the 3.3 m/s^2 it
// would roll off with free of rolling resistance.
TEST(RollingResistance, DiskStaysOnAnInclineLessSteepThanItsResistanceUpToTheCapsCreep) {
  const double theta = 30.0 * M_PI / 180.0;  // tan θ = 0.577 < mu_r = 0.7
  for (double dt : {1e-4, 0.5e-4}) {
    auto sim = disk_on_wall(theta, 0.8, 0.7, 0.0, 0.0, dt);
    run(*sim, theta, 1.0, 0.0);  // the shear spring takes up gravity's pull (about 1 mm)
    const double x1 = sim->state().x[0], y1 = sim->state().y[0];
    const Track tr = run(*sim, theta, 2.0, 1.0);
    const double creep = std::hypot(sim->state().x[0] - x1, sim->state().y[0] - y1);  // over 1 s
    const double want = 2.0 * kG * std::sin(theta) * dt;
    EXPECT_NEAR(creep, want, 0.05 * want) << "dt = " << dt;
    EXPECT_NEAR(slope_of(tr.t, tr.v), 0.0, 1e-4) << "dt = " << dt;  // steady: no acceleration
  }
}

TEST(RollingResistance, DiskRollingOnLevelGroundStopsWhereTheClosedFormSays) {
  const double v0 = 2.0, mu_r = 0.1;
  const double lever = kR - 0.5 * kMass * kG / kKn;
  auto sim = disk_on_wall(0.0, 0.5, mu_r, v0, -v0 / lever, 1e-4);
  sim->begin_ledger();
  const double x0 = sim->state().x[0];
  const Track tr = run(*sim, 0.0, 1.5, 0.2);
  const double want = rolling_acceleration(0.0, mu_r);  // negative: a deceleration of ~(2/3) mu_r g
  EXPECT_NEAR(slope_of(tr.t, tr.v), want, 0.01 * std::abs(want));
  run(*sim, 0.0, 6.0, 0.0);  // it stops at v0 / |a| = 3.1 s
  const double stop = v0 * v0 / (2.0 * std::abs(want));
  EXPECT_NEAR(sim->state().x[0] - x0, stop, 0.01 * stop);
  EXPECT_LT(std::abs(sim->state().vx[0]), 1e-3);  // at rest, not rocking
  // The ledger: the kinetic energy went into the rolling torque (friction and dashpots take almost nothing from
  // a disk that rolls without slip), and the books close.
  const EnergyLedger& l = sim->ledger();
  const double ke0 = 0.5 * kMass * v0 * v0 + 0.5 * (0.5 * kMass * kR * kR) * (v0 / lever) * (v0 / lever);
  EXPECT_NEAR(l.rolling_resistance, ke0, 0.02 * ke0);
  EXPECT_LT(std::abs(l.residual(sim->measure_energy().kinetic, sim->measure_contacts().elastic_energy)), 0.01 * ke0);
}

// A pair: a disk balanced on top of a fixed disk of the same radius, spinning, with neither friction nor a
// tangential spring: only the rolling torque mu_r (r/2) m g acts on its spin, with R = r r / (r + r) = r/2.
TEST(RollingResistance, SpinOnAFixedDiskDecaysLinearlyWithThePairsRollingRadius) {
  const double mu_r = 0.2, w0 = 3.0, dt = 1e-4;
  char json[2048];
  std::snprintf(json, sizeof json, R"({
    "particles": {"list": [{"position": [0, 0], "radius": %g, "fixed": true},
                           {"position": [0, %.17g], "radius": %g, "angular_velocity": %g}]},
    "contact": {"particle_particle": {"kn": %g, "ks": 0, "mu": 0, "eta_n": 1e5, "eta_s": 0, "rolling_resistance": %g},
                "particle_wall": {"kn": 9e6, "ks": 0, "mu": 0, "eta_n": 0, "eta_s": 0}},
    "time": {"dt": %g, "end": 10, "output_interval": 0.01}})",
                kR, 2.0 * kR, kR, w0, kKn, mu_r, dt);  // touching; it settles within ~10 ms (eta_n: zeta 0.6)
  auto sim = testing::make_simulation(json);
  const double alpha = mu_r * 0.5 * kR * kMass * kG / (0.5 * kMass * kR * kR);  // = mu_r g / r
  std::vector<double> t, w;
  while (sim->time() < 0.8 * w0 / alpha) {
    sim->step();
    if (sim->time() < 0.05) continue;
    t.push_back(sim->time());
    w.push_back(sim->state().omega[1]);
  }
  EXPECT_NEAR(-slope_of(t, w), alpha, 0.005 * alpha);
  while (sim->time() < 1.5 * w0 / alpha) sim->step();
  EXPECT_LT(std::abs(sim->state().omega[1]), alpha * dt * 2.0);  // stopped, within a step's worth
  const double spin_energy = 0.5 * (0.5 * kMass * kR * kR) * w0 * w0;
  EXPECT_NEAR(sim->ledger().rolling_resistance, spin_energy, 1e-3 * spin_energy);
}

}  // namespace
}  // namespace debrisbox
