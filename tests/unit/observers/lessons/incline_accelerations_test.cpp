// Lesson measure "incline_accelerations" (src/observers/lessons/incline_accelerations.h) on hand-made runs down a
// 30 degree bed: each disk's acceleration is the slope of its along-slope velocity at the output times from
// fit_from on at which it touches the bed, against rolling (2/3) g sin theta (mu >= tan theta / 3), sliding
// g (sin theta - mu cos theta) or rolling against a rolling resistance (2/3) g (sin theta - mu_r cos theta), with
// each disk's own law with the bed; the value is the largest relative error; the same incline made by tilted
// gravity over a level bed measures the same; a disk that never touches the bed leaves the value null; its
// parameters are refused at their path.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "unit/observers/lesson_feed.h"

namespace debrisbox {
namespace {

using test_support::LessonFeed;
using test_support::place;

constexpr double kG = 9.81, kR = 0.1;
const double kSin = 0.5, kCos = std::sqrt(3.0) / 2.0;

// Disk 0: no material, the default wall class (mu 0.5: rolls); 1 ice on the rock bed (mu 0.1: slides);
// 2 rubber (mu 0.5, mu_r 0.1: rolls against its resistance); 3 fixed; 4 no material, hopping.
// `bed` is the bed's points, `gravity` the scene's gravity.
std::string members(const std::string& bed, const std::string& gravity) {
  return R"("gravity": )" + gravity + R"(,
    "particles": {"list": [{"position": [0, 5], "radius": 0.1}, {"position": [1, 5], "radius": 0.1, "material": "ice"},
                           {"position": [2, 5], "radius": 0.1, "material": "rubber"},
                           {"position": [3, 5], "radius": 0.1, "fixed": true}, {"position": [4, 5], "radius": 0.1}]},
    "geometry": {"walls": [{"name": "bed", "points": )" + bed + R"(, "material": "rock"},
                           {"name": "bent", "points": [[0, 0], [1, -1], [2, -1]]},
                           {"name": "box", "points": [[0, 0], [1, -1], [2, 0]], "closed": true},
                           {"name": "level", "points": [[0, -10], [10, -10]]},
                           {"name": "upright", "points": [[20, 0], [20, 10]]}]},
    "contact": {"particle_particle": {"kn": 1e6, "ks": 5e5, "mu": 0.5, "restitution": 0.5},
                "particle_wall": {"kn": 1e6, "ks": 5e5, "mu": 0.5, "restitution": 0.5},
                "materials": ["rock", "ice", "rubber"],
                "pairs": [{"materials": ["ice", "rock"], "kn": 1e6, "ks": 5e5, "mu": 0.1, "restitution": 0.5},
                          {"materials": ["rubber", "rock"], "kn": 1e6, "ks": 5e5, "mu": 0.5, "restitution": 0.5,
                           "rolling_resistance": 0.1}]},
    "time": {"dt": 1e-4, "end": 1})";
}
const std::string kTiltedBed = "[[0, 0], [8.660254037844387, -5]]";
const std::string kDown = "[0, -9.81]";
const char* const kParameters = R"({"bed": "bed"})";

// The frame of the incline: t downhill along the bed from its first point p, n away from it on the disks' side.
struct Incline {
  double px, py, tx, ty, nx, ny;
};
const Incline kTilted{0.0, 0.0, kCos, -kSin, kSin, kCos};
const Incline kLevel{0.0, 0.0, 1.0, 0.0, 0.0, 1.0};

// Disk i `along` down the bed moving at v along it, `gap` clear of it (a micrometre into it when 0).
void on_incline(ParticleState& s, std::size_t i, const Incline& f, double along, double v, double gap = 0.0) {
  const double off = kR + (gap > 0.0 ? gap : -1e-6);
  place(s, i, f.px + along * f.tx + off * f.nx, f.py + along * f.ty + off * f.ny, v * f.tx, v * f.ty);
}

const double kRolls = (2.0 / 3.0) * kG * kSin, kSlides = kG * (kSin - 0.1 * kCos),
             kResisted = (2.0 / 3.0) * kG * (kSin - 0.1 * kCos);
// Each disk's acceleration in the series, relative to its expected one: 1 + error.
const double kFactor[5] = {1.01, 0.98, 1.005, 0.0, 1.0};
const double kExpected[5] = {kRolls, kSlides, kResisted, 0.0, kRolls};

// Rows at 0 and 0.025 s (before fit_from: velocities that would spoil any fit), then at 0.05-0.2 s with each
// disk at v = a t; disk 4 is off the bed at 0.15 s (moving at a speed that would spoil its fit). Disk 0 rolls
// without slip at the end (omega = -v / r), the others do not turn.
void feed_incline(LessonFeed& feed, const Scene& scene, const Incline& f) {
  ParticleState s = initial_state(scene);
  for (std::size_t i : {0u, 1u, 2u, 4u}) on_incline(s, i, f, static_cast<double>(i), 0.0);
  feed.start(s, 0.0);
  for (std::size_t i : {0u, 1u, 2u, 4u}) on_incline(s, i, f, static_cast<double>(i), 50.0);
  feed.row(s, 0.025);
  for (double t : {0.05, 0.1, 0.15, 0.2}) {
    for (std::size_t i : {0u, 1u, 2u, 4u}) {
      const double v = kExpected[i] * kFactor[i] * t;
      if (i == 4 && t == 0.15) {
        on_incline(s, i, f, 4.0, 99.0, 0.01);
      } else {
        on_incline(s, i, f, static_cast<double>(i) + 0.5 * v * t, v);
      }
    }
    s.omega[0] = -(s.vx[0] * f.tx + s.vy[0] * f.ty) / kR;
    feed.row(s, t);
  }
}

void expect_incline_measured(const nlohmann::json& m) {
  EXPECT_NEAR(m.at("value").get<double>(), 0.02, 1e-9) << "disk 1's error, the largest";
  EXPECT_NEAR(m.at("incline_deg").get<double>(), 30.0, 1e-9);
  EXPECT_NEAR(m.at("g_m_per_s2").get<double>(), kG, 1e-12);
  const nlohmann::json& d = m.at("disks");
  ASSERT_EQ(d.size(), 4u) << "the fixed disk is not measured";
  const char* motion[] = {"rolls", "slides", "rolls", "", "rolls"};
  for (std::size_t k = 0; k < 4; ++k) {
    const std::size_t i = d[k].at("particle").get<std::size_t>();
    EXPECT_EQ(d[k].at("expected_motion"), motion[i]) << i;
    EXPECT_NEAR(d[k].at("expected_acceleration_m_per_s2").get<double>(), kExpected[i], 1e-12) << i;
    EXPECT_NEAR(d[k].at("acceleration_m_per_s2").get<double>(), kExpected[i] * kFactor[i], 1e-9) << i;
    EXPECT_NEAR(d[k].at("relative_error").get<double>(), kFactor[i] - 1.0, 1e-9) << i;
  }
  EXPECT_EQ(d[3].at("particle"), 4);
  EXPECT_EQ(d[3].at("fit_points"), 3) << "off the bed at 0.15 s";
  EXPECT_EQ(d[0].at("fit_points"), 4) << "0.05-0.2 s";
  EXPECT_NEAR(d[0].at("mu_threshold").get<double>(), std::tan(M_PI / 6.0) / 3.0, 1e-12);
  EXPECT_NEAR(d[2].at("mu_threshold").get<double>(), (std::tan(M_PI / 6.0) + 0.2) / 3.0, 1e-12);
  EXPECT_EQ(d[2].at("rolling_resistance"), 0.1);
  EXPECT_EQ(d[1].at("material"), "ice");
  EXPECT_FALSE(d[0].contains("material"));
  EXPECT_NEAR(d[0].at("final_slip_speed_m_per_s").get<double>(), 0.0, 1e-12) << "rolling without slip";
  EXPECT_NEAR(d[1].at("final_slip_speed_m_per_s").get<double>(), kSlides * 0.98 * 0.2, 1e-12) << "sliding";
}

TEST(InclineAccelerations, EachDisksAccelerationAgainstItsOwnLawOnA30DegreeBed) {
  const Scene scene = test_support::load_lesson_scene(members(kTiltedBed, kDown), "incline_accelerations", kParameters);
  LessonFeed feed(scene);
  feed_incline(feed, scene, kTilted);
  expect_incline_measured(feed.measured());
}

TEST(InclineAccelerations, TiltedGravityOverALevelBedIsTheSameIncline) {
  const Scene scene = test_support::load_lesson_scene(members("[[0, 0], [10, 0]]", "[4.905, -8.495709211125344]"),
                                                      "incline_accelerations", kParameters);
  LessonFeed feed(scene);
  feed_incline(feed, scene, kLevel);
  expect_incline_measured(feed.measured());
}

TEST(InclineAccelerations, AResumeMidRunMeasuresTheSame) {
  const Scene scene = test_support::load_lesson_scene(members(kTiltedBed, kDown), "incline_accelerations", kParameters);
  LessonFeed whole(scene), resumed(scene);
  feed_incline(whole, scene, kTilted);
  ParticleState s = initial_state(scene);
  resumed.start(s, 0.0);
  for (double t : {0.05, 0.1}) {
    for (std::size_t i : {0u, 1u, 2u, 4u}) on_incline(s, i, kTilted, 1.0 * i, kExpected[i] * kFactor[i] * t);
    resumed.row(s, t);
  }
  resumed.checkpoint_and_resume();
  for (double t : {0.15, 0.2}) {
    for (std::size_t i : {0u, 1u, 2u, 4u}) {
      on_incline(s, i, kTilted, 1.0 * i, i == 4 && t == 0.15 ? 99.0 : kExpected[i] * kFactor[i] * t,
                 i == 4 && t == 0.15 ? 0.01 : 0.0);
    }
    resumed.row(s, t);
  }
  const nlohmann::json a = whole.measured().at("disks"), b = resumed.measured().at("disks");
  for (std::size_t k = 0; k < 4; ++k) {
    EXPECT_NEAR(b[k].at("acceleration_m_per_s2").get<double>(), a[k].at("acceleration_m_per_s2").get<double>(),
                1e-12);
  }
}

TEST(InclineAccelerations, ADiskNeverOnTheBedLeavesTheValueNull) {
  const Scene scene = test_support::load_lesson_scene(members(kTiltedBed, kDown), "incline_accelerations", kParameters);
  LessonFeed feed(scene);
  ParticleState s = initial_state(scene);
  feed.start(s, 0.0);
  for (double t : {0.05, 0.1, 0.15}) {
    for (std::size_t i : {0u, 1u, 2u}) on_incline(s, i, kTilted, 1.0 * i, kRolls * t);
    on_incline(s, 4, kTilted, 4.0, 0.0, 0.5);  // thrown clear of the bed
    feed.row(s, t);
  }
  const nlohmann::json m = feed.measured();
  EXPECT_TRUE(m.at("value").is_null());
  EXPECT_EQ(m.at("why"), "a disk was not on the bed long enough to fit its acceleration");
  EXPECT_TRUE(m.at("disks")[3].at("acceleration_m_per_s2").is_null());
  EXPECT_EQ(m.at("disks")[3].at("why"), "fewer than 3 output times on the bed after fit_from");
  EXPECT_NEAR(m.at("disks")[0].at("acceleration_m_per_s2").get<double>(), kRolls, 1e-9);
}

TEST(InclineAccelerations, RefusesBadParametersAtTheirPath) {
  const auto path = [](const std::string& parameters, const std::string& gravity = kDown) {
    return test_support::lesson_refusal(members(kTiltedBed, gravity), "incline_accelerations", parameters).json_path();
  };
  EXPECT_EQ(path(""), "/lesson/parameters/bed");
  EXPECT_EQ(path(R"({"bed": "floor"})"), "/lesson/parameters/bed");
  EXPECT_EQ(path(R"({"bed": "bent"})"), "/lesson/parameters/bed") << "a polyline";
  EXPECT_EQ(path(R"({"bed": "box"})"), "/lesson/parameters/bed") << "closed";
  EXPECT_EQ(path(R"({"bed": "level"})"), "/lesson/parameters/bed") << "level under vertical gravity";
  EXPECT_EQ(path(R"({"bed": "upright"})"), "/lesson/parameters/bed") << "vertical under vertical gravity";
  EXPECT_EQ(path(R"({"bed": "bed", "fit_from": -0.01})"), "/lesson/parameters/fit_from");
  EXPECT_EQ(path(R"({"bed": "bed", "fit_from": 1})"), "/lesson/parameters/fit_from") << "at /time/end";
  EXPECT_EQ(path(R"({"bed": "bed", "fit_to": 1})"), "/lesson/parameters/fit_to");
  EXPECT_NO_THROW(check_lesson(test_support::load_lesson_scene(members(kTiltedBed, "[4.905, -8.5]"),
                                                               "incline_accelerations", R"({"bed": "level"})")))
      << "a level bed under tilted gravity is an incline";
  const SceneError generated = test_support::lesson_refusal(R"(
    "particles": {"generator": {"region": {"min": [0, 1], "max": [1, 2]}, "count": 3, "median_radius": 0.1,
                                "sigma": 0.1, "min_radius": 0.05, "max_radius": 0.15}},
    "geometry": {"walls": [{"name": "bed", "points": [[0, 0], [8.660254037844386, -5]]}]},
    "contact": {"particle_particle": {"kn": 1e6, "ks": 5e5, "mu": 0.5, "restitution": 0.5},
                "particle_wall": {"kn": 1e6, "ks": 5e5, "mu": 0.5, "restitution": 0.5}},
    "time": {"dt": 1e-4, "end": 1})",
                                                            "incline_accelerations", kParameters);
  EXPECT_EQ(generated.json_path(), "/particles/generator") << "the measure names the disks by their rows";
}

}  // namespace
}  // namespace debrisbox
