// The head sample of a flow entering the plain (paper §5, Figs 22 and 24): "two-thirds of the
// particles in the head portion of the flow entering the horizontal plane (if 90 particles
// entered the horizontal, 60 particles from the front were the sample)". The sample is re-drawn
// at every analysis time, so it follows whichever particles are at the front then.
//
// d is the unit flow direction; s = x·d. "On the plain" means s > s_plain_start, with
// s_plain_start the along-flow coordinate of the slope's foot.
#pragma once

#include <vector>

#include "model/particle_state.h"
#include "scene/scene.h"

namespace debrisbox {

// Mobile particles with s > s_plain_start, front first (s descending, ties by ascending id),
// truncated to floor(2n/3) of the n on the plain, but at least one when n >= 1 (a single
// particle on the plain is still the head).
std::vector<int> head_sample(const ParticleState& state, Vec2d d, double s_plain_start);

// Mean of v·d over the mobile members of `subset`; 0 when none is mobile. An empty subset is
// *not* read as "all particles": an empty head sample has no velocity, and silently reporting
// the whole flow's instead would plot a wrong point in Fig 24.
double mean_flow_velocity(const ParticleState& state, Vec2d d, const std::vector<int>& subset);

// Mean of v·d over all mobile particles (paper Fig 12); 0 when there are none.
double mean_flow_velocity(const ParticleState& state, Vec2d d);

}  // namespace debrisbox
