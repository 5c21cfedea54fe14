// The contact network (src/sim/contact_network.h): touching counts per disk with wall contacts, and the pair
// links with the law's normal force for the state, only when asked for.
#include "sim/contact_network.h"

#include <gtest/gtest.h>

#include <cmath>

#include "model/scene_particles.h"
#include "scene/load_scene.h"

namespace debrisbox {
namespace {

// Three disks in a row on a floor: #0 and #1 overlap by 0.01 m, #2 stands apart; #0 and #2 rest on the floor
// with an overlap, #1 a little above it.
Scene row_on_floor() {
  return load_scene_text(R"({
    "gravity": [0, 0],
    "particles": {"overlaps": "accept", "list": [{"position": [0, 0.49], "radius": 0.5},
                                                 {"position": [0.99, 0.6], "radius": 0.5, "velocity": [-0.2, 0]},
                                                 {"position": [5, 0.49], "radius": 0.5}]},
    "geometry": {"walls": [{"name": "floor", "points": [[-3, 0], [8, 0]]}]},
    "contact": {"particle_particle": {"kn": 1e6, "ks": 5e5, "mu": 0.5, "eta_n": 100, "eta_s": 10},
                "particle_wall": {"kn": 1e6, "ks": 5e5, "mu": 0.5, "eta_n": 100, "eta_s": 10}},
    "time": {"dt": 1e-4, "end": 1}})",
                         "row.json");
}

TEST(ContactNetwork, CountsTouchingPairsAndWallsPerDisk) {
  const Scene scene = row_on_floor();
  auto sim = make_simulation(scene, initial_state(scene));
  sim->step();
  const ContactNetwork net = measure_contact_network(*sim, false);
  ASSERT_EQ(net.touching.size(), 3u);
  EXPECT_EQ(net.touching[0], 2);  // #1 and the floor
  EXPECT_EQ(net.touching[1], 1);  // #0
  EXPECT_EQ(net.touching[2], 1);  // the floor
  EXPECT_TRUE(net.links.empty()) << "links only when asked for";
  EXPECT_EQ(sim->measure_contacts().touching, 3);
}

TEST(ContactNetwork, ALinkCarriesTheLawsNormalForceForTheState) {
  for (const VelocityScheme scheme : {VelocityScheme::lagged, VelocityScheme::semi_implicit}) {
    Scene scene = row_on_floor();
    scene.integration.scheme = scheme;
    auto sim = make_simulation(scene, initial_state(scene));
    sim->step();
    sim->step();
    const ContactNetwork net = measure_contact_network(*sim, true);
    ASSERT_EQ(net.links.size(), 1u);
    EXPECT_EQ(net.links[0].i, 0);
    EXPECT_EQ(net.links[0].j, 1);
    const ParticleState& s = sim->state();
    const double dx = s.x[1] - s.x[0], dy = s.y[1] - s.y[0], d = std::hypot(dx, dy);
    // The velocity the next step's dashpot takes: v(t - dt/2) under the lagged scheme; under the semi-implicit one
    // the velocity half a step on, less this contact's last force's share of it, plus its spring's now, over
    // 1 + h w eta (model/contact_law.h; eta = 100 N s/m, kn = 1e6 N/m).
    const std::vector<double>&ux = sim->step_vx(), &uy = sim->step_vy();
    double vn = ((ux[1] - ux[0]) * dx + (uy[1] - uy[0]) * dy) / d;
    if (scheme == VelocityScheme::semi_implicit) {
      ASSERT_EQ(sim->pair_history().size(), 1u);
      const double hw = 0.5 * scene.time.dt * (s.inv_mass[0] + s.inv_mass[1]);
      vn = (vn + hw * (1e6 * (1.0 - d) - sim->pair_history()[0].fn)) / (1.0 + hw * 100.0);
    } else {
      EXPECT_EQ(ux, s.vx);
    }
    EXPECT_LT(vn, 0.0) << "approaching: the dashpot adds to the spring";
    EXPECT_NEAR(net.links[0].normal_force, 1e6 * (1.0 - d) - 100.0 * vn, 1e-9 * 1e4) << (scheme == VelocityScheme::lagged ? "lagged" : "semi_implicit");
  }
}

}  // namespace
}  // namespace debrisbox
