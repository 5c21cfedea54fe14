#include "observers/lesson_measures.h"

#include "common/scene_error.h"
#include "observers/lessons/bounce_heights.h"
#include "observers/lessons/discharge_rate.h"
#include "observers/lessons/flow_speed.h"
#include "observers/lessons/heap_angle.h"
#include "observers/lessons/incline_accelerations.h"
#include "observers/lessons/runout.h"
#include "observers/lessons/size_segregation.h"
#include "observers/lessons/step_stability.h"
#include "observers/lessons/wall_load.h"

namespace debrisbox {

const std::vector<LessonMeasureKind>& lesson_measures() {
  static const std::vector<LessonMeasureKind> kinds = {
      {"bounce_heights", "each disk's first rebound height over its drop height, against e_clip^2",
       check_bounce_heights, make_bounce_heights},
      {"incline_accelerations", "each disk's acceleration down an incline, against rolling (2/3) g sin theta or sliding g (sin theta - mu cos theta)",
       check_incline_accelerations, make_incline_accelerations},
      {"heap_angle", "the settled heap's angle of repose: the slope of each flank's free surface between 25 % and 75 % of its height",
       check_heap_angle, make_heap_angle},
      {"flow_speed", "the mobile disks' mean velocity along the front direction at a stated time", check_flow_speed,
       make_flow_speed},
      {"size_segregation", "the large disks' mean height above the bed minus the small ones', in small diameters",
       check_size_segregation, make_size_segregation},
      {"step_stability", "the time step over the critical step, and when the watchdog stopped the run",
       check_step_stability, make_step_stability},
      {"wall_load", "a wall's peak (and mean after impact) normal force over the design estimate rho v^2 h upstream",
       check_wall_load, make_wall_load},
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
