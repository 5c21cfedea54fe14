// Scattering of a flow (paper §3 and conclusion 3: the dry avalanche scatters, the debris flow
// "had less scattering even after passing through discontinuous points"), measured as
//  - isolated: mobile particles flying free of the mass. A particle is isolated when the surface
//    gap to every other alive particle (fixed bed disks included) exceeds its own diameter, and
//    its gap to the bed polyline (z - r) exceeds its diameter too. The gap is scaled by the
//    particle's own size so that a fine grain a boulder-width away counts as thrown out while a
//    boulder resting a fine-grain-width from its neighbours does not.
//  - max_height: the highest jump, max over mobile particles of z - r (height of the particle's
//    lowest point above the bed); a particle overlapping the bed gives a negative value.
//
// The neighbour search is a hashed uniform grid (neighbour_grid.h), so a 100 000-particle state is
// measured in well under a second and a few particles thrown far from the mass do not blow up the
// grid's memory.
#pragma once

#include <cstdint>
#include <vector>

#include "model/bed_geometry.h"
#include "model/particle_state.h"
#include "scene/scene.h"

namespace debrisbox {

struct Scattering {
  int isolated = 0;              // isolated mobile particles (definition above)
  double max_height = 0.0;       // m, max over mobile particles of z - r; 0 when none is mobile
  double isolated_fraction = 0.0;  // isolated / mobile particles; 0 when none is mobile
  int mobile = 0;                // mobile particles examined
};

Scattering measure_scattering(const ParticleState& state, const Bed& bed);

// 1 for every isolated mobile particle, 0 for all others (size = state.size()).
std::vector<std::uint8_t> isolated_mask(const ParticleState& state, const Bed& bed);

// Median radius of the mobile particles (0 when there are none); the natural grid cell scale.
double median_mobile_radius(const ParticleState& state);

}  // namespace debrisbox
