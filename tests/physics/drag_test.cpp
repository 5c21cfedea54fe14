// Verification 4: water drag alone (paper eqs. 3-4). Two disks approach across a water film, not
// touching, so only fn = CD a rho_w vn^2 / 2 acts: m_eff dv/dt = -k v^2 with k = CD a rho_w / 2, hence
// 1/v = 1/v0 + k t / m_eff, a straight line of slope CD a rho_w / (2 m_eff).
#include <gtest/gtest.h>

#include <cmath>

#include "physics_fixture.h"

namespace debrisbox {
namespace {

double fitted_slope(const std::vector<double>& t, const std::vector<double>& y, double* max_residual) {
  const double n = static_cast<double>(t.size());
  double st = 0, sy = 0, stt = 0, sty = 0;
  for (std::size_t k = 0; k < t.size(); ++k) {
    st += t[k];
    sy += y[k];
    stt += t[k] * t[k];
    sty += t[k] * y[k];
  }
  const double b = (n * sty - st * sy) / (n * stt - st * st);
  const double a = (sy - b * st) / n;
  *max_residual = 0;
  for (std::size_t k = 0; k < t.size(); ++k) *max_residual = std::max(*max_residual, std::abs(y[k] - a - b * t[k]));
  return b;
}

TEST(WaterDrag, InverseRelativeSpeedGrowsLinearly) {
  const char* json = R"({
    "gravity": [0, 0],
    "particles": {"list": [
      {"position": [0, 0], "radius": 0.3, "velocity": [0.5, 0]},
      {"position": [1.2, 0], "radius": 0.3, "velocity": [-0.5, 0]}]},
    "contact": {"particle_particle": {"kn": 9e6, "ks": 3e6, "mu": 0.1, "eta_n": 2e3, "eta_s": 1e3}},
    "water": {"density": 1500, "gap": 1.0,
              "drag_coefficients": [{"below_radius": 0.5, "cd": 0.70}, {"below_radius": 0.75, "cd": 0.66}, {"cd": 0.80}]},
    "time": {"dt": 1e-4, "end": 1, "output_interval": 0.01}})";
  auto sim = testing::make_simulation(json);
  const ParticleState& s = sim->state();
  std::vector<double> t, inv_v;
  while (sim->time() < 0.5 - 1e-9) {
    sim->step();
    ASSERT_GT(s.x[1] - s.x[0], 0.6) << "the disks must not touch in this test";
    t.push_back(sim->time());
    inv_v.push_back(1.0 / (s.vx[0] - s.vx[1]));
  }
  const double m = 2500.0 * M_PI * 0.09;
  const double expected = 0.70 * (2 * 0.3) * 1500.0 / (2.0 * (m / 2.0));
  double residual = 0;
  const double slope = fitted_slope(t, inv_v, &residual);
  EXPECT_NEAR(slope, expected, 0.005 * expected);
  EXPECT_LT(residual, 1e-3);  // a straight line, not just the right mean slope
  EXPECT_GT(inv_v.back(), 1.3);  // the drag did slow them (1/v from 1 to ~1.45 s/m)
}

TEST(WaterDrag, SeparatingPairIsHeldBack) {
  // Drag opposes the relative motion: while separating inside the film it pulls the pair together.
  const char* json = R"({
    "gravity": [0, 0],
    "particles": {"list": [
      {"position": [0, 0], "radius": 0.3, "velocity": [-0.5, 0]},
      {"position": [0.7, 0], "radius": 0.3, "velocity": [0.5, 0]}]},
    "contact": {"particle_particle": {"kn": 9e6, "ks": 3e6, "mu": 0.1, "eta_n": 2e3, "eta_s": 1e3}},
    "water": {"density": 1500, "gap": 1.0, "drag_coefficients": [{"cd": 0.70}]},
    "time": {"dt": 1e-4, "end": 1, "output_interval": 0.01}})";
  auto sim = testing::make_simulation(json);
  for (int k = 0; k < 1000; ++k) sim->step();
  const ParticleState& s = sim->state();
  const double v = s.vx[1] - s.vx[0];
  const double m = 2500.0 * M_PI * 0.09;
  const double k_over_m = 0.70 * 0.6 * 1500.0 / (2.0 * (m / 2.0));
  EXPECT_NEAR(1.0 / v, 1.0 + k_over_m * 0.1, 0.005 * (1.0 + k_over_m * 0.1));
}

TEST(WaterDrag, DrySceneComputesNoDrag) {
  // Same approach without the water block: nothing acts across the gap.
  const char* json = R"({
    "gravity": [0, 0],
    "particles": {"list": [
      {"position": [0, 0], "radius": 0.3, "velocity": [0.5, 0]},
      {"position": [1.2, 0], "radius": 0.3, "velocity": [-0.5, 0]}]},
    "contact": {"particle_particle": {"kn": 9e6, "ks": 3e6, "mu": 0.1, "eta_n": 2e3, "eta_s": 1e3}},
    "time": {"dt": 1e-4, "end": 1, "output_interval": 0.01}})";
  auto sim = testing::make_simulation(json);
  for (int k = 0; k < 2000; ++k) sim->step();
  EXPECT_EQ(sim->state().vx[0], 0.5);
  EXPECT_EQ(sim->state().vx[1], -0.5);
}

}  // namespace
}  // namespace debrisbox
