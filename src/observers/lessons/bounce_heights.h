// Lesson measure "bounce_heights" (the restitution ladder, docs/demos/restitution_ladder.md): each mobile disk
// dropped onto a level bed rises after its first impact to h1; over its drop h0 (both counted from the height
// at which it touches the bed, its radius above the bed's line) h1/h0 = e_clip^2, e_clip the restitution of
// its contact with the bed with the no-tension clip (model/contact_law.h: clipped_restitution), up to the
// gravity impulse during the contact, O(g t_c / v), which a stiff contact keeps under 1 %.
//
// parameters: {"bed": the name of a level wall}. lesson.csv: time and each disk's height above the bed.
#pragma once

#include <memory>

#include "observers/lesson_measures.h"

namespace debrisbox {

void check_bounce_heights(const Scene& scene, JsonReader parameters);
std::unique_ptr<LessonMeasure> make_bounce_heights(const LessonContext& context);

}  // namespace debrisbox
