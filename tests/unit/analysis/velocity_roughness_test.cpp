// Velocity roughness (src/analysis/velocity_roughness.h): zero for a rigid translation, scale-free.
#include "analysis/velocity_roughness.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>

#include "synthetic_states.h"

namespace debrisbox {
namespace {

using namespace analysis_fixtures;

ParticleState lattice(int n, Vec2d v) {
  ParticleState s;
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) add(s, i * 0.2, j * 0.2, 0.1, v);
  }
  return s;
}

TEST(VelocityRoughness, ZeroForRigidTranslationPositiveForNoise) {
  const VelocityRoughness rigid = measure_velocity_roughness(lattice(30, {2.0, -1.0}));
  EXPECT_EQ(rigid.count, 900);
  EXPECT_NEAR(rigid.roughness, 0.0, 1e-12);
  EXPECT_NEAR(rigid.mean_speed, std::sqrt(5.0), 1e-12);

  ParticleState noisy = lattice(30, {});
  std::mt19937_64 rng(5);
  std::normal_distribution<double> noise(0.0, 0.5);
  for (std::size_t i = 0; i < noisy.size(); ++i) {
    noisy.vx[i] = 2.0 + noise(rng);
    noisy.vy[i] = noise(rng);
  }
  const double rough = velocity_roughness(noisy);
  EXPECT_GT(rough, 0.25);
  EXPECT_LT(rough, 0.5);  // ~ 0.5 sqrt(2 (1 + 1/N)) / 2.06 for N ~ 28 neighbours
  for (std::size_t i = 0; i < noisy.size(); ++i) {
    noisy.vx[i] *= 3.0;
    noisy.vy[i] *= 3.0;
  }
  EXPECT_NEAR(velocity_roughness(noisy), rough, 1e-12);  // scale-free
  EXPECT_EQ(velocity_roughness(ParticleState{}), 0.0);
  EXPECT_THROW(velocity_roughness(noisy, 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace debrisbox
