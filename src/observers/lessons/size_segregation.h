// Lesson measure "size_segregation" (docs/demos/segregation.md): in a bidisperse flow sheared over its bed,
// the large disks rise (kinetic sieving, Savage & Lun, J. Fluid Mech. 189, 1988: small grains fall into the
// gaps the shear opens, large ones cannot). The measure is the mean height above the bed of the large disks
// minus that of the small ones, over the small diameter: about zero for a mixed start, positive once they
// have separated. Heights are the disk centres' distance from a level bed (a slope-frame scene's bed).
//
// parameters: {"bed": a level wall, "split_radius": m (disks at or above it are large),
//              "average_from": s (the value is the mean of the rows from then on)}.
// lesson.csv: time and the normalised height difference.
#pragma once

#include <memory>

#include "observers/lesson_measures.h"

namespace debrisbox {

void check_size_segregation(const Scene& scene, JsonReader parameters);
std::unique_ptr<LessonMeasure> make_size_segregation(const LessonContext& context);

}  // namespace debrisbox
