// Verification 1: normal restitution of a head-on pair.
//
// The linear spring-dashpot without the no-tension clip gives e = exp(-pi zeta / sqrt(1 - zeta^2)) and a
// contact lasting pi / omega_d. With the clip (Fn = max(kn d - eta_n vn, 0)) the force reaches zero before
// the overlap does, at omega_d t_c = phi with tan phi = -2 zeta sqrt(1 - zeta^2) / (1 - 2 zeta^2), and the
// pair leaves with the velocity it has then:
//   e_clip = exp(-beta phi) (beta sin phi - cos phi),  beta = zeta / sqrt(1 - zeta^2).
// The tests assert the simulated e and force duration against these clipped values (1 % and 2 %), and
// check that for light damping they approach the textbook formulas the scene's e was converted with.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "model/contact_law.h"
#include "physics_fixture.h"

namespace debrisbox {
namespace {

struct Impact {
  double restitution;  // |v_rel after| / |v_rel before|
  double duration;     // s, while the contact force is non-zero
};

constexpr double kRadius = 0.3, kDensity = 2500.0, kKn = 9e6;

Impact collide(double e, double dt) {
  char json[2048];
  std::snprintf(json, sizeof json, R"({
    "gravity": [0, 0],
    "particles": {"list": [
      {"position": [0, 0], "radius": %g, "velocity": [0.5, 0]},
      {"position": [0.605, 0], "radius": %g, "velocity": [-0.5, 0]}]},
    "contact": {"particle_particle": {"kn": %g, "ks": 3e6, "mu": 0.1, "restitution": %g}},
    "time": {"dt": %g, "end": 1, "output_interval": 0.01}})",
                kRadius, kRadius, kKn, e, dt);
  auto sim = testing::make_simulation(json);
  const ParticleState& s = sim->state();
  const double v_before = s.vx[1] - s.vx[0];
  int force_steps = 0;
  double v_prev = v_before;
  for (int k = 0; k < 200000; ++k) {
    sim->step();
    const double v = s.vx[1] - s.vx[0];
    if (v != v_prev) ++force_steps;
    v_prev = v;
    if (force_steps > 0 && s.x[1] - s.x[0] > 2 * kRadius + 0.01) break;
  }
  return {std::abs(v_prev / v_before), force_steps * dt};
}

TEST(Restitution, HeadOnPairMatchesClippedAnalyticSolution) {
  const double m = kDensity * M_PI * kRadius * kRadius;
  const double m_eff = m / 2.0;
  const double w0 = std::sqrt(kKn / m_eff);
  for (double e = 0.1; e < 0.95; e += 0.1) {
    const double zeta = damping_ratio_from_restitution(e);
    const double wd = w0 * std::sqrt(1.0 - zeta * zeta);
    const testing::ClippedImpact clip = testing::clipped_impact(e, kKn, m_eff);
    const double e_clip = clip.restitution, t_clip = clip.duration;
    const Impact got = collide(e, (M_PI / wd) / 4000.0);
    SCOPED_TRACE(::testing::Message() << "e = " << e << ", zeta = " << zeta);
    EXPECT_NEAR(got.restitution, e_clip, 0.01 * e_clip);
    EXPECT_NEAR(got.duration, t_clip, 0.02 * t_clip);
    // The clip only ever lets the pair leave faster and sooner than the unclipped oscillator.
    EXPECT_GE(got.restitution, e * 0.999);
    EXPECT_LE(got.duration, M_PI / wd * 1.001);
  }
}

TEST(Restitution, LightDampingApproachesTextbookFormula) {
  // e = 0.9: zeta = 0.034, the clip shortens the contact by ~2 % and raises e by ~0.4 %.
  const double e = 0.9;
  const double m_eff = kDensity * M_PI * kRadius * kRadius / 2.0;
  const double zeta = damping_ratio_from_restitution(e);
  const double wd = std::sqrt(kKn / m_eff) * std::sqrt(1.0 - zeta * zeta);
  const Impact got = collide(e, (M_PI / wd) / 4000.0);
  EXPECT_NEAR(got.restitution, e, 0.01 * e);
  EXPECT_NEAR(got.duration, M_PI / wd, 0.03 * M_PI / wd);
}

}  // namespace
}  // namespace debrisbox
