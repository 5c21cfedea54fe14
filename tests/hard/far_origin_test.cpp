// Hard case 7: far from the origin. The incline of tests/physics/incline_test.cpp (a disk of r = 0.3 m on a 30 degree
// wall of one element, Kn = 9e6, restitution 0.05, dt = 1e-4; rolling a = 2/3 g sin(theta) = 3.270 m/s^2 for
// mu = 0.5, sliding a = g (sin(theta) - mu cos(theta)) = 4.056 m/s^2 and alpha R = 2 mu g cos(theta) = 1.699 m/s^2
// for mu = 0.1; least-squares slopes of the velocity over 0.2 .. 1.2 s), moved to 10 km, 1000 km and 100 m inside
// the position limit 1e7 m (along the diagonal, so both coordinates are large), and beyond that limit.
// What used to go wrong: Box2D keeps positions in float; at 10 km one float step is ~1e-3 m, larger than the static
// overlap m g cos(theta) / Kn = 6.7e-4 m, so a float state loses the contact. debrisbox keeps the state in double
// and uses Box2D only for candidate pairs, with boxes rounded outwards to float.
// Asserted:
//  - at each distance, a and alpha R within 1 % of the closed forms (the incline test's tolerance: the fit window
//    starts after the contact transient, and the leapfrog's O(dt) error is ~omega dt / 2 of the bounce, which the
//    heavy wall damping removes), and within a distance-dependent tolerance of the same run at the origin. The
//    double spacing in each coordinate (d / sqrt 2 along the diagonal: 9.1e-13 m at 10 km, 1.2e-10 m at 1000 km,
//    9.3e-10 m at 1e7 m) against the static overlap is the relative error of the normal force, and so of the
//    friction (sliding); rolling does not depend on Fn to first order. The tolerance is 100 times that ratio:
//    1.4e-7 at 10 km, 1.7e-5 at 1000 km, 1.4e-4 at 1e7 m (measured when written: below 1e-9 everywhere, the
//    rounding errors average out; a float state would be off by ~1e-1).
//  - what the broad phase's float boxes cost far out: only coarseness. A float step is 2^-10 m at 7 km, 0.0625 m at
//    700 km, 0.5 m at 7000 km (each coordinate), and each side of a box is rounded outwards by up to one step, so a
//    0.6 m disk's box grows to up to 1.6 m near the limit and gets more candidates, never fewer; the law then
//    decides from the exact double distance, so the physics above is unchanged. A single disk on one wall element
//    has one candidate wherever it is, so the cost itself is not asserted here.
//  - beyond 1e7 m the scene is refused at load, naming the JSON path of the first point beyond it: the disk's
//    position when it is beyond, else the wall point (a scene whose disk is 4.2 m inside the limit and whose wall
//    ends 10.5 m beyond it).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "common/line_fit.h"
#include "common/scene_error.h"
#include "physics/physics_fixture.h"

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

// The incline scene with its upper end at (x0, y0), as tests/physics/incline_test.cpp builds it.
std::string incline_scene(double mu, double x0, double y0) {
  const double ux = std::cos(kTheta), uy = -std::sin(kTheta);
  const double nx = -uy, ny = ux;
  const double m = 2500.0 * M_PI * kR * kR;
  const double overlap = m * kG * std::cos(kTheta) / kKn;
  const double px = x0 + 2.0 * ux + (kR - overlap) * nx, py = y0 + 2.0 * uy + (kR - overlap) * ny;
  char json[2048];
  std::snprintf(json, sizeof json, R"({
    "particles": {"list": [{"position": [%.17g, %.17g], "radius": %g}]},
    "geometry": {"walls": [{"name": "incline", "points": [[%.17g, %.17g], [%.17g, %.17g]], "element_length": 1000}]},
    "contact": {"particle_particle": {"kn": 9e6, "ks": 3e6, "mu": %g, "restitution": 0.05},
                "particle_wall": {"kn": %g, "ks": 3e6, "mu": %g, "restitution": 0.05}},
    "time": {"dt": 1e-4, "end": 2, "output_interval": 0.01}})",
                px, py, kR, x0, y0, x0 + 60.0 * ux, y0 + 60.0 * uy, mu, kKn, mu);
  return json;
}

