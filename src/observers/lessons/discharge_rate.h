// Lesson measure "discharge_rate" (the hourglass, docs/demos/hourglass.md): a silo's flat floor is two walls,
// `left` ending and `right` starting at the outlet's edges (at one height y_out): the outlet's width is
// D = right's first point's x - left's last point's x. The mass passed is the mass of the disks whose centre is
// below y_out, or that left the domain (only falling ones do here). The discharge rate W (kg/(m s)) is the
// least-squares slope of mass passed against time over the steady part: from `skip` seconds after the start
// (the outlet's arch forming and the flow starting) until `to_fraction` of the silo's mass has passed (the fill
// still higher than the outlet is wide, where W no longer depends on it).
//
// Beverloo's 2D law, W = C rho_b sqrt(g) (D - k d)^(3/2), gives the expected value with C = 1.2, k = 2.2:
// rho_b, the bulk density of the fill, is its mass over the silo's width times the fill's height at the start
// (the mean of the highest disk tops over bins of 2 d), and d the mean disk diameter.
//
// parameters: {"left": wall, "right": wall, "skip": s (>= 0, default 0.15), "to_fraction": (0, 1], default 0.5}.
// lesson.csv: time and the mass passed.
#pragma once

#include <memory>

#include "observers/lesson_measures.h"

namespace debrisbox {

void check_discharge_rate(const Scene& scene, JsonReader parameters);
std::unique_ptr<LessonMeasure> make_discharge_rate(const LessonContext& context);

}  // namespace debrisbox
