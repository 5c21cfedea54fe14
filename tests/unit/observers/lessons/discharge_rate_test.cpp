// Lesson measure "discharge_rate" (src/observers/lessons/discharge_rate.h) on a hand-made discharge: a silo of
// sixteen disks, one per bin, emptied one disk per output interval, gives W = the disk's mass over the interval
// exactly, over the steady window only (after `skip`, until `to_fraction` of the mass has passed), a disk that
// left the domain counting as passed and a fixed disk never; Beverloo's W from the outlet, the disks' diameter
// and the fill's bulk density; a flow that stops is "clogged", too short a window gives no value; its parameters
// are refused at their path.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "unit/observers/lesson_feed.h"

namespace debrisbox {
namespace {

using test_support::LessonFeed;
using test_support::place;

constexpr double kR = 1.0 / 64.0;        // m, the mobile disks' radius; d = 1/32 m
constexpr double kInterval = 0.0625;     // s between output times
constexpr double kFillTop = 0.25;        // m, the top of every mobile disk at the start
constexpr int kDisks = 16;

// A silo 1 m wide with an outlet from x = 0.375 to 0.625 m at y = 0 (D = 0.25 m), sixteen mobile disks (ids 0-15)
// at the start, one in each of the sixteen bins of 2 d, and a larger fixed disk (id 16) in the silo above them.
std::string members() {
  std::string list;
  for (int k = 0; k < kDisks; ++k) {
    list += R"({"position": [)" + std::to_string(0.03125 + 0.0625 * k) + ", " + std::to_string(kFillTop - kR) +
            R"(], "radius": 0.015625}, )";
  }
  return R"("gravity": [0, -9.81],
    "particles": {"list": [)" + list + R"({"position": [0.5, 0.5], "radius": 0.05, "fixed": true}]},
    "geometry": {"walls": [{"name": "left", "points": [[0, 1], [0, 0], [0.375, 0]]},
                           {"name": "right", "points": [[0.625, 0], [1, 0], [1, 1]]},
                           {"name": "high", "points": [[0.625, 0.125], [1, 0.125]]},
                           {"name": "behind", "points": [[0.25, 0], [1, 0]]}]},
    "contact": {"particle_particle": {"kn": 1e6, "ks": 5e5, "mu": 0.5, "restitution": 0.5},
                "particle_wall": {"kn": 1e6, "ks": 5e5, "mu": 0.5, "restitution": 0.5}},
    "time": {"dt": 1e-4, "end": 2})";
}

// Output rows j = 0 .. last at t = j * kInterval with passed(j) disks gone: the even ones below the outlet, the
// odd ones out of the domain (removed where they stood, inside the silo).
template <class Passed>
void feed_discharge(LessonFeed& feed, ParticleState s, int last, Passed passed) {
  feed.start(s, 0.0);
  for (int j = 1; j <= last; ++j) {
    for (int k = 0; k < std::min(passed(j), kDisks); ++k) {
      if (k % 2 == 0) {
        place(s, static_cast<std::size_t>(k), 0.5, -0.25, 0.0, -2.0);
      } else {
        s.alive[static_cast<std::size_t>(k)] = 0;
      }
    }
    feed.row(s, j * kInterval);
  }
}

// The window from skip = 2 intervals while at most 8.5 of the 16 disks have passed (8 after row 9).
const char* const kParameters = R"({"left": "left", "right": "right", "skip": 0.125, "to_fraction": 0.53125})";

TEST(DischargeRate, OneDiskPerIntervalIsTheDisksMassOverTheIntervalAgainstBeverloo) {
  const Scene scene = test_support::load_lesson_scene(members(), "discharge_rate", kParameters);
  LessonFeed feed(scene);
  const ParticleState start = initial_state(scene);
  const double m = start.mass[0];
  feed_discharge(feed, start, 20, [](int j) { return std::max(0, j - 1); });
  const nlohmann::json r = feed.measured();
  EXPECT_NEAR(r.at("value").get<double>(), m / kInterval, 1e-9 * m / kInterval);
  EXPECT_EQ(r.at("flow"), "steady");
  EXPECT_EQ(r.at("window_s"), nlohmann::json::array({0.125, 0.5625}));
  for (const nlohmann::json& q : r.at("quarter_rates")) {
    EXPECT_NEAR(q.get<double>(), m / kInterval, 1e-9 * m / kInterval);
  }
  EXPECT_NEAR(r.at("rate_standard_error").get<double>(), 0.0, 1e-9 * m / kInterval);
  EXPECT_NEAR(r.at("fit_rms_kg_per_m").get<double>(), 0.0, 1e-9 * m);
  EXPECT_DOUBLE_EQ(r.at("mass_passed_at_end_kg_per_m").get<double>(), kDisks * m);
  // Beverloo: W = 1.2 rho_b sqrt(g) (D - 2.2 d)^1.5, rho_b = 16 m / (1 m x 0.25 m); the fixed disk is not fill.
  EXPECT_EQ(r.at("outlet_width_m"), 0.25);
  EXPECT_EQ(r.at("grain_diameter_m"), 0.03125);
  EXPECT_EQ(r.at("outlet_over_d"), 8.0);
  EXPECT_EQ(r.at("silo_width_m"), 1.0);
  EXPECT_EQ(r.at("fill_height_m"), kFillTop);
  EXPECT_DOUBLE_EQ(r.at("silo_mass_kg_per_m").get<double>(), kDisks * m);
  const double rho_b = kDisks * m / (1.0 * kFillTop);
  EXPECT_DOUBLE_EQ(r.at("bulk_density_kg_per_m3").get<double>(), rho_b);
  const double beverloo = rho_b * std::sqrt(9.81) * std::pow(0.25 - 2.2 * 0.03125, 1.5);
  EXPECT_NEAR(r.at("expected_value").get<double>(), 1.2 * beverloo, 1e-12 * beverloo);
  EXPECT_NEAR(r.at("beverloo_C_with_k_2.2").get<double>(), (m / kInterval) / beverloo, 1e-9);
}

TEST(DischargeRate, AResumeMidDischargeMeasuresTheSame) {
  const Scene scene = test_support::load_lesson_scene(members(), "discharge_rate", kParameters);
  const auto passed = [](int j) { return std::max(0, j - 1); };
  LessonFeed whole(scene), resumed(scene);
  feed_discharge(whole, initial_state(scene), 20, passed);
  feed_discharge(resumed, initial_state(scene), 6, passed);
  resumed.checkpoint_and_resume();
  ParticleState s = resumed.simulation().state();
  for (int j = 7; j <= 20; ++j) {
    for (int k = 0; k < std::min(passed(j), kDisks); ++k) s.alive[static_cast<std::size_t>(k)] = 0;
    resumed.row(s, j * kInterval);
  }
  EXPECT_EQ(resumed.measured(), whole.measured());
}

TEST(DischargeRate, AFlowThatStopsIsClogged) {
  const Scene scene = test_support::load_lesson_scene(members(), "discharge_rate", kParameters);
  LessonFeed feed(scene);
  feed_discharge(feed, initial_state(scene), 20, [](int j) { return std::clamp(j - 1, 0, 3); });
  const nlohmann::json r = feed.measured();
  EXPECT_EQ(r.at("flow"), "clogged");
  EXPECT_NEAR(r.at("quarter_rates").back().get<double>(), 0.0, 1e-9 * initial_state(scene).mass[0] / kInterval);
  EXPECT_EQ(r.at("window_s"), nlohmann::json::array({0.125, 1.25})) << "never 8.5 disks: the window runs to the end";
}

TEST(DischargeRate, FewerThanFiveRowsInTheSteadyWindowGiveNoValue) {
  const Scene scene = test_support::load_lesson_scene(members(), "discharge_rate", kParameters);
  LessonFeed feed(scene);
  feed_discharge(feed, initial_state(scene), 5, [](int j) { return std::max(0, j - 1); });  // rows j = 2 .. 5
  const nlohmann::json r = feed.measured();
  EXPECT_TRUE(r.at("value").is_null());
  EXPECT_NE(r.at("why").get<std::string>().find("fewer than 5 output rows"), std::string::npos);
  EXPECT_FALSE(r.contains("flow"));
}

TEST(DischargeRate, RefusesBadParametersAtTheirPath) {
  const auto path = [](const std::string& parameters) {
    return test_support::lesson_refusal(members(), "discharge_rate", parameters).json_path();
  };
  EXPECT_EQ(path(R"({"right": "right"})"), "/lesson/parameters/left");
  EXPECT_EQ(path(R"({"left": "left", "right": "floor"})"), "/lesson/parameters/right");
  EXPECT_EQ(path(R"({"left": "left", "right": "high"})"), "/lesson/parameters/right") << "not level with the left";
  EXPECT_EQ(path(R"({"left": "left", "right": "behind"})"), "/lesson/parameters/right") << "not right of the left";
  EXPECT_EQ(path(R"({"left": "left", "right": "right", "skip": -0.1})"), "/lesson/parameters/skip");
  EXPECT_EQ(path(R"({"left": "left", "right": "right", "to_fraction": 0})"), "/lesson/parameters/to_fraction");
  EXPECT_EQ(path(R"({"left": "left", "right": "right", "to_fraction": 1.5})"), "/lesson/parameters/to_fraction");
  EXPECT_EQ(path(R"({"left": "left", "right": "right", "outlet": 1})"), "/lesson/parameters/outlet");
  EXPECT_NO_THROW(check_lesson(test_support::load_lesson_scene(
      members(), "discharge_rate", R"({"left": "left", "right": "right", "to_fraction": 1})")));
}

}  // namespace
}  // namespace debrisbox
