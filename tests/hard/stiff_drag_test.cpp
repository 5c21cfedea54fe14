// Hard case 4: a stiff water drag (CD in the thousands, high speed). The explicit term k v|v| changes a pair's
// relative velocity by k v^2 dt w in a step (w the pair's inverse effective mass); once k |v| dt w > 1 it
// reverses the motion and beyond 2 it amplifies it: two disks meeting at 20 m/s with CD 5000 used to leave at
// ~300 m/s, "removed" from the domain, watchdog ok, exit 0. The step now limits the drag to what stops the
// relative motion in one step (model/contact_law.h, water_drag_limited). Checked: the relative velocity never
// reverses and never grows under drag alone, and the total energy never rises, step by step.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "model/contact_law.h"
#include "physics/physics_fixture.h"

namespace debrisbox {
namespace {

// Two disks of r = 0.3 m, i below j, approaching along y inside a water film of `gap` metres.
std::string film_pair(double cd, double speed, double gap, const std::string& gravity) {
  return R"({"gravity": )" + gravity + R"(,
    "particles": {"list": [{"position": [0, 0], "radius": 0.3},
                           {"position": [0, 0.64], "radius": 0.3, "velocity": [0, )" + std::to_string(-speed) + R"(]}]},
    "contact": {"particle_particle": {"kn": 9e6, "ks": 3e6, "mu": 0.1, "eta_n": 2e3, "eta_s": 1e3}},
    "water": {"density": 1500, "gap": )" + std::to_string(gap) + R"(, "drag_coefficients": [{"cd": )" +
         std::to_string(cd) + R"(}]},
    "time": {"dt": 2.5e-4, "end": 1, "output_interval": 0.01}})";
}

double total_energy(const Simulation& sim) {
  EnergyMeasure e = sim.measure_energy();
  e.elastic = sim.measure_contacts().elastic_energy;
  return e.total();
}

TEST(StiffDrag, RelativeVelocityNeverReversesOrGrowsInTheFilm) {
  // No gravity: the drag is the only force until the disks touch (0.04 m apart, film 0.05 m).
  auto sim = testing::make_simulation(film_pair(5000, 20, 0.05, "[0, 0]"));
  const ParticleState& s = sim->state();
  // k |v| dt w = (5000 * 0.6 * 1500 / 2) * 20 * 2.5e-4 * (2 / 706.9) = 32: the explicit term would reverse
  // the approach 31 times over in the first step.
  double previous = s.vy[1] - s.vy[0];
  ASSERT_EQ(previous, -20.0);
  for (int step = 0; step < 400; ++step) {
    sim->step();
    const double v = s.vy[1] - s.vy[0];
    const bool touching = (s.y[1] - s.y[0]) < 0.6;
    if (!touching) {
      EXPECT_LE(std::abs(v), std::abs(previous) + 1e-12) << "step " << step;
      EXPECT_FALSE(v * previous < 0.0) << "reversed at step " << step << ": " << previous << " -> " << v;
    }
    previous = v;
  }
  EXPECT_GT(s.y[1] - s.y[0], 0.6 - 1e-9) << "stopped in the film, before touching";
}

TEST(StiffDrag, TheIssuesCaseKeepsItsEnergyAndItsDisks) {
  // The issue's case: on a floor, the upper disk falling onto the lower at 20 m/s, CD 5000, gravity on.
  const std::string json = R"({"gravity": [0, -9.81],
    "particles": {"list": [{"position": [0, 0.3], "radius": 0.3},
                           {"position": [0, 0.95], "radius": 0.3, "velocity": [0, -20]}]},
    "geometry": {"walls": [{"name": "floor", "points": [[-5, 0], [5, 0]]}]},
    "contact": {"particle_particle": {"kn": 9e6, "ks": 3e6, "mu": 0.1, "eta_n": 2e3, "eta_s": 1e3},
                "particle_wall": {"kn": 9e6, "ks": 3e6, "mu": 0.1, "restitution": 0.05}},
    "water": {"density": 1500, "gap": 0.02, "drag_coefficients": [{"cd": 5000}]},
    "time": {"dt": 2.5e-4, "end": 1, "output_interval": 0.01}})";
  auto sim = testing::make_simulation(json);
  const ParticleState& s = sim->state();
  const double e0 = total_energy(*sim);
  double lowest = e0, worst_rise = 0.0, fastest = 0.0;
  for (int step = 0; step < 2000; ++step) {  // 0.5 s
    sim->step();
    const double e = total_energy(*sim);
    worst_rise = std::max(worst_rise, e - lowest);
    lowest = std::min(lowest, e);
    for (int i = 0; i < 2; ++i) fastest = std::max(fastest, std::hypot(s.vx[i], s.vy[i]));
  }
  // The leapfrog's energy wobbles by O(dt^2) of the elastic energy in play; 0.1 % of the initial kinetic
  // energy (141 kJ/m) bounds it with room. The explicit drag gained a factor ~200 here.
  EXPECT_LT(worst_rise, 1e-3 * e0 + 1.0) << "the total energy rose";
  // Nothing faster than the impact plus a free fall from the top of the scene (0.95 m).
  EXPECT_LE(fastest, std::sqrt(20.0 * 20.0 + 2 * 9.81 * 0.95)) << "nothing leaves faster than the impact";
  EXPECT_LT(std::abs(s.y[0] - 0.3), 0.05);
  EXPECT_LT(std::abs(s.y[1] - 0.9), 0.05) << "the pair ends stacked on the floor";
}

TEST(StiffDrag, TheLimitIsTheExplicitTermWhereThatDoesNotOvershoot) {
  // Below k |v| dt w = 1 the limited drag is the explicit term bit for bit (so the paper scenes are
  // unchanged); above it, exactly the force that stops v in one step.
  const double k = 315.0, dt = 2.5e-4, w = 2.0 / 706.858;
  for (double v : {-40.0, -20.0, -1.0, 0.0, 0.3, 25.0}) {
    EXPECT_EQ(water_drag_limited(k, v, w, dt), water_drag(k, v)) << v;
  }
  const double v = 10.0, k_stiff = 1e7;
  EXPECT_DOUBLE_EQ(water_drag_limited(k_stiff, v, w, dt) * dt * w, -v);
}

}  // namespace
}  // namespace debrisbox
