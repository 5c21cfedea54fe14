// Velocity profiles in a cross section (src/analysis/velocity_profile.h) on synthetic sections whose
// layer means are known by construction.
#include "analysis/velocity_profile.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

#include "synthetic_states.h"

namespace debrisbox {
namespace {

using namespace analysis_fixtures;

// Ten rows of ten touching disks, r = h / 20, filling [0, h] exactly: row k's centre is the
// middle of layer k, so a velocity u(z) set per row is exactly the layer mean.
ParticleState section(double h, double (*profile)(double zeta), double u_s) {
  ParticleState s;
  const double r = h / 20;
  std::mt19937_64 rng(3);
  std::normal_distribution<double> cross(0.0, 0.7);
  for (int row = 0; row < 10; ++row) {
    const double z = (row + 0.5) * 2 * r;
    for (int col = 0; col < 10; ++col) {
      const double sd = -1.0 + (col + 0.5) * 0.2;
      const double u = u_s * profile(z / h), w = cross(rng);  // w: normal to the flow, ignored
      add(s, on_slope(sd, z).x, on_slope(sd, z).y, r,
          {u * kSlopeD.x + w * kSlopeN.x, u * kSlopeD.y + w * kSlopeN.y});
    }
  }
  add(s, on_slope(0.0, 0.5).x, on_slope(0.0, 0.5).y, r, {50, 50}, true);  // fixed: ignored
  add(s, on_slope(5.0, 0.5).x, on_slope(5.0, 0.5).y, r, {50, 50});        // outside the section
  return s;
}

Bed slope_bed() { return Bed({on_slope(-50, 0), on_slope(50, 0)}); }

TEST(VelocityProfile, TakahashiProfileIsFittedExactly) {
  const ParticleState s = section(2.0, takahashi_shape, 3.0);
  const VelocityProfile p = velocity_profile(s, slope_bed(), kSlopeD, 0.0, 1.0, 10);
  EXPECT_EQ(p.count, 100);
  EXPECT_NEAR(p.depth, 2.0, 1e-9);
  ASSERT_EQ(p.layers.size(), 10u);
  for (int k = 0; k < 10; ++k) {
    EXPECT_EQ(p.layers[k].count, 10) << k;
    EXPECT_NEAR(p.layers[k].z_mid, 0.1 + 0.2 * k, 1e-9);
    EXPECT_NEAR(p.layers[k].u_mean, 3.0 * takahashi_shape(0.05 + 0.1 * k), 1e-9);
  }
  EXPECT_NEAR(p.surface_velocity, 3.0, 1e-9);
  EXPECT_LT(p.takahashi_residual, 1e-9);
  EXPECT_NEAR(p.mean_to_surface, 0.6, 5e-3);  // midpoint rule over 10 layers
  EXPECT_NEAR(p.mean_velocity / 3.0, p.mean_to_surface, 1e-12);
  EXPECT_NEAR(p.solid_fraction, kPi / 4, 1e-9);  // square packing of touching disks
}

TEST(VelocityProfile, LinearAndPlugProfilesLeaveResiduals) {
  const Bed bed = slope_bed();
  const VelocityProfile linear = velocity_profile(
      section(2.0, [](double z) { return z; }, 2.0), bed, kSlopeD, 0.0, 1.0, 10);
  // Reference values from the normal equation evaluated independently over the 10 layer middles.
  EXPECT_NEAR(linear.surface_velocity, 2.0 * 0.856295, 1e-5);
  EXPECT_NEAR(linear.takahashi_residual, 0.059752, 1e-5);
  EXPECT_NEAR(linear.mean_velocity, 1.0, 1e-9);
  const VelocityProfile plug = velocity_profile(
      section(2.0, [](double) { return 1.0; }, 2.0), bed, kSlopeD, 0.0, 1.0, 10);
  EXPECT_NEAR(plug.takahashi_residual, 0.333574, 1e-5);
  EXPECT_NEAR(plug.surface_velocity, 2.0 * 1.334915, 1e-5);  // f < 1 below: the fit overshoots
}

TEST(VelocityProfile, EmptySectionIsAllZeroAndCentroid) {
  const ParticleState s = section(2.0, takahashi_shape, 3.0);
  const VelocityProfile p = velocity_profile(s, slope_bed(), kSlopeD, 30.0, 1.0, 5);
  EXPECT_EQ(p.count, 0);
  EXPECT_EQ(p.depth, 0.0);
  EXPECT_EQ(p.surface_velocity, 0.0);
  EXPECT_EQ(p.takahashi_residual, 0.0);
  EXPECT_EQ(p.layers.size(), 5u);
  EXPECT_THROW(velocity_profile(s, slope_bed(), kSlopeD, 0.0, 1.0, 0), std::invalid_argument);
  // 100 section particles centred on s = 0 and one at s = 5; the fixed one does not count.
  EXPECT_NEAR(flow_centroid_s(s, kSlopeD), 5.0 / 101, 1e-9);
  const std::vector<int> first_row{0, 1, 2, 3, 4, 5, 6, 7, 8, 9};
  EXPECT_NEAR(flow_centroid_s(s, kSlopeD, &first_row), 0.0, 1e-9);
  const std::vector<int> none;
  EXPECT_TRUE(std::isnan(flow_centroid_s(s, kSlopeD, &none)));
  EXPECT_EQ(section_members(s, kSlopeD, 5.0, 0.5), std::vector<int>{101});
}

}  // namespace
}  // namespace debrisbox
