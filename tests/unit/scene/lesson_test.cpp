// A demo scene's lesson block (scene/read_lesson.h, observers/lesson_measures.h): read as given, left out of the
// scene's hash, and refused at its JSON path when a word is missing, the measure unknown or its parameters wrong.
#include <gtest/gtest.h>

#include <string>

#include "common/scene_error.h"
#include "observers/lesson_measures.h"
#include "scene/load_scene.h"

namespace debrisbox {
namespace {

std::string scene(const std::string& lesson) {
  return R"({
    "particles": {"list": [{"position": [0, 1], "radius": 0.1}]},
    "geometry": {"walls": [{"name": "bed", "points": [[-1, 0], [1, 0]]}, {"name": "ramp", "points": [[1, 0], [2, 1]]}]},
    "contact": {"particle_particle": {"kn": 1e6, "ks": 5e5, "mu": 0.5, "restitution": 0.5},
                "particle_wall": {"kn": 1e6, "ks": 5e5, "mu": 0.5, "restitution": 0.5}},
    "time": {"dt": 1e-4, "end": 1})" + lesson + "}";
}

const std::string kWords = R"("page": "docs/demos/x.md", "question": "q?", "expected": "e", "source": "s")";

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
      scene(R"(, "lesson": {)" + kWords + R"(, "measure": "bounce_heights", "parameters": {"bed": "bed"}})"), "demo.json");
  ASSERT_TRUE(demo.lesson);
  EXPECT_EQ(demo.lesson->question, "q?");
  EXPECT_EQ(demo.lesson->measure, "bounce_heights");
  EXPECT_EQ(demo.lesson->parameters.at("bed"), "bed");
  EXPECT_EQ(plain.identity_json, demo.identity_json);
  EXPECT_NE(demo.canonical_json.find("\"lesson\""), std::string::npos);
  EXPECT_NO_THROW(check_lesson(demo));
}

TEST(SceneLesson, AMissingWordIsRefusedAtItsPath) {
  const SceneError e = error_of(scene(R"(, "lesson": {"page": "p", "question": "q", "expected": "e", "measure": "m"})"));
  EXPECT_EQ(e.json_path(), "/lesson/source");
}

TEST(SceneLesson, AnUnknownMeasureIsRefusedWithTheKnownOnes) {
  const SceneError e = error_of(scene(R"(, "lesson": {)" + kWords + R"(, "measure": "bounce_heigth"})"));
  EXPECT_EQ(e.json_path(), "/lesson/measure");
  EXPECT_NE(e.found().find("did you mean \"bounce_heights\""), std::string::npos) << e.what();
}

TEST(SceneLesson, TheMeasureChecksItsOwnParameters) {
  EXPECT_EQ(error_of(scene(R"(, "lesson": {)" + kWords + R"(, "measure": "bounce_heights"})")).json_path(),
            "/lesson/parameters/bed");
  EXPECT_EQ(error_of(scene(R"(, "lesson": {)" + kWords +
                           R"(, "measure": "bounce_heights", "parameters": {"bed": "floor"}})")).json_path(),
            "/lesson/parameters/bed");
  EXPECT_EQ(error_of(scene(R"(, "lesson": {)" + kWords +
                           R"(, "measure": "bounce_heights", "parameters": {"bed": "ramp"}})")).json_path(),
            "/lesson/parameters/bed");
  EXPECT_EQ(error_of(scene(R"(, "lesson": {)" + kWords +
                           R"(, "measure": "bounce_heights", "parameters": {"bed": "bed", "bad": 1}})")).json_path(),
            "/lesson/parameters/bad");
}

}  // namespace
}  // namespace debrisbox
