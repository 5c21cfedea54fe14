// Lesson measure "flow_speed" (src/observers/lessons/flow_speed.h) on hand-made states: the mean velocity of the
// mobile disks along the front direction at the first output time at or after the stated one (half a step of
// slack), and the front's advance by then; fixed and removed disks left out; a wet run's over a dry run's is
// the ratio of their values; a run that ends before the time has no value; its parameters are refused at their
// path.
#include <gtest/gtest.h>

#include "unit/observers/lesson_feed.h"

namespace debrisbox {
namespace {

using test_support::LessonFeed;
using test_support::place;

// Three mobile disks (0-2), a fixed one (3) and one that will leave the domain (4); the front direction
// [3, -4] is d = (0.6, -0.8) once normalised. `water`: a water block or nothing.
std::string members(const std::string& water = "") {
  return R"(
    "particles": {"list": [{"position": [0, 0], "radius": 0.1}, {"position": [1, 0], "radius": 0.1},
                           {"position": [0, -1], "radius": 0.1}, {"position": [3, -3], "radius": 0.1, "fixed": true},
                           {"position": [-3, 3], "radius": 0.1}]},
    "contact": {"particle_particle": {"kn": 1e6, "ks": 5e5, "mu": 0.5, "restitution": 0.5}},
    "output": {"front_direction": [3, -4]},
    "time": {"dt": 1e-4, "end": 1})" + water;
}
const std::string kWater = R"(, "water": {"density": 1000, "drag_coefficients": [{"cd": 0.5}]})";

// Rows at 0, 0.25, half a step before 0.5, and 0.75. At the third, the mobile disks move at (1, -1), (2, 0) and
// (0, -2) times `speed` (along d: 1.4, 1.2 and 1.6, mean 1.4) and the front disk 2 is at (1, -2), 1.4 m further
// along d than the start's front (disk 2 at (0, -1): 0.8). The fixed disk (further along d: 4.2) and the
// removed one (at 18) move fast.
void feed_flow(LessonFeed& feed, const Scene& scene, double speed) {
  ParticleState s = initial_state(scene);
  feed.start(s, 0.0);
  s.vx[3] = 100.0;
  s.alive[4] = 0;
  place(s, 4, 10.0, -10.0, 100.0, 0.0);
  place(s, 0, 0.1, 0.0, 0.5, 0.0);
  feed.row(s, 0.25);
  place(s, 0, 0.2, -0.1, speed, -speed);
  place(s, 1, 1.2, 0.0, 2.0 * speed, 0.0);
  place(s, 2, 1.0, -2.0, 0.0, -2.0 * speed);
  feed.row(s, 0.5 - 0.4 * scene.time.dt);
  place(s, 2, 5.0, -2.0, 3.0, 0.0);
  feed.row(s, 0.75);
}

TEST(FlowSpeed, TheMeanVelocityAlongTheFrontDirectionAtTheStatedTime) {
  const Scene scene = test_support::load_lesson_scene(members(), "flow_speed", R"({"time": 0.5})");
  LessonFeed feed(scene);
  feed_flow(feed, scene, 1.0);
  const nlohmann::json m = feed.measured();
  EXPECT_NEAR(m.at("value").get<double>(), 1.4, 1e-12);
  EXPECT_DOUBLE_EQ(m.at("time_s").get<double>(), 0.5 - 0.4e-4) << "half a step early counts as the stated time";
  EXPECT_NEAR(m.at("front_advance_m").get<double>(), 1.4, 1e-12);
  EXPECT_EQ(m.at("unit"), "m/s");
  EXPECT_TRUE(m.at("expected_value").is_null()) << "the lesson's number is a ratio of two runs";
  EXPECT_EQ(m.at("water"), false);
}

TEST(FlowSpeed, AWetRunOverADryRunIsTheRatioOfTheirValues) {
  const Scene dry = test_support::load_lesson_scene(members(), "flow_speed", R"({"time": 0.5})");
  const Scene wet = test_support::load_lesson_scene(members(kWater), "flow_speed", R"({"time": 0.5})");
  LessonFeed dry_feed(dry), wet_feed(wet);
  feed_flow(dry_feed, dry, 1.0);
  feed_flow(wet_feed, wet, 0.625);
  const nlohmann::json d = dry_feed.measured(), w = wet_feed.measured();
  EXPECT_EQ(w.at("water"), true);
  EXPECT_NEAR(w.at("value").get<double>() / d.at("value").get<double>(), 0.625, 1e-12);
}

TEST(FlowSpeed, AResumeBeforeTheStatedTimeMeasuresTheSame) {
  const Scene scene = test_support::load_lesson_scene(members(), "flow_speed", R"({"time": 0.5})");
  LessonFeed whole(scene), resumed(scene);
  feed_flow(whole, scene, 1.0);
  ParticleState s = initial_state(scene);
  resumed.start(s, 0.0);
  resumed.checkpoint_and_resume();
  s.vx[3] = 100.0;
  s.alive[4] = 0;
  place(s, 4, 10.0, -10.0, 100.0, 0.0);
  place(s, 0, 0.2, -0.1, 1.0, -1.0);
  place(s, 1, 1.2, 0.0, 2.0, 0.0);
  place(s, 2, 1.0, -2.0, 0.0, -2.0);
  resumed.row(s, 0.5 - 0.4 * scene.time.dt);
  EXPECT_EQ(resumed.measured().at("value"), whole.measured().at("value"));
  EXPECT_EQ(resumed.measured().at("front_advance_m"), whole.measured().at("front_advance_m"));
}

TEST(FlowSpeed, ARunThatEndsBeforeTheStatedTimeHasNoValue) {
  const Scene scene = test_support::load_lesson_scene(members(), "flow_speed", R"({"time": 0.9})");
  LessonFeed feed(scene);
  feed_flow(feed, scene, 1.0);
  const nlohmann::json m = feed.measured();
  EXPECT_TRUE(m.at("value").is_null());
  EXPECT_EQ(m.at("why"), "the run ended before /lesson/parameters/time");
  EXPECT_FALSE(m.contains("time_s"));
}

TEST(FlowSpeed, RefusesBadParametersAtTheirPath) {
  const auto path = [](const std::string& parameters) {
    return test_support::lesson_refusal(members(), "flow_speed", parameters).json_path();
  };
  EXPECT_EQ(path(""), "/lesson/parameters/time");
  EXPECT_EQ(path(R"({"time": 1.5})"), "/lesson/parameters/time") << "after /time/end";
  EXPECT_EQ(path(R"({"time": 0})"), "/lesson/parameters/time") << "an output time after the start";
  EXPECT_EQ(path(R"({"time": -0.1})"), "/lesson/parameters/time");
  EXPECT_EQ(path(R"({"time": "late"})"), "/lesson/parameters/time");
  EXPECT_EQ(path(R"({"time": 0.5, "at": 0.5})"), "/lesson/parameters/at");
  EXPECT_EQ(path("[0.5]"), "/lesson/parameters");
  EXPECT_NO_THROW(check_lesson(test_support::load_lesson_scene(members(), "flow_speed", R"({"time": 1})")))
      << "the run's last output time";
}

}  // namespace
}  // namespace debrisbox