Motion run_incline(double mu, double distance) {
  const double x0 = distance / std::sqrt(2.0), y0 = x0;
  const double ux = std::cos(kTheta), uy = -std::sin(kTheta);
  auto sim = testing::make_simulation(incline_scene(mu, x0, y0));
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

// 100 x (the double spacing at `distance` along the diagonal) / the static overlap, at least 1e-9.
double tolerance_against_origin(double distance) {
  const double m = 2500.0 * M_PI * kR * kR;
  const double overlap = m * kG * std::cos(kTheta) / kKn;
  const double spacing = std::ldexp(1.0, std::ilogb(distance / std::sqrt(2.0)) - 52);
  return std::max(1e-9, 100.0 * spacing / overlap);
}

class FarIncline : public ::testing::TestWithParam<double> {};

TEST_P(FarIncline, RollingAndSlidingKeepTheirAccelerations) {
  const double distance = GetParam();
  const double rolling = 2.0 / 3.0 * kG * std::sin(kTheta);
  const double sliding = kG * (std::sin(kTheta) - 0.1 * std::cos(kTheta)), spin = 2.0 * 0.1 * kG * std::cos(kTheta);
  const double tol = tolerance_against_origin(distance);
  const Motion roll = run_incline(0.5, distance), slide = run_incline(0.1, distance);
  EXPECT_NEAR(roll.a, rolling, 0.01 * rolling);
  EXPECT_NEAR(roll.alpha_r, rolling, 0.01 * rolling);
  EXPECT_NEAR(slide.a, sliding, 0.01 * sliding);
  EXPECT_NEAR(slide.alpha_r, spin, 0.01 * spin);
  const Motion roll0 = run_incline(0.5, 0.0), slide0 = run_incline(0.1, 0.0);
  EXPECT_NEAR(roll.a, roll0.a, tol * roll0.a) << "tolerance " << tol;
  EXPECT_NEAR(roll.alpha_r, roll0.alpha_r, tol * roll0.alpha_r) << "tolerance " << tol;
  EXPECT_NEAR(slide.a, slide0.a, tol * slide0.a) << "tolerance " << tol;
  EXPECT_NEAR(slide.alpha_r, slide0.alpha_r, tol * slide0.alpha_r) << "tolerance " << tol;
}

INSTANTIATE_TEST_SUITE_P(HardFarFromTheOrigin, FarIncline, ::testing::Values(1e4, 1e6, 1e7 - 100.0),
                         [](const ::testing::TestParamInfo<double>& p) {
                           return p.param < 1e5 ? std::string("TenKilometres")
                                  : p.param < 1e7 - 1e3 ? std::string("ThousandKilometres")
                                                        : std::string("HundredMetresInsideTheLimit");
                         });

std::string refusal_path(double distance) {
  const double x0 = distance / std::sqrt(2.0), y0 = x0;
  try {
    load_scene_text(incline_scene(0.5, x0, y0), "far.json");
  } catch (const SceneError& e) {
    EXPECT_NE(e.expected().find("within 1e+07 m of the origin"), std::string::npos) << e.what();
    return e.json_path();
  }
  return "accepted";
}

TEST(HardFarFromTheOrigin, BeyondTheLimitIsRefusedNamingThePoint) {
  // The disk is 0.8 m further from the origin than the wall's upper end, and the wall's lower end 15.5 m
  // further (its direction (cos 30, -sin 30) has a component 0.259 along the diagonal).
  EXPECT_EQ(refusal_path(2e7), "/particles/list/0/position");
  EXPECT_EQ(refusal_path(1e7 - 5.0), "/geometry/walls/0/points/1");
  EXPECT_EQ(refusal_path(1e7 - 100.0), "accepted");
}

}  // namespace
}  // namespace debrisbox
