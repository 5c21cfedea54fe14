// Lesson measure "runout" (src/observers/lessons/runout.h) on a hand-made collapse: a column 4 disks wide and 8
// high against the back wall (L0 = 0.5 m, H0 = 1 m, a = 2) spread into two layers 2 m long gives the runout
// (L_inf - L0) / L0 = 3 against Staron & Hinch's min(2.5 a, 3.25 a^0.7) = 5; a grain thrown beyond the gap and a
// fixed disk are not the pile; a front that creeps less than a tenth of the gap is at rest, one that moved in
// the last 0.1 s is not; no column at the back wall gives no value; its parameters are refused at their path.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "unit/observers/lesson_feed.h"

namespace debrisbox {
namespace {

using test_support::LessonFeed;
using test_support::place;

constexpr double kD = 0.125;  // m, the disks' diameter, and the gap of the parameters
constexpr int kColumn = 32, kThrown = 32, kFixed = 33;

// 32 disks (ids 0-31), a thrown grain (32) and a fixed disk (33), listed apart; the feed places them.
std::string members() {
  std::string list;
  for (int k = 0; k <= kFixed; ++k) {
    list += std::string(k ? ", " : "") + R"({"position": [)" + std::to_string(0.25 * k) + R"(, 20], "radius": 0.0625)" +
            (k == kFixed ? R"(, "fixed": true})" : "}");
  }
  return R"("particles": {"list": [)" + list + R"(]},
    "contact": {"particle_particle": {"kn": 1e6, "ks": 5e5, "mu": 0.5, "restitution": 0.5}},
    "time": {"dt": 1e-4, "end": 1})";
}
const char* const kParameters = R"({"gap": 0.125})";

// The 32 disks in `layers` layers from the floor (y = 0) against the back wall (x = 0), the thrown grain at
// x = `thrown` on the floor and the fixed disk just past the pile, high up.
ParticleState pile(const Scene& scene, int layers, double thrown = 3.0) {
  ParticleState s = initial_state(scene);
  const int across = kColumn / layers;
  for (int k = 0; k < kColumn; ++k) {
    place(s, static_cast<std::size_t>(k), 0.5 * kD + kD * (k % across), 0.5 * kD + kD * (k / across));
  }
  place(s, kThrown, thrown, 0.5 * kD);
  place(s, kFixed, kD * across + 0.5 * kD, 5.0);
  return s;
}

// Released at t = 0 (8 layers), spreading (4 layers at 0.1 s), spread (2 layers from 0.2 s on, the front
// creeping 0.01 m at 0.3 s, less than a tenth of the gap), rows until `end`.
void feed_collapse(LessonFeed& feed, const Scene& scene, double end) {
  feed.start(pile(scene, 8), 0.0);
  feed.row(pile(scene, 4), 0.1);
  ParticleState spread = pile(scene, 2);
  for (double t = 0.2; t <= end + 1e-9; t += 0.05) {
    if (t > 0.29) spread.x[15] = 1.9375 + 0.01;  // the front disk of the lower layer
    feed.row(spread, t);
  }
}

TEST(Runout, TheSpreadOfTheColumnOverItsLengthAgainstTheAspectRatio) {
  const Scene scene = test_support::load_lesson_scene(members(), "runout", kParameters);
  LessonFeed feed(scene);
  feed_collapse(feed, scene, 0.4);
  const nlohmann::json m = feed.measured();
  EXPECT_EQ(m.at("L0_m"), 0.5);
  EXPECT_EQ(m.at("H0_m"), 1.0);
  EXPECT_EQ(m.at("aspect_ratio"), 2.0);
  EXPECT_NEAR(m.at("L_inf_m").get<double>(), 2.01, 1e-12);
  EXPECT_NEAR(m.at("value").get<double>(), (2.01 - 0.5) / 0.5, 1e-12);
  EXPECT_EQ(m.at("final_height_m"), 0.25);
  EXPECT_EQ(m.at("expected_value"), 5.0) << "min(2.5 a, 3.25 a^0.7) at a = 2";
  EXPECT_EQ(m.at("expected_staron_hinch"), 5.0);
  EXPECT_DOUBLE_EQ(m.at("expected_lube").get<double>(), 2.4) << "min(1.2 a, 1.9 a^(2/3))";
  EXPECT_EQ(m.at("at_rest"), true);
  EXPECT_NEAR(m.at("front_still_since_s").get<double>(), 0.2, 1e-12);
  EXPECT_NEAR(m.at("end_s").get<double>(), 0.4, 1e-9);
}

TEST(Runout, AResumeMidCollapseMeasuresTheSame) {
  const Scene scene = test_support::load_lesson_scene(members(), "runout", kParameters);
  LessonFeed whole(scene), resumed(scene);
  feed_collapse(whole, scene, 0.4);
  resumed.start(pile(scene, 8), 0.0);
  resumed.row(pile(scene, 4), 0.1);
  resumed.checkpoint_and_resume();
  ParticleState spread = pile(scene, 2);
  for (double t = 0.2; t <= 0.4 + 1e-9; t += 0.05) {
    if (t > 0.29) spread.x[15] = 1.9375 + 0.01;
    resumed.row(spread, t);
  }
  EXPECT_EQ(resumed.measured(), whole.measured());
}

TEST(Runout, AFrontThatMovedInTheLastTenthOfASecondIsNotAtRest) {
  const Scene scene = test_support::load_lesson_scene(members(), "runout", kParameters);
  LessonFeed feed(scene);
  feed_collapse(feed, scene, 0.25);
  const nlohmann::json m = feed.measured();
  EXPECT_EQ(m.at("at_rest"), false);
  EXPECT_TRUE(m.at("value").is_null());
  EXPECT_EQ(m.at("why"), "the front was still moving at the end of the run: run longer (/time/end)");
  EXPECT_EQ(m.at("L_inf_m"), 2.0);
}

TEST(Runout, AGrainWithinTheGapIsPartOfThePile) {
  const Scene scene = test_support::load_lesson_scene(members(), "runout", kParameters);
  LessonFeed feed(scene);
  feed.start(pile(scene, 8), 0.0);
  feed.row(pile(scene, 2, 2.0 + 0.5 * kD + 0.1), 0.2);  // its left edge 0.1 m past the pile: within the gap
  feed.row(pile(scene, 2, 2.0 + 0.5 * kD + 0.1), 0.4);
  EXPECT_NEAR(feed.measured().at("L_inf_m").get<double>(), 2.0 + kD + 0.1, 1e-12);
}

TEST(Runout, NoColumnAtTheBackWallGivesNoValue) {
  const Scene scene = test_support::load_lesson_scene(members(), "runout", R"({"gap": 0.125, "back_wall_x": -1})");
  LessonFeed feed(scene);
  feed_collapse(feed, scene, 0.4);
  const nlohmann::json m = feed.measured();
  EXPECT_EQ(m.at("L0_m"), 0.0);
  EXPECT_TRUE(m.at("value").is_null());
  EXPECT_EQ(m.at("why"), "no column against the back wall at the start (check /lesson/parameters/back_wall_x)");
}

TEST(Runout, RefusesBadParametersAtTheirPath) {
  const auto path = [](const std::string& parameters) {
    return test_support::lesson_refusal(members(), "runout", parameters).json_path();
  };
  EXPECT_EQ(path(R"({"gap": 0})"), "/lesson/parameters/gap");
  EXPECT_EQ(path(R"({"gap": -0.01})"), "/lesson/parameters/gap");
  EXPECT_EQ(path(R"({"back_wall_x": "left"})"), "/lesson/parameters/back_wall_x");
  EXPECT_EQ(path(R"({"gap": 0.01, "floor": 0})"), "/lesson/parameters/floor");
  EXPECT_NO_THROW(check_lesson(test_support::load_lesson_scene(members(), "runout", ""))) << "both have defaults";
}

}  // namespace
}  // namespace debrisbox
