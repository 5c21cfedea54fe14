// Lesson measure "heap_angle" (the angle of repose, docs/demos/angle_of_repose.md): the angle of the free surface
// of a heap poured onto a level base, once it has settled.
//
// Definition. The mobile disks are binned by centre x in bins of `bin_width`; a bin's surface height is the top
// of its highest disk (y + r) above the base (`base_height`, default the top of the highest fixed disk: a rough
// bed of fixed disks). H is the highest bin. Each flank (the bins left, and right, of the highest bin) is fitted
// with a least-squares line through the bins whose height is between 25 % and 75 % of H: the flat apex and
// the toe (and stray grains that rolled off) are left out. A flank's angle is atan |slope|; value: the mean of
// the two flanks' angles, in degrees.
//
// parameters: {"bin_width": m (required), "base_height": m (default: the top of the fixed disks)}.
// lesson.csv: the latest profile (rewritten at every output time): x, the surface height and both fitted lines.
#pragma once

#include <memory>

#include "observers/lesson_measures.h"

namespace debrisbox {

void check_heap_angle(const Scene& scene, JsonReader parameters);
std::unique_ptr<LessonMeasure> make_heap_angle(const LessonContext& context);

}  // namespace debrisbox
