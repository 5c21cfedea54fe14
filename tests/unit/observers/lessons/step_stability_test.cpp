// Lesson measure "step_stability" (src/observers/lessons/step_stability.h): its value is the run's own dt / dt_c
// (summary.json's time block, read rather than computed again) with what the watchdog did (where it stopped
// the run, when tripped); its table the largest overlap over the smaller radius at each output time (pairs and
// walls alike, from the state's exact geometry) beside the watchdog's limit; it takes no parameters.
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "unit/observers/lesson_feed.h"
#include "unit/support/temp_dir.h"

namespace debrisbox {
namespace {

using test_support::LessonFeed;
using test_support::place;

constexpr double kR = 0.125;  // m (binary: the overlaps below are exact)

// Two disks side by side over a floor, a third on it; the watchdog's limit at 0.5.
const std::string kMembers = R"(
    "gravity": [0, 0],
    "particles": {"list": [{"position": [0, 1], "radius": 0.125}, {"position": [0.25, 1], "radius": 0.125},
                           {"position": [2, 0.125], "radius": 0.125}]},
    "geometry": {"walls": [{"name": "floor", "points": [[-5, 0], [5, 0]]}]},
    "contact": {"particle_particle": {"kn": 1e6, "ks": 5e5, "mu": 0.5, "restitution": 0.5},
                "particle_wall": {"kn": 1e6, "ks": 5e5, "mu": 0.5, "restitution": 0.5}},
    "watchdog": {"max_overlap_ratio": 0.5},
    "time": {"dt": 1e-4, "end": 1})";

// The pair `pair` and the third disk `floor` into the floor (overlaps as fractions of the radius).
ParticleState overlapping(const Scene& scene, double pair, double floor) {
  ParticleState s = initial_state(scene);
  place(s, 1, 2.0 * kR - pair * kR, 1.0);
  place(s, 2, 2.0, kR - floor * kR);
  return s;
}

// Rows at 0 (pair 1/4 of the radius), 0.05 s (pair 1/2) and 0.1 s (pair 1/8, the disk 3/8 into the floor).
void feed_overlaps(LessonFeed& feed, const Scene& scene) {
  feed.start(overlapping(scene, 0.25, 0.0), 0.0);
  feed.row(overlapping(scene, 0.5, 0.0), 0.05);
  feed.row(overlapping(scene, 0.125, 0.375), 0.1);
}

TEST(StepStability, LessonCsvHoldsTheLargestOverlapRatioAtEachOutputTimeAndTheLimit) {
  const Scene scene = test_support::load_lesson_scene(kMembers, "step_stability", "");
  const test_support::TempDir dir("step_stability");
  LessonFeed feed(scene, dir.path());
  feed_overlaps(feed, scene);
  feed.measure().write_files(feed.simulation(), Observer::Stage::end);
  std::ifstream in(dir / "lesson.csv");
  std::string line, csv;
  while (std::getline(in, line)) csv += line + "\n";
  EXPECT_EQ(csv, "# lesson test\ntime_s,max_overlap_ratio,watchdog_limit\n0,0.25,0.5\n0.05,0.5,0.5\n0.1,0.375,0.5\n");
}

TEST(StepStability, TheValueIsTheRunsStepOverTheCriticalStepWithWhereTheWatchdogStoppedIt) {
  const Scene scene = test_support::load_lesson_scene(kMembers, "step_stability", "{}");
  LessonFeed feed(scene);
  feed_overlaps(feed, scene);
  const nlohmann::json summary = {
      {"time", {{"dt", 1e-4}, {"critical_dt", 4e-5}, {"dt_ratio", 2.5}}},
      {"watchdog", {{"state", "tripped"}, {"reason", "overlap"}, {"particle", 1}, {"time", 0.1},
                    {"message", "particle 1 overlaps"}}}};
  const nlohmann::json m = feed.measured(summary);
  EXPECT_EQ(m.at("value"), 2.5);
  EXPECT_EQ(m.at("dt_s"), 1e-4);
  EXPECT_EQ(m.at("critical_dt_s"), 4e-5);
  EXPECT_EQ(m.at("largest_overlap_ratio_at_output_times"), 0.5);
  EXPECT_EQ(m.at("watchdog_state"), "tripped");
  EXPECT_EQ(m.at("stopped_at_s"), 0.1);
  EXPECT_EQ(m.at("watchdog_reason"), "overlap");
  EXPECT_EQ(m.at("watchdog_particle"), 1);
  EXPECT_EQ(m.at("watchdog_message"), "particle 1 overlaps");
}

TEST(StepStability, ASafeRunHasNoStop) {
  const Scene scene = test_support::load_lesson_scene(kMembers, "step_stability", "");
  LessonFeed feed(scene);
  feed_overlaps(feed, scene);
  const nlohmann::json m = feed.measured({{"time", {{"dt", 1e-5}, {"critical_dt", 4e-5}, {"dt_ratio", 0.25}}},
                                          {"watchdog", {{"state", "ok"}}}});
  EXPECT_EQ(m.at("value"), 0.25);
  EXPECT_EQ(m.at("watchdog_state"), "ok");
  EXPECT_FALSE(m.contains("stopped_at_s"));
}

TEST(StepStability, AResumeKeepsTheLargestOverlap) {
  const Scene scene = test_support::load_lesson_scene(kMembers, "step_stability", "");
  LessonFeed feed(scene);
  feed.start(overlapping(scene, 0.25, 0.0), 0.0);
  feed.row(overlapping(scene, 0.5, 0.0), 0.05);
  feed.checkpoint_and_resume();
  feed.row(overlapping(scene, 0.125, 0.375), 0.1);
  const nlohmann::json m = feed.measured({{"time", {{"dt", 1e-4}, {"critical_dt", 4e-5}, {"dt_ratio", 2.5}}},
                                          {"watchdog", {{"state", "ok"}}}});
  EXPECT_EQ(m.at("largest_overlap_ratio_at_output_times"), 0.5);
}

TEST(StepStability, TakesNoParameters) {
  EXPECT_EQ(test_support::lesson_refusal(kMembers, "step_stability", R"({"dt": 1})").json_path(),
            "/lesson/parameters/dt");
  EXPECT_NO_THROW(check_lesson(test_support::load_lesson_scene(kMembers, "step_stability", "{}")));
  EXPECT_NO_THROW(check_lesson(test_support::load_lesson_scene(kMembers, "step_stability", "")));
}

}  // namespace
}  // namespace debrisbox
