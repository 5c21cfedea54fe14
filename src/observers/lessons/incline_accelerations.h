// Lesson measure "incline_accelerations" (slide or roll, docs/demos/slide_or_roll.md): disks released at rest
// on a straight bed inclined at theta to gravity (a tilted wall, or a level wall under tilted gravity: theta is
// the angle between gravity and the bed's normal either way) either roll without slipping, a = (2/3) g sin
// theta (I = m r^2 / 2), when their friction with the bed is mu >= tan theta / 3, or slide, a = g (sin theta -
// mu cos theta). With rolling resistance mu_r on the pair (model/contact_law.h, R = r against a wall) rolling
// becomes a = (2/3) g (sin theta - mu_r cos theta), for mu >= (tan theta + 2 mu_r) / 3.
//
// Each disk's acceleration along the bed is the slope of the least-squares line through its along-slope
// velocity at the output times t >= fit_from at which it touches the bed (the first instants, where it sinks
// onto its spring, left out). value: the largest |a / a_expected - 1| over the disks.
//
// parameters: {"bed": the name of a straight wall (two points), "fit_from": s (default 0.05)}.
// lesson.csv: time and each disk's along-slope velocity (m/s, downhill positive).
#pragma once

#include <memory>

#include "observers/lesson_measures.h"

namespace debrisbox {

void check_incline_accelerations(const Scene& scene, JsonReader parameters);
std::unique_ptr<LessonMeasure> make_incline_accelerations(const LessonContext& context);

}  // namespace debrisbox
