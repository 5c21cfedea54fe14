// The lesson block of a demo scene (src/scene/read_lesson.h): its words and measure read as given, the measure's
// parameters kept whole (and written into the effective JSON) for the measure to read, and what it refuses at
// its JSON path: an unknown key, a text that is not one, parameters that are not an object.
#include "scene/read_lesson.h"

#include <gtest/gtest.h>

#include <string>

#include <nlohmann/json.hpp>

#include "common/scene_error.h"
#include "unit/support/expect.h"

namespace debrisbox {
namespace {

using test_support::scene_error_of;

LessonSettings read_lesson_json(const std::string& lesson, nlohmann::json& out) {
  static const std::string file = "demo.json";  // the reader keeps a reference to it
  const nlohmann::json in = nlohmann::json::parse(R"({"lesson": )" + lesson + "}");
  JsonReader root(in, file, "", &out);
  root.expect_object({"lesson"});
  return read_lesson(root);
}

TEST(ReadLesson, TheWordsAndTheMeasureAreReadAsGivenAndTheParametersKeptWhole) {
  nlohmann::json out;
  const LessonSettings s = read_lesson_json(R"({"page": "docs/demos/ladder.md", "question": "How high?",
      "expected": "e^2 of the drop", "source": "closed form", "measure": "bounce_heights",
      "parameters": {"floor": "floor", "bounces": 3}})", out);
  EXPECT_EQ(s.page, "docs/demos/ladder.md");
  EXPECT_EQ(s.question, "How high?");
  EXPECT_EQ(s.expected, "e^2 of the drop");
  EXPECT_EQ(s.source, "closed form");
  EXPECT_EQ(s.measure, "bounce_heights");
  EXPECT_EQ(s.parameters, nlohmann::json::parse(R"({"floor": "floor", "bounces": 3})"));
  EXPECT_EQ(out["lesson"]["parameters"], s.parameters) << out.dump();
}

TEST(ReadLesson, WithoutParametersTheMeasureGetsAnEmptyObject) {
  nlohmann::json out;
  const LessonSettings s = read_lesson_json(R"({"page": "p.md", "question": "q", "expected": "e", "source": "s",
      "measure": "m"})", out);
  EXPECT_TRUE(s.parameters.is_object());
  EXPECT_TRUE(s.parameters.empty());
}

TEST(ReadLesson, RefusalsNameTheirPath) {
  nlohmann::json out;
  const std::string words = R"("page": "p.md", "question": "q", "expected": "e", "source": "s", "measure": "m")";
  const SceneError unknown = scene_error_of([&] { read_lesson_json("{" + words + R"(, "answer": 1})", out); });
  EXPECT_CONTAINS(std::string(unknown.what()), "demo.json: /lesson/answer");
  const SceneError text = scene_error_of([&] { read_lesson_json(R"({"page": 3, "question": "q", "expected": "e",
      "source": "s", "measure": "m"})", out); });
  EXPECT_CONTAINS(std::string(text.what()), "demo.json: /lesson/page");
  const SceneError params = scene_error_of([&] { read_lesson_json("{" + words + R"(, "parameters": [1, 2]})", out); });
  EXPECT_CONTAINS(std::string(params.what()), "demo.json: /lesson/parameters: expected an object of the measure's settings");
}

}  // namespace
}  // namespace debrisbox
