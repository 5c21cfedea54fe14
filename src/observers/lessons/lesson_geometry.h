// What several lesson measures read of a scene and its particles alike: a wall by name, and the height of the
// particles' top surface in columns along x.
#pragma once

#include <string>
#include <vector>

#include "model/particle_state.h"
#include "scene/scene.h"

namespace debrisbox {

// The wall of /geometry/walls named `name`, nullptr when there is none.
const Wall* find_wall(const Scene& scene, const std::string& name);

// The top (y + r) of the highest alive mobile disk in each of `bins` columns of width `bin_width` from
// x = x_min, over `base`, for the disks whose centre is at `base` or above; -1 for an empty column (a disk
// beyond either end counts in the end column).
std::vector<double> column_tops(const ParticleState& s, double x_min, double bin_width, int bins, double base);

// The mean of the columns that hold a disk (0 when none does).
double mean_top(const std::vector<double>& tops);

}  // namespace debrisbox
