// The scenes `debrisbox bench` times (src/app/bench/bench_scenes.h): the box as a scene file would give it (walls,
// the Table 1 law, water when asked), the settled pile at rest inside its box, the pile's straight walls past its
// domain with one law for every contact, and the flow over a bed of fixed disks long enough for its front.
#include "app/bench/bench_scenes.h"

#include <gtest/gtest.h>

#include <cmath>

#include "model/scene_particles.h"
#include "scene/load_scene.h"

namespace debrisbox {
namespace {

TEST(BenchScenes, TheBoxIsALoadableSceneWithTheTableOneLaw) {
  const Scene s = load_scene_text(box_scene_json({30, 4.0, 3.0, 48.0, false}), "bench.json");
  EXPECT_EQ(s.name, "bench");
  EXPECT_EQ(s.particles.generator->count, 30);
  EXPECT_EQ(s.particles.generator->region_max.x, 4.0);
  ASSERT_EQ(s.walls.size(), 2u);
  EXPECT_EQ(s.walls[0].points.back().x, 48.0) << "the floor, the collapse's run-out";
  EXPECT_EQ(s.walls[1].name, "gate");
  EXPECT_EQ(s.walls[1].points[0].x, 4.0);
  EXPECT_EQ(s.particle_particle.kn, 9e6);
  EXPECT_EQ(s.time.dt, kBenchDt);
  EXPECT_FALSE(s.water);
  const Scene wet = load_scene_text(box_scene_json({30, 4.0, 3.0, 48.0, true}), "bench.json");
  ASSERT_TRUE(wet.water);
  EXPECT_EQ(wet.water->drag.size(), 3u);
}

TEST(BenchScenes, ThePileIsSettledAtRestInsideItsBox) {
  const BenchSetup b = settle_box(20);
  ASSERT_EQ(b.settled.size(), 20u);
  // n x 0.39 m^2 in a block twice as wide as high.
  EXPECT_NEAR(b.width, std::sqrt(2.0 * 20 * 0.39), 1e-12);
  for (std::size_t i = 0; i < 20; ++i) {
    EXPECT_EQ(b.settled.vx[i], 0.0);
    EXPECT_EQ(b.settled.omega[i], 0.0);
    EXPECT_GT(b.settled.x[i] - b.settled.radius[i], -0.1 * b.settled.radius[i]) << i;
    EXPECT_LT(b.settled.x[i] + b.settled.radius[i], b.width + 0.1 * b.settled.radius[i]) << i;
    EXPECT_LT(b.settled.y[i], b.height) << "fallen from the loose block";
  }
}

TEST(BenchScenes, ThePilesWallsRunPastItsDomainWithTheDisksOwnLaw) {
  const BenchSetup b = settle_box(20);
  const Scene s = load_scene_text(pile_box_json(b, 0.5), "pile.json");
  ASSERT_EQ(s.walls.size(), 3u);
  EXPECT_EQ(s.walls[1].points[0].x, -3.0);
  EXPECT_LT(s.walls[0].points[0].y, s.domain->min.y) << "past the domain";
  EXPECT_EQ(s.particle_wall.damping, InteractionClass::Damping::coefficients);
  EXPECT_EQ(s.particle_wall.eta_n, s.particle_particle.eta_n);
  EXPECT_EQ(s.time.end, 0.5);
  EXPECT_EQ(s.particles.generator->count, 20);
}

TEST(BenchScenes, TheFlowRunsOverABedOfFixedDisksOnATiltedGravity) {
  const Scene s = load_scene_text(bed_flow_json(40, 2.0, 3.0), "flow.json");
  EXPECT_TRUE(s.walls.empty()) << "no polyline: LAMMPS runs it exactly";
  EXPECT_NEAR(s.gravity.x, 9.81 * 0.5, 1e-12);
  EXPECT_NEAR(s.gravity.y, -9.81 * std::cos(M_PI / 6), 1e-12);
  const ParticleState p = initial_state(s);
  std::size_t fixed = 0;
  double bed_end = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.fixed[i]) {
      ++fixed;
      bed_end = std::max(bed_end, p.x[i]);
      EXPECT_EQ(p.radius[i], 0.25);
    }
  }
  EXPECT_EQ(p.size() - fixed, 40u);
  // The block (1.9 x 0.39 x 40 / 10 = 2.96 m long) plus a frictionless slide's 1/2 g sin 30 t^2 over 2 s, plus 10 m.
  EXPECT_GT(bed_end, 2.964 + 0.5 * 9.81 * 0.5 * 4.0 + 10.0 - 0.5);
}

}  // namespace
}  // namespace debrisbox
