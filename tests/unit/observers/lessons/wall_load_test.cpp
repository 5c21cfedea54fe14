// Lesson measure "wall_load" (src/observers/lessons/wall_load.h): its table is the wall's normal force per metre,
// the mean over each output interval's steps and the largest of them, from the forces the simulation books on
// the wall's elements every step (here a disk pressed 1 mm into an upright wall, no damping: Kn delta at the
// first step, then what the leapfrog gives as the disk is pushed off); its value the wall probe's design ratio,
// read from summary.json; no estimate, or one of 0, gives no value; its parameters are refused at their path.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "unit/observers/lesson_feed.h"
#include "unit/support/temp_dir.h"

namespace debrisbox {
namespace {

using test_support::LessonFeed;

constexpr double kKn = 1e6, kR = 0.1, kDt = 1e-4, kDepth = 0.001;

// A disk 1 mm into the upright wall "dam" (x = 1, recording its forces) with the flow along +x, no gravity and
// an undamped wall contact; a floor under it. `analysis`: the analysis block, or nothing.
std::string members(const std::string& analysis = R"(, "analysis": {"bed": "floor", "flow_direction": [1, 0]})") {
  return R"("gravity": [0, 0],
    "particles": {"overlaps": "accept", "list": [{"position": [0.901, 0.5], "radius": 0.1}]},
    "geometry": {"walls": [{"name": "dam", "points": [[1, 0], [1, 1]], "record_forces": true},
                           {"name": "floor", "points": [[-5, 0], [1, 0]]}]},
    "contact": {"particle_particle": {"kn": 1e6, "ks": 5e5, "mu": 0.5, "restitution": 0.5},
                "particle_wall": {"kn": 1e6, "ks": 5e5, "mu": 0.5, "eta_n": 0, "eta_s": 0}},
    "time": {"dt": 1e-4, "end": 1})" + analysis;
}
const char* const kParameters = R"({"wall": "dam"})";

// The wall's normal force at each of the first `steps` steps: Kn times the disk's depth, the disk pushed back
// by the leapfrog (v += dt F / m, x += dt v) from rest.
std::vector<double> spring_forces(double mass, int steps) {
  std::vector<double> f;
  double depth = kDepth, v = 0.0;
  for (int k = 0; k < steps; ++k) {
    f.push_back(kKn * depth);
    v -= kDt * f.back() / mass;
    depth += kDt * v;
  }
  return f;
}

TEST(WallLoad, LessonCsvHoldsEachIntervalsMeanAndLargestNormalForceOnTheWall) {
  const Scene scene = test_support::load_lesson_scene(members(), "wall_load", kParameters);
  const test_support::TempDir dir("wall_load");
  LessonFeed feed(scene, dir.path());
  const ParticleState start = initial_state(scene);
  feed.start(start, 0.0);
  feed.step_simulation(true);   // row 1: the first step
  feed.step_simulation(false);  // row 2: the next two
  feed.step_simulation(true);
  feed.measure().write_files(feed.simulation(), Observer::Stage::end);
  const std::vector<double> f = spring_forces(start.mass[0], 3);
  ASSERT_NEAR(f[0], 1000.0, 1e-9);
  std::ifstream in(dir / "lesson.csv");
  std::string line;
  std::getline(in, line);
  std::getline(in, line);
  EXPECT_EQ(line, "time_s,normal_force_mean_N_per_m,normal_force_peak_N_per_m");
  double t, mean, peak;
  const double expected[3][3] = {{0.0, 0.0, 0.0}, {kDt, f[0], f[0]}, {3 * kDt, 0.5 * (f[1] + f[2]), f[1]}};
  for (const auto& row : expected) {
    ASSERT_TRUE(std::getline(in, line));
    ASSERT_EQ(std::sscanf(line.c_str(), "%lf,%lf,%lf", &t, &mean, &peak), 3) << line;
    EXPECT_NEAR(t, row[0], 1e-12) << line;
    EXPECT_NEAR(mean, row[1], 1e-6 * 1000.0) << line << " (%.9g)";
    EXPECT_NEAR(peak, row[2], 1e-6 * 1000.0) << line;
  }
  EXPECT_GT(f[1] - f[2], 0.1) << "the force falls as the disk is pushed off: the mean and the peak differ by 100 "
                                  "times the tolerance";
}

TEST(WallLoad, AResumeBetweenStepsKeepsTheIntervalsSums) {
  const Scene scene = test_support::load_lesson_scene(members(), "wall_load", kParameters);
  const test_support::TempDir whole_dir("wall_load"), resumed_dir("wall_load_resumed");
  LessonFeed whole(scene, whole_dir.path()), resumed(scene, resumed_dir.path());
  for (LessonFeed* f : {&whole, &resumed}) {
    f->start(initial_state(scene), 0.0);
    f->step_simulation(false);
  }
  resumed.checkpoint_and_resume();
  for (LessonFeed* f : {&whole, &resumed}) {
    f->step_simulation(true);
    f->measure().write_files(f->simulation(), Observer::Stage::end);
  }
  std::ifstream a(whole_dir / "lesson.csv"), b(resumed_dir / "lesson.csv");
  std::string la, lb;
  while (std::getline(a, la)) {
    ASSERT_TRUE(std::getline(b, lb));
    EXPECT_EQ(lb, la);
  }
}

// The wall probe's blocks of summary.json for the wall "dam", with `estimate` as its design estimate.
nlohmann::json probe_summary(const nlohmann::json& estimate) {
  return {{"walls", {{"dam", {{"peak_normal_force_N_per_m", 1000.0}, {"peak_time", 0.5}, {"impact_time", 0.25},
                              {"mean_normal_force_after_impact_N_per_m", 400.0}}}}},
          {"analysis", {{"wall_design_estimates", {{"dam", estimate}}}}}};
}

TEST(WallLoad, TheValueIsTheProbesPeakOverTheDesignEstimate) {
  const Scene scene = test_support::load_lesson_scene(members(), "wall_load", kParameters);
  LessonFeed feed(scene);
  feed.start(initial_state(scene), 0.0);
  const nlohmann::json estimate = {{"design_force_N_per_m", 500.0}, {"peak_to_design", 2.0},
                                   {"mean_after_impact_to_design", 0.8}, {"upstream_velocity_m_per_s", 3.0},
                                   {"velocity_normal_to_wall_m_per_s", 2.5}, {"upstream_depth_m", 0.2},
                                   {"solid_fraction", 0.5}, {"bulk_density_kg_per_m3", 1250.0}, {"alpha", 1.0},
                                   {"time", 0.3}};
  const nlohmann::json m = feed.measured(probe_summary(estimate));
  EXPECT_EQ(m.at("value"), 2.0);
  EXPECT_EQ(m.at("mean_after_impact_to_design"), 0.8);
  EXPECT_EQ(m.at("wall"), "dam");
  EXPECT_EQ(m.at("peak_normal_force_N_per_m"), 1000.0);
  EXPECT_EQ(m.at("peak_time_s"), 0.5);
  EXPECT_EQ(m.at("impact_time_s"), 0.25);
  EXPECT_EQ(m.at("mean_normal_force_after_impact_N_per_m"), 400.0);
  for (const char* k : {"design_force_N_per_m", "upstream_velocity_m_per_s", "velocity_normal_to_wall_m_per_s",
                        "upstream_depth_m", "solid_fraction", "bulk_density_kg_per_m3", "alpha", "time"}) {
    EXPECT_EQ(m.at("design_estimate").at(k), estimate.at(k)) << k;
  }
  EXPECT_FALSE(m.contains("why"));
}

TEST(WallLoad, NoEstimateOrAnEstimateOfZeroGivesNoValue) {
  const Scene scene = test_support::load_lesson_scene(members(), "wall_load", kParameters);
  LessonFeed feed(scene);
  feed.start(initial_state(scene), 0.0);
  const nlohmann::json never = feed.measured(probe_summary(nullptr));
  EXPECT_TRUE(never.at("value").is_null());
  EXPECT_EQ(never.at("why"), "no design estimate: the flow never reached the wall");
  EXPECT_FALSE(never.contains("design_estimate"));
  const nlohmann::json nothing = feed.measured(nlohmann::json::object());
  EXPECT_TRUE(nothing.at("value").is_null());
  EXPECT_FALSE(nothing.contains("peak_normal_force_N_per_m"));
  const nlohmann::json zero =
      feed.measured(probe_summary({{"design_force_N_per_m", 0.0}, {"peak_to_design", nullptr}}));
  EXPECT_TRUE(zero.at("value").is_null());
  EXPECT_TRUE(zero.at("mean_after_impact_to_design").is_null());
  EXPECT_NE(zero.at("why").get<std::string>().find("the design estimate is 0"), std::string::npos);
}

TEST(WallLoad, RefusesBadParametersAtTheirPath) {
  const auto path = [](const std::string& parameters, const std::string& scene_members = members()) {
    return test_support::lesson_refusal(scene_members, "wall_load", parameters).json_path();
  };
  EXPECT_EQ(path(""), "/lesson/parameters/wall");
  EXPECT_EQ(path(R"({"wall": "gate"})"), "/lesson/parameters/wall");
  EXPECT_EQ(path(R"({"wall": "floor"})"), "/lesson/parameters/wall") << "a wall that does not record its forces";
  EXPECT_EQ(path(R"({"wall": "dam", "alpha": 1})"), "/lesson/parameters/alpha");
  EXPECT_EQ(path(kParameters, members("")), "/lesson/parameters") << "no analysis block";
}

}  // namespace
}  // namespace debrisbox
