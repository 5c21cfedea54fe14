// Lesson measure "flow_speed" (dry or wet, docs/demos/dry_or_wet.md): the mean velocity of the mobile disks
// along /output/front_direction at a stated time, and how far the front has moved by then. The lesson's
// number, the wet run's over the dry run's (the same scene with --set /water=null), is a ratio of two runs:
// the demo's test computes it; each run reports its own mean velocity.
//
// parameters: {"time": s, an output time within the run}. lesson.csv: time, mean velocity along the front
// direction and the front's advance from its start.
#pragma once

#include <memory>

#include "observers/lesson_measures.h"

namespace debrisbox {

void check_flow_speed(const Scene& scene, JsonReader parameters);
std::unique_ptr<LessonMeasure> make_flow_speed(const LessonContext& context);

}  // namespace debrisbox
