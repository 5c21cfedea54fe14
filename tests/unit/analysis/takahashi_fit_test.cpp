// Takahashi's profile fitted to layer means (src/analysis/takahashi_fit.h), on layers built from the exact
// profile. The depth search stops at a bracket of 1e-9 h_max, so a depth inside the bounds is recovered
// to 1e-6 m here (and u_s to 1e-6 relative) with margin; a depth on a bound is found exactly.
#include "analysis/takahashi_fit.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

namespace debrisbox {
namespace {

constexpr double kDepthTolerance = 1e-6;  // m
constexpr double kVelocityTolerance = 1e-6;  // relative

struct Layers {
  std::vector<double> z, u, w;
};

// n layers with middles 0.1, 0.3, ... (0.2 m apart), u = u_s f(z/h), each of `count` particles.
Layers exact_layers(int n, double u_s, double h, double count = 10) {
  Layers l;
  for (int k = 0; k < n; ++k) {
    l.z.push_back(0.1 + 0.2 * k);
    l.u.push_back(u_s * takahashi_shape(l.z.back() / h));
    l.w.push_back(count);
  }
  return l;
}

TEST(TakahashiShape, IsZeroAtTheBedOneAtTheSurfaceAndClamped) {
  EXPECT_EQ(takahashi_shape(0.0), 0.0);
  EXPECT_EQ(takahashi_shape(1.0), 1.0);
  EXPECT_NEAR(takahashi_shape(0.5), 1.0 - std::pow(0.5, 1.5), 1e-15);
  EXPECT_EQ(takahashi_shape(-0.5), 0.0);
  EXPECT_EQ(takahashi_shape(2.0), 1.0);
}

TEST(TakahashiFit, AnExactProfileGivesBackItsSurfaceVelocityAndDepth) {
  // Nine layers up to 1.7 m of a flow 1.9 m deep: the depth lies inside the bounds [1.8, 2.0] and,
  // with a wide upper bound, inside [1.8, 10].
  const Layers l = exact_layers(9, 3.0, 1.9);
  for (double h_max : {2.0, 10.0}) {
    const TakahashiFit fit = fit_takahashi(l.z, l.u, l.w, 1.8, h_max);
    EXPECT_NEAR(fit.depth, 1.9, kDepthTolerance) << h_max;
    EXPECT_NEAR(fit.surface_velocity / 3.0, 1.0, kVelocityTolerance) << h_max;
    EXPECT_NEAR(fit.r_squared, 1.0, 1e-9) << h_max;
    EXPECT_LT(fit.residual, 1e-6) << h_max;
    EXPECT_EQ(fit.layers, 9u);
  }
}

TEST(TakahashiFit, EqualBoundsFixTheDepthAndUsIsTheWeightedProjection) {
  // A linear profile u = z against h = 2: u_s = sum w f u / sum w f^2 over the layers.
  Layers l = exact_layers(10, 1.0, 2.0);
  l.w = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10};
  double num = 0.0, den = 0.0;
  for (std::size_t k = 0; k < l.z.size(); ++k) {
    l.u[k] = l.z[k];
    const double f = takahashi_shape(l.z[k] / 2.0);
    num += l.w[k] * f * l.u[k];
    den += l.w[k] * f * f;
  }
  const TakahashiFit fit = fit_takahashi(l.z, l.u, l.w, 2.0, 2.0);
  EXPECT_EQ(fit.depth, 2.0);
  EXPECT_NEAR(fit.surface_velocity, num / den, 1e-12);
  EXPECT_LT(fit.r_squared, 1.0);
}

TEST(TakahashiFit, APlugFlowPutsTheDepthOnItsLowerBound) {
  // Uniform u is the bluntest profile there is; the bluntest Takahashi profile is the shallowest allowed.
  Layers l = exact_layers(8, 1.0, 2.0);
  for (double& u : l.u) u = 5.0;
  const TakahashiFit fit = fit_takahashi(l.z, l.u, l.w, 1.6, 6.0);
  EXPECT_EQ(fit.depth, 1.6);
  EXPECT_TRUE(std::isnan(fit.r_squared));  // u does not vary: nothing for R^2 to measure
  EXPECT_GT(fit.residual, 0.1);
}

TEST(TakahashiFit, LayersOfWeightZeroAreLeftOutAndTwoLayersAreNoFit) {
  Layers l = exact_layers(5, 3.0, 1.9);
  l.u[4] = 100.0;  // a wild layer, weight 0: left out
  l.w[4] = 0.0;
  const TakahashiFit fit = fit_takahashi(l.z, l.u, l.w, 0.9, 1.9);
  EXPECT_EQ(fit.layers, 4u);
  EXPECT_NEAR(fit.surface_velocity / 3.0, 1.0, kVelocityTolerance);
  EXPECT_NEAR(fit.depth, 1.9, kDepthTolerance);
  // Two layers fit any two-parameter profile exactly: no fit is reported rather than R^2 = 1.
  l.w = {10, 10, 0, 0, 0};
  const TakahashiFit two = fit_takahashi(l.z, l.u, l.w, 0.5, 1.9);
  EXPECT_EQ(two.layers, 2u);
  EXPECT_TRUE(std::isnan(two.surface_velocity) && std::isnan(two.depth) && std::isnan(two.r_squared));
}

TEST(TakahashiFit, BadBoundsGiveNoFitAndSizesAreChecked) {
  const Layers l = exact_layers(5, 3.0, 1.9);
  EXPECT_TRUE(std::isnan(fit_takahashi(l.z, l.u, l.w, 0.0, 1.9).surface_velocity));
  EXPECT_TRUE(std::isnan(fit_takahashi(l.z, l.u, l.w, 2.0, 1.9).surface_velocity));
  EXPECT_THROW(fit_takahashi(l.z, l.u, std::vector<double>{1.0}, 1.0, 2.0), std::invalid_argument);
}

}  // namespace
}  // namespace debrisbox
