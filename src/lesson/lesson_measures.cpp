#include "lesson/lesson_measures.h"

#include "lesson/bounce_heights.h"
#include "lesson/discharge_rate.h"
#include "lesson/runout.h"
#include "scene/scene_error.h"

namespace debrisbox {

const std::vector<LessonMeasureKind>& lesson_measures() {
  static const std::vector<LessonMeasureKind> kinds = {
      {"bounce_heights", "each disk's first rebound height over its drop height, against e_clip^2",
       check_bounce_heights, make_bounce_heights},
      {"runout", "a collapsed column's runout (L_inf - L0) / L0 against its aspect ratio H0 / L0",
       check_runout, make_runout},
      {"discharge_rate", "a silo's discharge rate W (kg/(m s)) through its outlet, against Beverloo's 2D law",
       check_discharge_rate, make_discharge_rate},
  };
  return kinds;
}

namespace {

const LessonMeasureKind* find_kind(std::string_view name) {
  for (const LessonMeasureKind& k : lesson_measures()) {
    if (k.name == name) return &k;
  }
  return nullptr;
}

}  // namespace

void check_lesson(const Scene& scene) {
  if (!scene.lesson) return;
  const LessonMeasureKind* kind = find_kind(scene.lesson->measure);
  if (!kind) {
    std::vector<std::string_view> names;
    std::string list;
    for (const LessonMeasureKind& k : lesson_measures()) {
      names.emplace_back(k.name);
      list += (list.empty() ? "" : ", ") + std::string(k.name);
    }
    const std::optional<std::string> near = JsonReader::suggest(scene.lesson->measure, names);
    throw SceneError(scene.file, "/lesson/measure", "one of the lesson measures (" + list + ")",
                     JsonReader::show(scene.lesson->measure) + (near ? " (did you mean \"" + *near + "\"?)" : ""));
  }
  kind->check(scene, JsonReader(scene.lesson->parameters, scene.file, "/lesson/parameters"));
}

std::unique_ptr<LessonMeasure> make_lesson_measure(const LessonContext& context) {
  return find_kind(context.scene.lesson->measure)->make(context);
}

}  // namespace debrisbox
