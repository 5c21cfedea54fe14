// The table of lesson measures a demo scene's /lesson/measure may name (observers/lesson_measure.h).
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "observers/lesson_measure.h"
#include "scene/json_reader.h"
#include "scene/scene.h"

namespace debrisbox {

struct LessonContext {
  const Scene& scene;
  std::filesystem::path out_dir;
  std::string provenance;
};

struct LessonMeasureKind {
  std::string_view name;
  std::string_view what;  // one line: the number it gives (for errors and docs)
  // Reads /lesson/parameters; throws SceneError naming the parameter (path under /lesson/parameters).
  void (*check)(const Scene& scene, JsonReader parameters);
  std::unique_ptr<LessonMeasure> (*make)(const LessonContext& context);
};

const std::vector<LessonMeasureKind>& lesson_measures();

// The scene's measure must exist (an unknown name is refused with the known ones and the nearest suggested) and
// accept its parameters. Throws SceneError. Nothing to check for a scene without a lesson.
void check_lesson(const Scene& scene);

// The scene's measure (the scene must have a lesson that check_lesson accepted).
std::unique_ptr<LessonMeasure> make_lesson_measure(const LessonContext& context);

}  // namespace debrisbox
