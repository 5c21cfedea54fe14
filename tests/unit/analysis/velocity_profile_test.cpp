// Velocity profiles in a cross section (src/analysis/velocity_profile.h) on synthetic sections whose
// layer means are known by construction, with the Takahashi fit of analysis/takahashi_fit.h.
#include "analysis/velocity_profile.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <random>
#include <stdexcept>
#include <vector>

#include "synthetic_states.h"

namespace debrisbox {
namespace {

using namespace analysis_fixtures;

constexpr int kMinCount = 5;  // the scene default of analysis.profiles.min_layer_count

// Rows of touching disks of radius h / 20 across the section s in [-1, 1], row k's centre at
// (k + 0.5) h / 10, i.e. the middle of layer k of 10 layers over [0, h] when the top row is present:
// a velocity u(z) set per row is then exactly the layer mean. `per_row[k]` disks in row k, spread
// evenly over the ten places of a full row.
ParticleState rows(double h, const std::vector<int>& per_row, const std::function<double(double)>& profile) {
  ParticleState s;
  const double r = h / 20;
  std::mt19937_64 rng(3);
  std::normal_distribution<double> cross(0.0, 0.7);
  for (std::size_t row = 0; row < per_row.size(); ++row) {
    const double z = (static_cast<double>(row) + 0.5) * 2 * r;
    for (int k = 0; k < per_row[row]; ++k) {
      const int col = k * 10 / per_row[row];
      const double sd = -1.0 + (col + 0.5) * 0.2;
      const double u = profile(z), w = cross(rng);  // w: normal to the flow, ignored
      add(s, on_slope(sd, z).x, on_slope(sd, z).y, r,
          {u * kSlopeD.x + w * kSlopeN.x, u * kSlopeD.y + w * kSlopeN.y});
    }
  }
  return s;
}

// Ten full rows over [0, h] with u = u_s profile(z / h), a fixed disk (ignored) and one outside the section.
ParticleState section(double h, double (*profile)(double zeta), double u_s) {
  ParticleState s = rows(h, std::vector<int>(10, 10), [=](double z) { return u_s * profile(z / h); });
  const double r = h / 20;
  add(s, on_slope(0.0, 0.5).x, on_slope(0.0, 0.5).y, r, {50, 50}, true);  // fixed: ignored
  add(s, on_slope(5.0, 0.5).x, on_slope(5.0, 0.5).y, r, {50, 50});        // outside the section
  return s;
}

Bed slope_bed() { return Bed({on_slope(-50, 0), on_slope(50, 0)}); }

double takahashi_3_19(double z) { return 3.0 * takahashi_shape(z / 1.9); }
double takahashi_3_2(double z) { return 3.0 * takahashi_shape(z / 2.0); }

TEST(VelocityProfile, TakahashiProfileIsFittedExactly) {
  const ParticleState s = section(2.0, takahashi_shape, 3.0);
  const VelocityProfile p = velocity_profile(s, slope_bed(), kSlopeD, 0.0, 1.0, 10, kMinCount);
  EXPECT_EQ(p.count, 100);
  EXPECT_EQ(p.flyers, 0);
  EXPECT_NEAR(p.depth, 2.0, 1e-9);
  EXPECT_NEAR(p.max_top, 2.0, 1e-9);
  ASSERT_EQ(p.layers.size(), 10u);
  for (int k = 0; k < 10; ++k) {
    EXPECT_EQ(p.layers[k].count, 10) << k;
    EXPECT_TRUE(p.layers[k].fitted) << k;
    EXPECT_NEAR(p.layers[k].z_mid, 0.1 + 0.2 * k, 1e-9);
    EXPECT_NEAR(p.layers[k].u_mean, 3.0 * takahashi_shape(0.05 + 0.1 * k), 1e-9);
    EXPECT_NEAR(p.layers[k].u_std, 0.0, 1e-12);  // one velocity per row
  }
  EXPECT_EQ(p.fitted_layers, 10);
  // The top layer's particles reach the depth, so h is pinned there: both bounds are 2.
  EXPECT_NEAR(p.fit.depth, 2.0, 1e-9);
  EXPECT_NEAR(p.fit.surface_velocity, 3.0, 1e-9);
  EXPECT_NEAR(p.fit.r_squared, 1.0, 1e-12);
  EXPECT_LT(p.fit.residual, 1e-9);
  EXPECT_NEAR(p.mean_to_surface, 0.6, 5e-3);  // midpoint rule over 10 layers
  EXPECT_NEAR(p.mean_velocity / 3.0, p.mean_to_surface, 1e-12);
  EXPECT_NEAR(p.solid_fraction, kPi / 4, 1e-9);  // square packing of touching disks
}

TEST(VelocityProfile, LinearAndPlugProfilesLeaveResiduals) {
  const Bed bed = slope_bed();
  const VelocityProfile linear = velocity_profile(
      section(2.0, [](double z) { return z; }, 2.0), bed, kSlopeD, 0.0, 1.0, 10, kMinCount);
  // Reference values from the normal equation evaluated independently over the 10 layer middles
  // (h = 2 fixed: the top layer reaches the depth); R^2 = 1 - 0.104715 / 3.3.
  EXPECT_NEAR(linear.fit.surface_velocity, 2.0 * 0.856295, 1e-5);
  EXPECT_NEAR(linear.fit.residual, 0.059752, 1e-5);
  EXPECT_NEAR(linear.fit.r_squared, 0.968268, 1e-6);
  EXPECT_NEAR(linear.mean_velocity, 1.0, 1e-9);
  const VelocityProfile plug = velocity_profile(
      section(2.0, [](double) { return 1.0; }, 2.0), bed, kSlopeD, 0.0, 1.0, 10, kMinCount);
  EXPECT_NEAR(plug.fit.residual, 0.333574, 1e-5);
  EXPECT_NEAR(plug.fit.surface_velocity, 2.0 * 1.334915, 1e-5);  // f < 1 below: the fit overshoots
  EXPECT_TRUE(std::isnan(plug.fit.r_squared));                     // u does not vary
}

TEST(VelocityProfile, TheDepthIsFittedBelowARaggedTop) {
  // Nine full rows follow a flow 1.9 m deep; a top row of 3 grains (under the minimum of 5) lifts the
  // section's top to 2 m. Fitted: h in [1.8, 2.0], found at 1.9 (1e-6 m: takahashi_fit_test.cpp).
  std::vector<int> per_row(10, 10);
  per_row[9] = 3;
  const ParticleState s = rows(2.0, per_row, takahashi_3_19);
  const VelocityProfile p = velocity_profile(s, slope_bed(), kSlopeD, 0.0, 1.0, 10, kMinCount);
  EXPECT_NEAR(p.depth, 2.0, 1e-9);
  EXPECT_EQ(p.layers[9].count, 3);
  EXPECT_FALSE(p.layers[9].fitted);
  EXPECT_EQ(p.fitted_layers, 9);
  EXPECT_NEAR(p.fit.depth, 1.9, 1e-6);
  EXPECT_NEAR(p.fit.surface_velocity / 3.0, 1.0, 1e-6);
  EXPECT_NEAR(p.fit.r_squared, 1.0, 1e-9);
}

TEST(VelocityProfile, FlyingGrainsDoNotSetTheDepthNorRaiseUs) {
  // The exact profile of a flow 2 m deep, and three isolated grains 8, 12 and 20 m up at 50 m/s.
  ParticleState s = rows(2.0, std::vector<int>(10, 10), takahashi_3_2);
  for (double z : {8.0, 12.0, 20.0}) add(s, on_slope(0.0, z).x, on_slope(0.0, z).y, 0.1, {50 * kSlopeD.x, 50 * kSlopeD.y});
  const VelocityProfile p = velocity_profile(s, slope_bed(), kSlopeD, 0.0, 1.0, 10, kMinCount);
  EXPECT_EQ(p.flyers, 3);
  EXPECT_EQ(p.count, 100);
  EXPECT_NEAR(p.max_top, 20.1, 1e-9);
  EXPECT_NEAR(p.depth, 2.0, 1e-9);
  EXPECT_NEAR(p.fit.depth, 2.0, 1e-6);
  EXPECT_NEAR(p.fit.surface_velocity, 3.0, 1e-6);
  EXPECT_NEAR(p.mean_velocity, 3.0 * p.mean_to_surface, 1e-9);  // the flyers' 50 m/s are not in the mean
  // u_s lies above the fastest layer only by the profile's own step to the surface: 1 / f(0.95).
  EXPECT_NEAR(p.fit.surface_velocity / p.layers[9].u_mean, 1.0 / takahashi_shape(0.95), 1e-6);
}

TEST(VelocityProfile, APairOfFlyersIsNoFlowDepthButLeavesNoFit) {
  // Two grains in flight side by side keep each other from being isolated, so they stay in the profile
  // and stretch its layers to 20 m: the flow then fills one layer, and no fit is reported (rather than a
  // profile stretched up to them).
  ParticleState s = rows(2.0, std::vector<int>(10, 10), takahashi_3_2);
  for (double sd : {0.0, 0.25}) add(s, on_slope(sd, 20.0).x, on_slope(sd, 20.0).y, 0.1, {50 * kSlopeD.x, 50 * kSlopeD.y});
  const VelocityProfile p = velocity_profile(s, slope_bed(), kSlopeD, 0.0, 1.0, 10, kMinCount);
  EXPECT_EQ(p.flyers, 0);
  EXPECT_NEAR(p.depth, 20.1, 1e-9);
  EXPECT_EQ(p.fitted_layers, 1);
  EXPECT_TRUE(std::isnan(p.fit.surface_velocity));
  EXPECT_TRUE(std::isnan(p.mean_to_surface));
}

TEST(VelocityProfile, SparseLayersAreLeftOutOfTheFit) {
  // The exact profile, but the top layer holds 2 grains at 100 m/s: left out, the fit stays exact; with a
  // minimum of 1 it is fitted and spoils the fit.
  ParticleState s = rows(2.0, std::vector<int>{10, 10, 10, 10, 10, 10, 10, 10, 10}, takahashi_3_2);
  for (double sd : {-0.5, 0.5}) {
    add(s, on_slope(sd, 1.9).x, on_slope(sd, 1.9).y, 0.1, {100 * kSlopeD.x, 100 * kSlopeD.y});
  }
  const VelocityProfile p = velocity_profile(s, slope_bed(), kSlopeD, 0.0, 1.0, 10, kMinCount);
  EXPECT_EQ(p.layers[9].count, 2);
  EXPECT_FALSE(p.layers[9].fitted);
  EXPECT_NEAR(p.layers[9].u_mean, 100.0, 1e-9);
  EXPECT_EQ(p.fitted_layers, 9);
  EXPECT_NEAR(p.fit.surface_velocity, 3.0, 1e-6);
  EXPECT_NEAR(p.fit.depth, 2.0, 1e-6);
  EXPECT_NEAR(p.fit.r_squared, 1.0, 1e-9);
  const VelocityProfile all = velocity_profile(s, slope_bed(), kSlopeD, 0.0, 1.0, 10, 1);
  EXPECT_EQ(all.fitted_layers, 10);
  EXPECT_GT(all.fit.surface_velocity, 3.5);
  EXPECT_LT(all.fit.r_squared, 0.9);
}

TEST(VelocityProfile, LayerSpreadIsTheSampleStandardDeviation) {
  // Row 0 alternates 1 and 3 m/s over its 10 grains: mean 2, sample variance 10 / 9.
  ParticleState s = rows(2.0, std::vector<int>(10, 10), takahashi_3_2);
  for (std::size_t i = 0; i < 10; ++i) {
    const double u = i % 2 ? 3.0 : 1.0;
    s.vx[i] = u * kSlopeD.x;
    s.vy[i] = u * kSlopeD.y;
  }
  const VelocityProfile p = velocity_profile(s, slope_bed(), kSlopeD, 0.0, 1.0, 10, kMinCount);
  EXPECT_NEAR(p.layers[0].u_mean, 2.0, 1e-12);
  EXPECT_NEAR(p.layers[0].u_std, std::sqrt(10.0 / 9.0), 1e-12);
  // One grain has no spread.
  ParticleState one;
  add(one, on_slope(0.0, 0.1).x, on_slope(0.0, 0.1).y, 0.1, {kSlopeD.x, kSlopeD.y});
  EXPECT_TRUE(std::isnan(velocity_profile(one, slope_bed(), kSlopeD, 0.0, 1.0, 1, kMinCount).layers[0].u_std));
}

TEST(VelocityProfile, EmptySectionIsAllZeroAndCentroid) {
  const ParticleState s = section(2.0, takahashi_shape, 3.0);
  const VelocityProfile p = velocity_profile(s, slope_bed(), kSlopeD, 30.0, 1.0, 5, kMinCount);
  EXPECT_EQ(p.count, 0);
  EXPECT_EQ(p.depth, 0.0);
  EXPECT_TRUE(std::isnan(p.fit.surface_velocity));  // no fit
  EXPECT_TRUE(std::isnan(p.fit.residual));
  EXPECT_EQ(p.layers.size(), 5u);
  EXPECT_THROW(velocity_profile(s, slope_bed(), kSlopeD, 0.0, 1.0, 0, kMinCount), std::invalid_argument);
  EXPECT_THROW(velocity_profile(s, slope_bed(), kSlopeD, 0.0, 1.0, 5, 0), std::invalid_argument);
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
