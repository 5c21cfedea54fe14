// The design estimate beside a wall probe (src/observers/wall_load_estimate.h): a dense layer two disks deep
// (square packing, solid fraction pi/4) moving at v in the section 15 m upstream of a wall at x = 0 gives
// F = alpha rho v^2 h with rho = rho_s c + rho_w (1 - c), h = 1 m; the largest over the 3 s after the impact is
// kept, the measured forces are put beside it as ratios, and the estimate is carried in checkpoints.
#include "observers/wall_load_estimate.h"

#include <gtest/gtest.h>

#include <cmath>

#include "scene/load_scene.h"

namespace debrisbox {
namespace {

Scene dam_scene(const std::string& extra = "") {
  return load_scene_text(R"({
    "particles": {"list": [{"position": [-15, 0.25], "radius": 0.25}]},
    "geometry": {"walls": [{"name": "bed", "points": [[-50, 0], [50, 0]]}]},
    "contact": {"particle_particle": {"kn": 1e6, "ks": 5e5, "mu": 0.5, "restitution": 0.5},
                "particle_wall": {"kn": 1e6, "ks": 5e5, "mu": 0.5, "restitution": 0.5}},
    "analysis": {"bed": "bed", "wall_alpha": 1.5})" + extra + R"(,
    "time": {"dt": 1e-3, "end": 10}})",
                         "dam.json");
}

// 40 x 2 disks of radius 0.25 filling x in [-25, -5] (the section), y in [0, 1], all moving at (v, 0).
ParticleState dense_layer(double v) {
  ParticleState s;
  s.resize(80);
  for (std::size_t i = 0; i < 80; ++i) {
    s.x[i] = -24.75 + 0.5 * static_cast<double>(i % 40);
    s.y[i] = 0.25 + 0.5 * static_cast<double>(i / 40);
    s.radius[i] = 0.25;
    s.vx[i] = v;
    s.set_mass_properties(i, 2500);
  }
  return s;
}

std::unique_ptr<Simulation> at(const Scene& scene, const ParticleState& s, double t) {
  return make_simulation(scene, s, 0.0, std::llround(t / scene.time.dt));
}

const double kFraction = M_PI / 4.0;

TEST(WallLoadEstimate, TheForceIsAlphaRhoVSquaredHOfTheDenseCoreUpstream) {
  const Scene scene = dam_scene(R"(, "water": {"density": 1000, "drag_coefficients": [{"cd": 0.5}]})");
  WallLoadEstimate e(scene, {0, 0}, {1, 0});
  EXPECT_TRUE(e.estimate().is_null()) << "nothing before the impact";
  e.observe(*at(scene, dense_layer(2.0), 1.0));
  const nlohmann::json& j = e.estimate();
  const double rho = 2500 * kFraction + 1000 * (1 - kFraction);
  EXPECT_NEAR(j["solid_fraction"].get<double>(), kFraction, 1e-12);
  EXPECT_NEAR(j["bulk_density_kg_per_m3"].get<double>(), rho, 1e-9);
  EXPECT_NEAR(j["upstream_depth_m"].get<double>(), 1.0, 1e-12);
  EXPECT_NEAR(j["upstream_velocity_m_per_s"].get<double>(), 2.0, 1e-12);
  EXPECT_NEAR(j["design_force_N_per_m"].get<double>(), 1.5 * rho * 4.0 * 1.0, 1e-9);
  EXPECT_EQ(j["impact_time"], 1.0);
  EXPECT_EQ(j["core_count"], 80);
}

TEST(WallLoadEstimate, OnlyTheVelocityNormalToTheWallLoadsIt) {
  const Scene scene = dam_scene();
  WallLoadEstimate e(scene, {0, 0}, {std::cos(M_PI / 3), std::sin(M_PI / 3)});  // turned 60 degrees from the flow
  e.observe(*at(scene, dense_layer(2.0), 1.0));
  EXPECT_NEAR(e.estimate()["velocity_normal_to_wall_m_per_s"].get<double>(), 1.0, 1e-12);
  EXPECT_NEAR(e.estimate()["design_force_N_per_m"].get<double>(), 1.5 * 2500 * kFraction * 1.0 * 1.0, 1e-9)
      << "dry: rho = rho_s c";
}

TEST(WallLoadEstimate, TheLargestWithinThreeSecondsOfTheImpactIsKept) {
  const Scene scene = dam_scene();
  WallLoadEstimate e(scene, {0, 0}, {1, 0});
  const double per_v2 = 1.5 * 2500 * kFraction;  // F / v^2, h = 1 m
  e.observe(*at(scene, dense_layer(2.0), 1.0));
  e.observe(*at(scene, dense_layer(3.0), 2.0));
  e.observe(*at(scene, dense_layer(1.0), 2.5));
  EXPECT_NEAR(e.estimate()["design_force_N_per_m"].get<double>(), per_v2 * 9.0, 1e-9);
  EXPECT_EQ(e.estimate()["time"], 2.0);
  EXPECT_EQ(e.estimate()["impact_time"], 1.0) << "the first estimate's time stands for the impact's";
  e.observe(*at(scene, dense_layer(5.0), 4.5));
  EXPECT_EQ(e.estimate()["time"], 2.0) << "past the window";
  const nlohmann::json m = e.with_measured(2.0 * per_v2 * 9.0, 0.5 * per_v2 * 9.0);
  EXPECT_NEAR(m["peak_to_design"].get<double>(), 2.0, 1e-12);
  EXPECT_NEAR(m["mean_after_impact_to_design"].get<double>(), 0.5, 1e-12);
}

TEST(WallLoadEstimate, WithoutADenseCoreTheRatiosAreNull) {
  const Scene scene = dam_scene();
  WallLoadEstimate e(scene, {0, 0}, {1, 0});
  EXPECT_TRUE(e.with_measured(1.0, 1.0).is_null()) << "no estimate yet";
  ParticleState far = dense_layer(2.0);
  for (double& x : far.x) x -= 100.0;  // out of the section
  e.observe(*at(scene, far, 1.0));
  EXPECT_EQ(e.estimate()["design_force_N_per_m"], 0.0);
  EXPECT_EQ(e.estimate()["section_count"], 0);
  EXPECT_TRUE(e.with_measured(1.0, 1.0)["peak_to_design"].is_null());
}

TEST(WallLoadEstimate, TheEstimateIsCarriedInCheckpoints) {
  const Scene scene = dam_scene();
  WallLoadEstimate e(scene, {0, 0}, {1, 0}), back(scene, {0, 0}, {1, 0});
  e.observe(*at(scene, dense_layer(2.0), 1.0));
  BinaryWriter w;
  e.save(w);
  BinaryReader in(w.bytes(), "checkpoint");
  back.restore(in);
  EXPECT_TRUE(in.at_end());
  EXPECT_EQ(back.estimate(), e.estimate());
  back.observe(*at(scene, dense_layer(1.0), 2.0));
  EXPECT_EQ(back.estimate()["time"], 1.0) << "a smaller estimate after the restore does not replace it";
}

}  // namespace
}  // namespace debrisbox
