// Lesson measure "runout" (the column collapse, docs/demos/column_collapse.md): a column of disks against a
// back wall, released at the start of the run, spreads along +x. The pile's front is where it ends along x,
// counted from the back wall: the disks' extents [x - r, x + r] are joined from the back wall onwards while the
// next one starts within `gap` of what is joined so far, so that lone grains rolled or thrown ahead are left
// out. At the start it gives L0 and the column's height H0 (the mean, over bins of 2 gap along x, of the
// highest disk top in each), hence a = H0 / L0; at the end L_inf, hence the runout (L_inf - L0) / L0.
//
// parameters: {"back_wall_x": m (default 0), "gap": m (> 0, default 0.01, about a grain diameter)}.
// lesson.csv: time, (L(t) - L0) / L0 and the pile's height over L0.
#pragma once

#include <memory>

#include "observers/lesson_measures.h"

namespace debrisbox {

void check_runout(const Scene& scene, JsonReader parameters);
std::unique_ptr<LessonMeasure> make_runout(const LessonContext& context);

}  // namespace debrisbox
