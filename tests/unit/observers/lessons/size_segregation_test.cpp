// Lesson measure "size_segregation" (src/observers/lessons/size_segregation.h) on hand-made layers: the large
// disks' mean height above the bed minus the small ones', over the small diameter, in the middle share of the
// disks along the flow (the front and the tail left out), averaged over the rows from average_from on; fixed
// disks are not counted; a row without large (or small) disks is skipped; no row after average_from gives no
// value; its parameters are refused at their path.
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "unit/observers/lesson_feed.h"
#include "unit/support/temp_dir.h"

namespace debrisbox {
namespace {

using test_support::LessonFeed;
using test_support::place;

constexpr double kBed = 0.5;  // m, the bed's height

// Disks 0-7 at x = 0 .. 7 m: large (r 0.15 m) at 0, 2, 4 and 7, small (r 0.05 m, d 0.1 m) at 1, 3, 5 and 6; a
// large fixed disk (8) at x = 4.5. With middle_fraction 0.5 the window is the disks at x = 2 .. 6.
std::string members() {
  const double radius[] = {0.15, 0.05, 0.15, 0.05, 0.15, 0.05, 0.05, 0.15};
  std::string list;
  for (int k = 0; k < 8; ++k) {
    list += R"({"position": [)" + std::to_string(k) + R"(, 5], "radius": )" + std::to_string(radius[k]) + "}, ";
  }
  return R"("particles": {"list": [)" + list + R"({"position": [4.5, 5], "radius": 0.15, "fixed": true}]},
    "geometry": {"walls": [{"name": "bed", "points": [[-1, 0.5], [9, 0.5]]},
                           {"name": "ramp", "points": [[9, 0.5], [10, 1]]}]},
    "contact": {"particle_particle": {"kn": 1e6, "ks": 5e5, "mu": 0.5, "restitution": 0.5},
                "particle_wall": {"kn": 1e6, "ks": 5e5, "mu": 0.5, "restitution": 0.5}},
    "time": {"dt": 1e-4, "end": 1})";
}
const char* const kParameters = R"({"bed": "bed", "split_radius": 0.1, "average_from": 0.5, "middle_fraction": 0.5})";

// A row's state: the window's disks (x = 2 .. 6) at heights h[0..4] above the bed moving at vx = 1 .. 5 m/s;
// those outside it (and the fixed one) high up, where they would change every number if they were counted.
ParticleState layers(const Scene& scene, const double (&h)[5]) {
  ParticleState s = initial_state(scene);
  for (int k = 0; k < 8; ++k) place(s, static_cast<std::size_t>(k), k, kBed + 9.0, 50.0);
  for (int w = 0; w < 5; ++w) place(s, static_cast<std::size_t>(w + 2), w + 2, kBed + h[w], w + 1.0);
  place(s, 8, 4.5, kBed + 5.0);
  return s;
}

// In the window, large at x = 2, 4 and small at x = 3, 5, 6.
const double kMixed[5] = {0.2, 0.2, 0.2, 0.2, 0.2};                   // (0.2 - 0.2) / 0.1 = 0
const double kRising[5] = {0.5, 0.1, 0.7, 0.2, 0.3};                  // (0.6 - 0.2) / 0.1 = 4
const double kRisen[5] = {0.7, 0.15, 0.9, 0.2, 0.25};                 // (0.8 - 0.2) / 0.1 = 6

TEST(SizeSegregation, TheLargeDisksMeanHeightOverTheSmallOnesInSmallDiameters) {
  const Scene scene = test_support::load_lesson_scene(members(), "size_segregation", kParameters);
  LessonFeed feed(scene);
  feed.start(layers(scene, kMixed), 0.0);
  feed.row(layers(scene, kRising), 0.5 - 0.4 * scene.time.dt);  // half a step early counts from 0.5
  feed.row(layers(scene, kRisen), 0.75);
  const nlohmann::json m = feed.measured();
  EXPECT_NEAR(m.at("value").get<double>(), 5.0, 1e-12) << "the mean of 4 and 6";
  EXPECT_EQ(m.at("rows_averaged"), 2);
  EXPECT_NEAR(m.at("initial").get<double>(), 0.0, 1e-12);
  EXPECT_NEAR(m.at("final").get<double>(), 6.0, 1e-12);
  EXPECT_NEAR(m.at("small_diameter_m").get<double>(), 0.1, 1e-15);
  EXPECT_TRUE(m.at("expected_value").is_null());
}

TEST(SizeSegregation, LessonCsvHoldsTheWindowsMeanVelocityAndHeight) {
  const Scene scene = test_support::load_lesson_scene(members(), "size_segregation", kParameters);
  const test_support::TempDir dir("size_segregation");
  LessonFeed feed(scene, dir.path());
  feed.start(layers(scene, kRising), 0.0);
  feed.measure().write_files(feed.simulation(), Observer::Stage::end);
  std::ifstream in(dir / "lesson.csv");
  std::string provenance, header, row;
  std::getline(in, provenance);
  std::getline(in, header);
  std::getline(in, row);
  EXPECT_EQ(header, "time_s,height_difference_over_small_diameter,window_mean_velocity_m_per_s,"
                    "window_mean_height_over_small_diameter");
  EXPECT_EQ(row, "0,4,3,3.6") << "mean vx (1 + ... + 5) / 5; mean height 0.36 m / 0.1 m";
}

TEST(SizeSegregation, AResumeMidRunMeasuresTheSame) {
  const Scene scene = test_support::load_lesson_scene(members(), "size_segregation", kParameters);
  LessonFeed whole(scene), resumed(scene);
  for (LessonFeed* f : {&whole, &resumed}) {
    f->start(layers(scene, kMixed), 0.0);
    f->row(layers(scene, kRising), 0.5);
  }
  resumed.checkpoint_and_resume();
  whole.row(layers(scene, kRisen), 0.75);
  resumed.row(layers(scene, kRisen), 0.75);
  EXPECT_EQ(resumed.measured(), whole.measured());
}

TEST(SizeSegregation, ARowWithoutLargeDisksIsSkippedAndNoRowAfterTheStartGivesNoValue) {
  const Scene scene = test_support::load_lesson_scene(members(), "size_segregation", kParameters);
  LessonFeed feed(scene);
  feed.start(layers(scene, kMixed), 0.0);
  ParticleState gone = layers(scene, kRisen);
  for (std::size_t k : {0u, 2u, 4u, 7u}) gone.alive[k] = 0;  // every large mobile disk left the domain
  feed.row(gone, 0.75);
  const nlohmann::json m = feed.measured();
  EXPECT_TRUE(m.at("value").is_null());
  EXPECT_EQ(m.at("why"), "no output time at or after /lesson/parameters/average_from");
  EXPECT_EQ(m.at("rows_averaged"), 0);
  EXPECT_NEAR(m.at("final").get<double>(), 0.0, 1e-12) << "the last row measured is the start's";
}

TEST(SizeSegregation, RefusesBadParametersAtTheirPath) {
  const auto path = [](const std::string& parameters) {
    return test_support::lesson_refusal(members(), "size_segregation", parameters).json_path();
  };
  EXPECT_EQ(path(R"({"split_radius": 0.1, "average_from": 0.5})"), "/lesson/parameters/bed");
  EXPECT_EQ(path(R"({"bed": "ramp", "split_radius": 0.1, "average_from": 0.5})"), "/lesson/parameters/bed");
  EXPECT_EQ(path(R"({"bed": "floor", "split_radius": 0.1, "average_from": 0.5})"), "/lesson/parameters/bed");
  EXPECT_EQ(path(R"({"bed": "bed", "average_from": 0.5})"), "/lesson/parameters/split_radius");
  EXPECT_EQ(path(R"({"bed": "bed", "split_radius": 0, "average_from": 0.5})"), "/lesson/parameters/split_radius");
  EXPECT_EQ(path(R"({"bed": "bed", "split_radius": 0.1})"), "/lesson/parameters/average_from");
  EXPECT_EQ(path(R"({"bed": "bed", "split_radius": 0.1, "average_from": 1.5})"), "/lesson/parameters/average_from");
  EXPECT_EQ(path(R"({"bed": "bed", "split_radius": 0.1, "average_from": -0.5})"), "/lesson/parameters/average_from");
  EXPECT_EQ(path(R"({"bed": "bed", "split_radius": 0.1, "average_from": 0.5, "middle_fraction": 0})"),
            "/lesson/parameters/middle_fraction");
  EXPECT_EQ(path(R"({"bed": "bed", "split_radius": 0.1, "average_from": 0.5, "middle_fraction": 1.5})"),
            "/lesson/parameters/middle_fraction");
  EXPECT_EQ(path(R"({"bed": "bed", "split_radius": 0.1, "average_from": 0.5, "window": 1})"),
            "/lesson/parameters/window");
}

}  // namespace
}  // namespace debrisbox
