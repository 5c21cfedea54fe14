// Lesson measure "wall_load" (docs/demos/hitting_a_wall.md): how hard a flow hits a rigid wall, against the
// hydrodynamic design estimate F = alpha rho v^2 h of the flow arriving at it. The estimate and the ratios are
// the wall probe's (observers/wall_load_estimate.h: v, h and rho of the dense core of a section 15 m upstream of
// the wall's base, the largest F over the first 3 s after the impact; summary.json
// analysis.wall_design_estimates.<wall>): the measure reads them from the summary instead of computing them
// again. Its value is the peak normal force over F; the time-averaged normal force after the impact over F
// stands beside it.
//
// parameters: {"wall": a wall of /geometry/walls that records forces}; the scene needs its analysis block (the
// estimate's bed and flow direction). lesson.csv: time, the wall's normal force per metre averaged over each
// output interval and its largest per-step value within it (the same sums as the probe's wall_<name>.csv).
#pragma once

#include <memory>

#include "observers/lesson_measures.h"

namespace debrisbox {

void check_wall_load(const Scene& scene, JsonReader parameters);
std::unique_ptr<LessonMeasure> make_wall_load(const LessonContext& context);

}  // namespace debrisbox
