// Demo 7, hitting a wall (docs/demos/hitting_a_wall.md): 300 disks run 50 m down a wet 30-degree slope into a
// world-vertical 30 m wall that records its forces. The lesson's numbers are the wall's peak normal force and its
// time-averaged normal force after the impact, each over the hydrodynamic design estimate F = rho v^2 h of the
// flow's dense core 15 m upstream (the wall probe's, summary.json analysis.wall_design_estimates.wall, which
// the measure reads).
//
// The bounds are physical, not fitted. F is a steady momentum flux: the force that stops a uniform stream of
// density rho, speed v and depth h. The grains arrive in blows, so the largest per-step force exceeds it:
// peak / F > 1 (the paper scenes here give 13-17). Averaged after the impact, the wall carries the stopped
// flow's momentum while it arrives and then the weight of the deposit banked against it, both of order
// rho v^2 h for a flow whose depth and run-up are a few metres: mean / F between 0.3 and 3 (an order of magnitude
// around 1). Measured (this scene, t to 8 s): peak / F = 3.23, mean / F = 1.48, F = 1.08 MN/m (v 13.9 m/s,
// h 3.65 m, c 0.53).
#include "demo_fixture.h"

namespace debrisbox::testing {
namespace {

TEST(DemoHittingAWall, ThePeakExceedsTheDesignLoadAndTheMeanIsOfItsOrder) {
  const ScratchDir dir("demo-hitting-a-wall");
  const DemoRun run = run_demo(dir, "hitting_a_wall");
  ASSERT_EQ(run.status, 0) << run.err;
  const nlohmann::json& m = run.measured();
  ASSERT_TRUE(m.at("value").is_number()) << m.dump(1);
  const nlohmann::json& e = run.summary.at("analysis").at("wall_design_estimates").at("wall");
  EXPECT_EQ(m.at("value").get<double>(), e.at("peak_to_design").get<double>());  // read, not recomputed
  const double peak = m.at("value").get<double>();
  const double mean = m.at("mean_after_impact_to_design").get<double>();
  const nlohmann::json& d = m.at("design_estimate");
  std::printf("F = %.3g N/m (v %.3g m/s, h %.3g m, c %.3g); peak / F = %.3f, mean after impact / F = %.3f\n",
              d.at("design_force_N_per_m").get<double>(), d.at("upstream_velocity_m_per_s").get<double>(),
              d.at("upstream_depth_m").get<double>(), d.at("solid_fraction").get<double>(), peak, mean);
  EXPECT_GT(d.at("upstream_depth_m").get<double>(), 0.5);  // a dense core, not a few thrown grains
  EXPECT_GT(peak, 1.0);
  EXPECT_GT(mean, 0.3);
  EXPECT_LT(mean, 3.0);
}

}  // namespace
}  // namespace debrisbox::testing
