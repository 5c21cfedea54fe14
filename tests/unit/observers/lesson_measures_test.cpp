// The table of lesson measures (src/observers/lesson_measures.h) and a demo scene's lesson block
// (scene/read_lesson.h): the nine measures by name, each saying what number it gives; a lesson read as given and
// left out of the scene's hash; refused at its JSON path when a word is missing, the measure unknown (the known
// ones listed, the nearest suggested) or its parameters wrong, also when a run plans the scene file (the
// SceneError main turns into exit status 2); a scene's measure made by its name.
#include "observers/lesson_measures.h"

#include <gtest/gtest.h>

#include <fstream>
#include <set>
#include <string>

#include "app/chain/scene_plan.h"
#include "common/scene_error.h"
#include "model/scene_particles.h"
#include "scene/load_scene.h"
#include "unit/observers/lesson_feed.h"
#include "unit/support/temp_dir.h"

namespace debrisbox {
namespace {

using test_support::kLessonWords;

std::string scene(const std::string& lesson) {
  return R"({
    "particles": {"list": [{"position": [0, 1], "radius": 0.1}]},
    "geometry": {"walls": [{"name": "bed", "points": [[-1, 0], [1, 0]]}, {"name": "ramp", "points": [[1, 0], [2, 1]]}]},
    "contact": {"particle_particle": {"kn": 1e6, "ks": 5e5, "mu": 0.5, "restitution": 0.5},
                "particle_wall": {"kn": 1e6, "ks": 5e5, "mu": 0.5, "restitution": 0.5}},
    "time": {"dt": 1e-4, "end": 1})" + lesson + "}";
}

SceneError error_of(const std::string& text) {
  try {
    check_lesson(load_scene_text(text, "demo.json"));
  } catch (const SceneError& e) {
    return e;
  }
  ADD_FAILURE() << "expected a SceneError";
  return SceneError("", "", "", "");
}

TEST(SceneLesson, IsReadAsGivenAndLeavesTheHashAlone) {
  const Scene plain = load_scene_text(scene(""), "demo.json");
  const Scene demo = load_scene_text(
      scene(R"(, "lesson": {)" + kLessonWords + R"(, "measure": "bounce_heights", "parameters": {"bed": "bed"}})"),
      "demo.json");
  ASSERT_TRUE(demo.lesson);
  EXPECT_EQ(demo.lesson->question, "q?");
  EXPECT_EQ(demo.lesson->measure, "bounce_heights");
  EXPECT_EQ(demo.lesson->parameters.at("bed"), "bed");
  EXPECT_EQ(plain.identity_json, demo.identity_json);
  EXPECT_NE(demo.canonical_json.find("\"lesson\""), std::string::npos);
  EXPECT_NO_THROW(check_lesson(demo));
}

TEST(SceneLesson, AMissingWordIsRefusedAtItsPath) {
  const SceneError e =
      error_of(scene(R"(, "lesson": {"page": "p", "question": "q", "expected": "e", "measure": "m"})"));
  EXPECT_EQ(e.json_path(), "/lesson/source");
}

TEST(SceneLesson, AnUnknownMeasureIsRefusedWithTheKnownOnes) {
  const SceneError e = error_of(scene(R"(, "lesson": {)" + kLessonWords + R"(, "measure": "bounce_heigth"})"));
  EXPECT_EQ(e.json_path(), "/lesson/measure");
  EXPECT_NE(e.found().find("did you mean \"bounce_heights\""), std::string::npos) << e.what();
  for (const LessonMeasureKind& k : lesson_measures()) {
    EXPECT_NE(e.expected().find(std::string(k.name)), std::string::npos) << k.name << " is not listed: " << e.what();
  }
}

TEST(SceneLesson, AMeasureFarFromEveryNameHasNoSuggestion) {
  const SceneError e = error_of(scene(R"(, "lesson": {)" + kLessonWords + R"(, "measure": "zzz"})"));
  EXPECT_EQ(e.json_path(), "/lesson/measure");
  EXPECT_EQ(e.found(), "\"zzz\"");
}

