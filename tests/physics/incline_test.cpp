// Verifications 2 and 5: a disk on a 30 degree incline (one wall element), rolling and sliding, near the
// origin and 10 km away from it.
//   rolling (mu >= tan(theta)/3):  a = g sin(theta) / (1 + I/(m R^2)) = 2/3 g sin(theta) = 3.270 m/s^2
//   sliding (mu <  tan(theta)/3):  a = g (sin(theta) - mu cos(theta)) = 4.056 m/s^2 for mu = 0.1,
//                                  alpha R = mu m g cos(theta) R^2 / I = 2 mu g cos(theta) = 1.699 m/s^2
// Accelerations are least-squares slopes of the velocity over 0.2 .. 1.2 s (after the contact transient).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "common/line_fit.h"
#include "physics_fixture.h"

namespace debrisbox {
namespace {

constexpr double kG = 9.81, kR = 0.3, kKn = 9e6;
const double kTheta = 30.0 * M_PI / 180.0;

struct Motion {
  double a;        // m/s^2 along the slope
  double alpha_r;  // m/s^2, |angular acceleration| * R
};

// The least-squares slope of v against t (the one line fit, common/line_fit.h).
double slope_of(const std::vector<double>& t, const std::vector<double>& v) { return fit_line(t, v).slope; }

Motion run_incline(double mu, double x0, double y0) {
  const double ux = std::cos(kTheta), uy = -std::sin(kTheta);
  const double nx = -uy, ny = ux;  // upward normal of the incline
  const double m = 2500.0 * M_PI * kR * kR;
  const double overlap = m * kG * std::cos(kTheta) / kKn;  // static overlap, so the start is quiet
  const double px = x0 + 2.0 * ux + (kR - overlap) * nx, py = y0 + 2.0 * uy + (kR - overlap) * ny;
  char json[2048];
  std::snprintf(json, sizeof json, R"({
    "particles": {"list": [{"position": [%.17g, %.17g], "radius": %g}]},
    "geometry": {"walls": [{"name": "incline", "points": [[%.17g, %.17g], [%.17g, %.17g]], "element_length": 1000}]},
    "contact": {"particle_particle": {"kn": 9e6, "ks": 3e6, "mu": %g, "restitution": 0.05},
                "particle_wall": {"kn": %g, "ks": 3e6, "mu": %g, "restitution": 0.05}},
    "time": {"dt": 1e-4, "end": 2, "output_interval": 0.01}})",
                px, py, kR, x0, y0, x0 + 60.0 * ux, y0 + 60.0 * uy, mu, kKn, mu);
  auto sim = testing::make_simulation(json);
  const ParticleState& s = sim->state();
  std::vector<double> t, v, w;
  while (sim->time() < 1.2 - 1e-9) {
    sim->step();
    if (sim->time() >= 0.2 - 1e-9) {
      t.push_back(sim->time());
      v.push_back(s.vx[0] * ux + s.vy[0] * uy);
      w.push_back(s.omega[0]);
    }
  }
  return {slope_of(t, v), std::abs(slope_of(t, w)) * kR};
}

TEST(Incline, RollingDiskAcceleratesAtTwoThirdsGSinTheta) {
  const Motion got = run_incline(0.5, 0.0, 0.0);
  EXPECT_NEAR(got.a, 3.270, 0.01 * 3.270);
  EXPECT_NEAR(got.alpha_r, 3.270, 0.01 * 3.270);  // rolling: alpha R = a
}

TEST(Incline, SlidingDiskFollowsCoulombFriction) {
  const Motion got = run_incline(0.1, 0.0, 0.0);
  EXPECT_NEAR(got.a, 4.056, 0.01 * 4.056);
  EXPECT_NEAR(got.alpha_r, 1.699, 0.01 * 1.699);
}

TEST(Incline, RegimeSwitchesAtTanThetaOverThree) {
  const double mu_c = std::tan(kTheta) / 3.0;  // 0.19245
  const double rolling = 2.0 / 3.0 * kG * std::sin(kTheta);
  const Motion below = run_incline(mu_c * 0.93, 0.0, 0.0);
  const double sliding = kG * (std::sin(kTheta) - mu_c * 0.93 * std::cos(kTheta));
  EXPECT_NEAR(below.a, sliding, 0.01 * sliding);
  EXPECT_GT(below.a, rolling * 1.015);  // distinguishable from rolling
  const Motion above = run_incline(mu_c * 1.07, 0.0, 0.0);
  EXPECT_NEAR(above.a, rolling, 0.01 * rolling);
  EXPECT_NEAR(above.alpha_r, rolling, 0.01 * rolling);
}

// Verification 5: what double-precision state buys. 10 km from the origin a float position has a
// resolution of ~1e-3 m, as large as the overlap itself; in double the result is unchanged.
TEST(Incline, TenKilometresFromTheOriginGivesTheSameAcceleration) {
  for (double mu : {0.1, 0.5}) {
    const Motion here = run_incline(mu, 0.0, 0.0);
    const Motion far = run_incline(mu, 1.0e4, 1.0e4);
    EXPECT_NEAR(far.a, here.a, 1e-6 * std::abs(here.a)) << "mu = " << mu;
    EXPECT_NEAR(far.alpha_r, here.alpha_r, 1e-6 * std::abs(here.alpha_r)) << "mu = " << mu;
  }
}

}  // namespace
}  // namespace debrisbox
