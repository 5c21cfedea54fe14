// Lesson measure "bounce_heights" (src/observers/lessons/bounce_heights.h) on hand-made drops: each disk's first
// rebound height over its drop height, both above the height at which it touches the bed, against e_clip^2 of
// its own contact with the bed (its pair's restitution, else the default class's); a disk whose rebound has not
// reached its top leaves the value null; fixed disks are not measured; its parameters are refused at their path.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "model/contact_law.h"
#include "unit/observers/lesson_feed.h"
#include "unit/support/temp_dir.h"

namespace debrisbox {
namespace {

using test_support::LessonFeed;
using test_support::place;

constexpr double kR = 0.125;  // m, every disk's radius (binary fractions: the heights are exact)

// Disk 0 (no material: the default class, e = 0.5) dropped from 1 m, disk 1 (rubber: the rubber-rock pair,
// e = 0.8) from 0.5 m above touching the rock bed at y = 0, disk 2 fixed.
const std::string kMembers = R"(
    "particles": {"list": [{"position": [0, 1.125], "radius": 0.125},
                           {"position": [1, 0.625], "radius": 0.125, "material": "rubber"},
                           {"position": [2, 0.5], "radius": 0.125, "fixed": true}]},
    "geometry": {"walls": [{"name": "bed", "points": [[-1, 0], [3, 0]], "material": "rock"},
                           {"name": "ramp", "points": [[3, 0], [4, 1]]}]},
    "contact": {"particle_particle": {"kn": 1e6, "ks": 5e5, "mu": 0.5, "restitution": 0.5},
                "particle_wall": {"kn": 1e6, "ks": 5e5, "mu": 0.5, "restitution": 0.5},
                "materials": ["rubber", "rock"],
                "pairs": [{"materials": ["rubber", "rock"], "kn": 1e6, "ks": 5e5, "mu": 0.5, "restitution": 0.8}]},
    "time": {"dt": 1e-4, "end": 1})";

// Disk i's height h above touching the bed, moving at vy.
void at_height(ParticleState& s, std::size_t i, double h, double vy) { place(s, i, s.x[i], h + kR, 0.0, vy); }

// The drops: disk 0 rises back to 0.25 m (h1/h0 = 1/4), disk 1 to 0.3125 m (h1/h0 = 5/8). With `resume`, a
// checkpoint and a resume while both are rising.
void feed_drops(LessonFeed& feed, ParticleState s, bool resume = false) {
  feed.start(s, 0.0);
  const double heights[][4] = {
      // h0, vy0, h1, vy1 after each step: falling, in contact, leaving the bed, rising, at the top, falling back
      {0.5, -3.0, 0.25, -2.0}, {-0.001, -4.0, -0.001, -3.0}, {-0.0005, 2.0, 0.0, 1.0},
      {0.125, 1.0, 0.25, 1.0}, {0.25, 0.1, 0.3125, 0.01}, {0.2, -0.1, 0.3, -0.1}};
  for (int k = 0; k < 6; ++k) {
    at_height(s, 0, heights[k][0], heights[k][1]);
    at_height(s, 1, heights[k][2], heights[k][3]);
    if (k == 3) {
      feed.row(s, 0.05);
      if (resume) feed.checkpoint_and_resume();
    } else {
      feed.step(s, 1e-4 * (k + 1));
    }
  }
  feed.row(s, 0.1);
}

TEST(BounceHeights, EachDisksRatioIsItsReboundOverItsDropAgainstItsOwnClippedRestitution) {
  const Scene scene = test_support::load_lesson_scene(kMembers, "bounce_heights", R"({"bed": "bed"})");
  LessonFeed feed(scene);
  feed_drops(feed, initial_state(scene));
  const nlohmann::json m = feed.measured();
  const nlohmann::json& d = m.at("disks");
  ASSERT_EQ(d.size(), 2u) << "the fixed disk is not measured";
  EXPECT_EQ(d[0].at("particle"), 0);
  EXPECT_EQ(d[0].at("restitution"), 0.5);
  EXPECT_EQ(d[0].at("drop_height_m"), 1.0);
  EXPECT_EQ(d[0].at("rebound_height_m"), 0.25);
  EXPECT_EQ(d[0].at("ratio"), 0.25);
  EXPECT_FALSE(d[0].contains("material"));
  EXPECT_EQ(d[1].at("restitution"), 0.8);
  EXPECT_EQ(d[1].at("material"), "rubber");
  EXPECT_EQ(d[1].at("drop_height_m"), 0.5);
  EXPECT_EQ(d[1].at("ratio"), 0.625);
  const double c0 = std::pow(clipped_restitution(0.5), 2), c1 = std::pow(clipped_restitution(0.8), 2);
  EXPECT_DOUBLE_EQ(d[0].at("e_clip_squared").get<double>(), c0);
  EXPECT_DOUBLE_EQ(d[1].at("e_clip_squared").get<double>(), c1);
  EXPECT_DOUBLE_EQ(d[1].at("e_squared").get<double>(), 0.64);
  EXPECT_GT(c0, 0.25) << "the no-tension clip returns more than e^2";
  EXPECT_DOUBLE_EQ(m.at("value").get<double>(), std::max(std::abs(0.25 / c0 - 1.0), std::abs(0.625 / c1 - 1.0)));
  EXPECT_EQ(m.at("expected_value"), 0.0);
  EXPECT_EQ(m.at("plot").at("curves"), nlohmann::json::parse(R"j(["e = 0.5 (default class)", "e = 0.8"])j"));
  EXPECT_FALSE(m.contains("why"));
}

TEST(BounceHeights, AResumeMidBounceMeasuresTheSame) {
  const Scene scene = test_support::load_lesson_scene(kMembers, "bounce_heights", R"({"bed": "bed"})");
  LessonFeed whole(scene), resumed(scene);
  feed_drops(whole, initial_state(scene));
  feed_drops(resumed, initial_state(scene), true);
  EXPECT_EQ(resumed.measured(), whole.measured());
}

TEST(BounceHeights, LessonCsvHoldsEachDisksHeightAtTheOutputTimes) {
  const Scene scene = test_support::load_lesson_scene(kMembers, "bounce_heights", R"({"bed": "bed"})");
  const test_support::TempDir dir("bounce_heights");
  LessonFeed feed(scene, dir.path());
  feed_drops(feed, initial_state(scene));
  feed.measure().write_files(feed.simulation(), Observer::Stage::end);
  std::ifstream in(dir / "lesson.csv");
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(text.str(), "# lesson test\ntime_s,height_0_m,height_1_m,height_2_m\n0,1,0.5,0.375\n"
                        "0.05,0.125,0.25,0.375\n0.1,0.2,0.3,0.375\n");
}

TEST(BounceHeights, ADiskThatNeverBouncesLeavesTheValueNull) {
  const Scene scene = test_support::load_lesson_scene(kMembers, "bounce_heights", R"({"bed": "bed"})");
  LessonFeed feed(scene);
  ParticleState s = initial_state(scene);
  feed.start(s, 0.0);
  at_height(s, 0, 0.5, -3.0);   // still falling at the end
  at_height(s, 1, -0.001, -0.5);  // on the bed, never leaving it
  feed.row(s, 0.05);
  const nlohmann::json m = feed.measured();
  EXPECT_TRUE(m.at("value").is_null());
  EXPECT_NE(m.at("why").get<std::string>().find("run longer"), std::string::npos);
  for (const nlohmann::json& d : m.at("disks")) {
    EXPECT_TRUE(d.contains("why")) << d.dump();
    EXPECT_EQ(d.at("rebound_height_m"), 0.0) << d.dump();
  }
}

TEST(BounceHeights, OneDiskStillRisingAtTheEndLeavesTheValueNullAndNamesIt) {
  const Scene scene = test_support::load_lesson_scene(kMembers, "bounce_heights", R"({"bed": "bed"})");
  LessonFeed feed(scene);
  ParticleState s = initial_state(scene);
  feed.start(s, 0.0);
  const double steps[][4] = {{-0.001, -1.0, -0.001, -1.0}, {0.0, 1.0, 0.0, 1.0}, {0.25, -1.0, 0.125, 0.5}};
  for (const auto& k : steps) {
    at_height(s, 0, k[0], k[1]);
    at_height(s, 1, k[2], k[3]);
    feed.step(s, 0.01);
  }
  feed.row(s, 0.05);
  const nlohmann::json m = feed.measured();
  EXPECT_TRUE(m.at("value").is_null());
  EXPECT_FALSE(m.at("disks")[0].contains("why")) << "disk 0 finished its rebound";
  EXPECT_EQ(m.at("disks")[0].at("ratio"), 0.25);
  EXPECT_TRUE(m.at("disks")[1].contains("why"));
}

TEST(BounceHeights, RefusesBadParametersAtTheirPath) {
  const auto path = [](const std::string& parameters) {
    return test_support::lesson_refusal(kMembers, "bounce_heights", parameters).json_path();
  };
  EXPECT_EQ(path(""), "/lesson/parameters/bed");
  EXPECT_EQ(path(R"({"bed": "floor"})"), "/lesson/parameters/bed");
  EXPECT_EQ(path(R"({"bed": "ramp"})"), "/lesson/parameters/bed") << "a wall that is not level";
  EXPECT_EQ(path(R"({"bed": 3})"), "/lesson/parameters/bed");
  EXPECT_EQ(path(R"({"bed": "bed", "wall": "bed"})"), "/lesson/parameters/wall");
  const SceneError generated = test_support::lesson_refusal(R"(
    "particles": {"generator": {"region": {"min": [0, 1], "max": [1, 2]}, "count": 3, "median_radius": 0.1,
                                "sigma": 0.1, "min_radius": 0.05, "max_radius": 0.15}},
    "geometry": {"walls": [{"name": "bed", "points": [[-1, 0], [3, 0]]}]},
    "contact": {"particle_particle": {"kn": 1e6, "ks": 5e5, "mu": 0.5, "restitution": 0.5},
                "particle_wall": {"kn": 1e6, "ks": 5e5, "mu": 0.5, "restitution": 0.5}},
    "time": {"dt": 1e-4, "end": 1})",
                                                            "bounce_heights", R"({"bed": "bed"})");
  EXPECT_EQ(generated.json_path(), "/particles/generator") << "the measure names the disks by their rows";
  EXPECT_EQ(generated.file(), "lesson.json");
}

}  // namespace
}  // namespace debrisbox
