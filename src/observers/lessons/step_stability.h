// Lesson measure "step_stability" (when it goes wrong, docs/demos/when_it_goes_wrong.md): the time step over
// the critical step (summary.json's time.dt_ratio, app/chain/scene_plan.h's limit) and what the watchdog did. Above
// the critical step the explicit central-difference integration amplifies every contact's oscillation each
// step, so overlaps grow until the watchdog stops the run (exit 3) naming the particle; at a safe step the
// same scene settles.
//
// parameters: none. lesson.csv: time, the largest overlap over the smaller radius (the watchdog's measure)
// and the watchdog's limit on it.
#pragma once

#include <memory>

#include "observers/lesson_measures.h"

namespace debrisbox {

void check_step_stability(const Scene& scene, JsonReader parameters);
std::unique_ptr<LessonMeasure> make_step_stability(const LessonContext& context);

}  // namespace debrisbox
