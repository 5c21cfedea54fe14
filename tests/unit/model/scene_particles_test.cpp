// The state a scene starts from (src/model/scene_particles.h): its listed disks, then its generated ones, masses
// and inverse inertias from the density, fixed disks at rest whatever their velocity says, each disk's material
// row, and the whole moved by particles.perturbation when the scene has one.
#include "model/scene_particles.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "scene/load_scene.h"

namespace debrisbox {
namespace {

Scene scene(const std::string& extra_particles) {
  return load_scene_text(R"({
    "particles": {"list": [{"position": [0, 1], "radius": 0.2, "velocity": [1, 2], "angular_velocity": 3,
                            "material": "steel"},
                           {"position": [1, 1], "radius": 0.1, "velocity": [5, 5], "fixed": true}])" +
                             extra_particles + R"(},
    "material": {"density": 2000},
    "contact": {"particle_particle": {"kn": 1e6, "ks": 5e5, "mu": 0.5, "restitution": 0.5}, "materials": ["steel"]},
    "time": {"dt": 1e-4, "end": 1}})",
                         "start.json");
}

TEST(SceneParticles, ListedDisksCarryTheirValuesAndMassesFromTheDensity) {
  const ParticleState s = initial_state(scene(""));
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s.x[0], 0.0);
  EXPECT_EQ(s.vy[0], 2.0);
  EXPECT_EQ(s.omega[0], 3.0);
  EXPECT_EQ(s.material[0], 1) << "steel, the first declared material";
  EXPECT_EQ(s.material[1], 0);
  EXPECT_DOUBLE_EQ(s.mass[0], 2000 * M_PI * 0.04);
  EXPECT_DOUBLE_EQ(s.inv_mass[0], 1.0 / (2000 * M_PI * 0.04));
  EXPECT_DOUBLE_EQ(s.inv_inertia[0], 2.0 / (2000 * M_PI * 0.04 * 0.04));
  EXPECT_EQ(s.alive[0], 1);
  EXPECT_EQ(s.fixed[1], 1);
  EXPECT_EQ(s.vx[1], 0.0) << "a fixed disk never moves";
  EXPECT_EQ(s.vy[1], 0.0);
  EXPECT_EQ(s.inv_mass[1], 0.0);
  EXPECT_DOUBLE_EQ(s.mass[1], 2000 * M_PI * 0.01) << "its mass still counts against a wall's estimate";
}

TEST(SceneParticles, GeneratedDisksFollowTheListedOnes) {
  const ParticleState s = initial_state(scene(R"(, "generator": {"region": {"min": [3, 0], "max": [6, 3]}, "count": 12,
      "median_radius": 0.15, "sigma": 0.1, "min_radius": 0.1, "max_radius": 0.2, "seed": 4, "velocity": [0.5, 0]})"));
  ASSERT_EQ(s.size(), 14u);
  EXPECT_EQ(s.x[1], 1.0) << "ids 0 and 1 stay the listed disks";
  for (std::size_t i = 2; i < s.size(); ++i) {
    EXPECT_GE(s.x[i] - s.radius[i], 3.0 - 1e-12) << i;
    EXPECT_LE(s.x[i] + s.radius[i], 6.0 + 1e-12) << i;
    EXPECT_EQ(s.vx[i], 0.5) << i;
    EXPECT_DOUBLE_EQ(s.mass[i], 2000 * M_PI * s.radius[i] * s.radius[i]) << i;
  }
}

TEST(SceneParticles, APerturbationMovesTheMobileDisksByItsDisplacement) {
  const ParticleState plain = initial_state(scene(""));
  const ParticleState moved = initial_state(scene(R"(, "perturbation": {"displacement": 1e-6, "seed": 3})"));
  EXPECT_NEAR(std::hypot(moved.x[0] - plain.x[0], moved.y[0] - plain.y[0]), 1e-6, 1e-12);
  EXPECT_EQ(moved.x[1], plain.x[1]) << "a fixed disk stays";
  EXPECT_EQ(moved.y[1], plain.y[1]);
}

}  // namespace
}  // namespace debrisbox
