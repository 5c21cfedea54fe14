// Hard case 6: a static pile of 1000 disks held for 1e5 steps. Creep is what a long run of a pile at rest can show
// when the integration or the contact law leaks: a Cundall-Strack contact at its friction limit has no restoring
// stiffness, so any systematic force error (the history, the wall-element joints, the order of accumulation) makes
// it slide a little every step, and the pile sinks or spreads while the energy stays flat.
// The pile: 1000 log-normal disks (r 0.15-0.3 m) dropped into a 12 m box and settled for 30 s with global damping;
// then held for 1e5 steps (100 s) in a scene without global damping (contact dashpots only, as the paper's flows),
// continuing the same state and contact histories. Table 1's friction mu = 0.1 and Ks = Kn / 3, so that many
// contacts sit at their friction limit; Kn = 2e6 N/m (softer than Table 1's 9e6, bottom overlaps ~0.48 r) so that
// dt = 1e-3 s is 0.08 dt_c and the 1e8 particle-steps take ~8 s in Release on the 2-core machine.
// Asserted:
//  - settled: kinetic energy below 1e-12 J/m at the hand-over, and some contacts within 1 % of their friction limit
//    (the case is the creep-prone one);
//  - over the 1e5 steps no disk moves by more than 1 um from where it was after settling (creep). 1 um is 1e-3 of
//    the smallest slip that shifts a contact's load, mu Fn / Ks = 0.3 overlap (~3 mm for a 1 cm overlap); measured
//    when written: 1.9e-12 m, a linear round-off drift;
//  - the total mechanical energy (looked at every 100 steps) never rises above its running minimum by more than
//    1e-12 of the gravitational energy: the rounding of sums of 1000 terms (n eps = 1.1e-13 of the sum) with a
//    margin of ten; a rise is a numerical source, since every term besides gravity and springs dissipates;
//  - the watchdog (default settings) never trips.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "hard_fixture.h"

namespace debrisbox {
namespace {

constexpr double kKn = 2e6, kKs = 6.7e5, kMu = 0.1;

std::string pile_scene(bool damped) {
  return R"({"name": "static_pile",
    "particles": {"generator": {"region": {"min": [0.3, 0.3], "max": [11.7, 30]}, "count": 1000,
      "median_radius": 0.2, "sigma": 0.25, "min_radius": 0.15, "max_radius": 0.3, "seed": 5}},
    "geometry": {"walls": [{"name": "box", "points": [[0, 32], [0, 0], [12, 0], [12, 32]], "element_length": 1.0}]},
    "contact": {"particle_particle": {"kn": 2e6, "ks": 6.7e5, "mu": 0.1, "restitution": 0.3},
                "particle_wall": {"kn": 2e6, "ks": 6.7e5, "mu": 0.1, "restitution": 0.05}},)" +
         std::string(damped ? R"("damping": {"translational": 2000, "rotational": 100},)" : "") + R"(
    "time": {"dt": 1e-3, "end": 200, "output_interval": 0.05}})";
}

TEST(HardStaticPile, AThousandDisksHeldForAHundredThousandStepsDoNotCreep) {
  const Scene settle_scene = load_scene_text(pile_scene(true), "static_pile.json");
  auto settling = debrisbox::make_simulation(settle_scene, initial_state(settle_scene));
  while (settling->steps() < 30000) settling->step();
  ASSERT_LT(hard::kinetic_energy(*settling), 1e-12) << "not settled after 30 s";

  // Contacts at their friction limit (at rest fn = Kn overlap, the dashpots idle): where creep would begin. Measured
  // when written: 628 of the 2329 touching pairs carry more than 0.9 of mu Fn, the closest 0.99998 of it.
  const ParticleState& p = settling->state();
  int at_limit = 0;
  for (const PairHistory& h : settling->pair_history()) {
    const auto i = static_cast<std::size_t>(h.i), j = static_cast<std::size_t>(h.j);
    const double overlap = p.radius[i] + p.radius[j] - std::hypot(p.x[j] - p.x[i], p.y[j] - p.y[i]);
    if (overlap > 0.0 && kKs * std::abs(h.shear) >= 0.99 * kMu * kKn * overlap) ++at_limit;
  }
  EXPECT_GT(at_limit, 0) << "no contact within 1 % of its friction limit: the case would not be the creep-prone one";

  const Scene hold_scene = load_scene_text(pile_scene(false), "static_pile.json");
  auto sim = debrisbox::make_simulation(hold_scene, settling->state(), settling->time(), settling->steps());
  sim->restore_history(settling->pair_history(), settling->wall_history());
  sim->restore_step_velocity(settling->step_vx(), settling->step_vy(), settling->step_omega());
  const ParticleState start = sim->state();
  const ParticleState& s = sim->state();
  hard::Looks looks(*sim, hold_scene, hard::wide_domain(), 1.0);
  ASSERT_TRUE(looks.look(*sim));

  const double gravitational = std::abs(sim->measure_energy().potential);
  double lowest = hard::total_energy(*sim), worst_rise = 0.0, creep = 0.0;
  for (int k = 1; k <= 100000; ++k) {
    sim->step();
    ASSERT_TRUE(looks.after_step(*sim)) << looks.trip()->message;
    if (k % 100 == 0) {
      const double e = hard::total_energy(*sim);
      worst_rise = std::max(worst_rise, e - lowest);
      lowest = std::min(lowest, e);
    }
    if (k % 10000 == 0) {
      for (std::size_t i = 0; i < s.size(); ++i) {
        creep = std::max(creep, std::hypot(s.x[i] - start.x[i], s.y[i] - start.y[i]));
      }
    }
  }
  EXPECT_EQ(sim->alive_count(), 1000);
  EXPECT_LT(creep, 1e-6) << "m, the largest displacement of any disk from its settled position";
  EXPECT_LE(worst_rise, 1e-12 * gravitational) << "J/m (gravitational energy " << gravitational << " J/m)";
}

}  // namespace
}  // namespace debrisbox