TEST(SceneLesson, TheMeasureChecksItsOwnParameters) {
  EXPECT_EQ(error_of(scene(R"(, "lesson": {)" + kLessonWords + R"(, "measure": "bounce_heights"})")).json_path(),
            "/lesson/parameters/bed");
  EXPECT_EQ(error_of(scene(R"(, "lesson": {)" + kLessonWords +
                           R"(, "measure": "bounce_heights", "parameters": {"bed": "floor"}})")).json_path(),
            "/lesson/parameters/bed");
  EXPECT_EQ(error_of(scene(R"(, "lesson": {)" + kLessonWords +
                           R"(, "measure": "bounce_heights", "parameters": {"bed": "ramp"}})")).json_path(),
            "/lesson/parameters/bed");
  EXPECT_EQ(error_of(scene(R"(, "lesson": {)" + kLessonWords +
                           R"(, "measure": "bounce_heights", "parameters": {"bed": "bed", "bad": 1}})")).json_path(),
            "/lesson/parameters/bad");
}

TEST(SceneLesson, ASceneWithoutALessonHasNothingToCheck) {
  EXPECT_NO_THROW(check_lesson(load_scene_text(scene(""), "plain.json")));
}

TEST(SceneLesson, PlanningTheSceneFileRefusesBadParametersNamingTheFile) {
  // What a run does before any work (app/chain/scene_plan.h); main maps the SceneError to exit status 2.
  const test_support::TempDir dir("lesson_plan");
  const std::string file = (dir / "demo.json").string();
  std::ofstream(file) << scene(R"(, "lesson": {)" + kLessonWords +
                               R"(, "measure": "runout", "parameters": {"gap": 0}})");
  try {
    plan_scene(file, {});
    ADD_FAILURE() << "the plan accepted gap = 0";
  } catch (const SceneError& e) {
    EXPECT_EQ(e.file(), file);
    EXPECT_EQ(e.json_path(), "/lesson/parameters/gap");
    EXPECT_NE(std::string(e.what()).find(file + ": /lesson/parameters/gap: expected a number > 0"), std::string::npos)
        << e.what();
  }
}

TEST(LessonMeasures, TheTableHoldsTheNineMeasuresEachSayingWhatItGives) {
  const std::set<std::string> expected = {"bounce_heights", "incline_accelerations", "heap_angle",
                                          "flow_speed",     "size_segregation",      "step_stability",
                                          "wall_load",      "runout",                "discharge_rate"};
  std::set<std::string> names;
  for (const LessonMeasureKind& k : lesson_measures()) {
    EXPECT_TRUE(names.insert(std::string(k.name)).second) << k.name << " twice";
    EXPECT_GT(k.what.size(), 20u) << k.name;
    EXPECT_NE(k.check, nullptr) << k.name;
    EXPECT_NE(k.make, nullptr) << k.name;
  }
  EXPECT_EQ(names, expected);
}

TEST(LessonMeasures, TheScenesMeasureIsMadeByItsName) {
  // Each measure's table has its own columns: lesson.csv's header tells which one was made.
  const test_support::TempDir dir("lesson_make");
  const std::string members = R"(
    "particles": {"list": [{"position": [0, 1], "radius": 0.1}]},
    "contact": {"particle_particle": {"kn": 1e6, "ks": 5e5, "mu": 0.5, "restitution": 0.5}},
    "time": {"dt": 1e-4, "end": 1})";
  const struct {
    const char* measure;
    const char* parameters;
    const char* header;
  } cases[] = {{"runout", "", "time_s,runout_over_L0,height_over_L0"},
               {"flow_speed", R"({"time": 0.5})", "time_s,mean_velocity_m_per_s,front_advance_m"},
               {"step_stability", "", "time_s,max_overlap_ratio,watchdog_limit"}};
  for (const auto& c : cases) {
    const Scene s = test_support::load_lesson_scene(members, c.measure, c.parameters);
    check_lesson(s);
    const auto measure = make_lesson_measure(LessonContext{s, dir.path(), "made"});
    ASSERT_TRUE(measure) << c.measure;
    EXPECT_EQ(measure->name(), "lesson");
    measure->write_files(*make_simulation(s, initial_state(s)), Observer::Stage::end);
    std::ifstream in(dir / "lesson.csv");
    std::string provenance, header;
    std::getline(in, provenance);
    std::getline(in, header);
    EXPECT_EQ(provenance, "# made");
    EXPECT_EQ(header, c.header) << c.measure;
  }
}

}  // namespace
}  // namespace debrisbox
