// How disturbed a flow's velocity field is (paper §3, Figs 7-11, and conclusion 4: the debris
// flow's velocity vectors "express the stream line of the fluid", the dry avalanche's are
// disturbed). One dimensionless number so that a wet and a dry run can be compared.
//
// The measure. For every mobile particle i, let N_i be the mobile particles j != i whose centre
// lies within  neighbour_factor * (r_i + r_med)  of i's centre (r_med = median radius of the
// mobile particles, so the neighbourhood scales with the grain size and not with the domain),
// and vbar_i the mean velocity of N_i. Over the particles with |N_i| >= 2 (a lone particle, or a
// pair, has no local field to deviate from):
//
//     roughness = sqrt( mean |v_i - vbar_i|^2 ) / mean |v_i|
//
// i.e. the RMS deviation of each particle from its neighbourhood's mean velocity, relative to
// the flow's mean speed. Properties:
//  - 0 for a rigid translation, whatever its speed;
//  - invariant under a uniform scaling of all velocities (a slower flow is not "smoother");
//  - a smooth shear or a rigid rotation gives a small positive value, of order
//    (velocity gradient * neighbourhood radius) / speed, and only from neighbourhoods that are
//    not symmetric about i (free surface, bed, front): the measure sees the linear part of a
//    field only through that asymmetry, so it is dominated by grain-scale fluctuations;
//  - uncorrelated fluctuations of RMS magnitude sigma about a common mean velocity give about
//    sigma * sqrt(1 + 1/|N|) / mean speed: the measure reads as "fluctuation / speed".
// 0 when fewer than one particle qualifies or the qualifying particles are all at rest.
// Angular velocities are not part of the measure. Velocities are the state's leapfrog half-step
// values, which is immaterial for a field statistic.
#pragma once

#include "model/particle_state.h"

namespace debrisbox {

struct VelocityRoughness {
  double roughness = 0.0;    // the measure above (dimensionless)
  double rms_deviation = 0.0;  // m/s, sqrt(mean |v_i - vbar_i|^2)
  double mean_speed = 0.0;   // m/s, mean |v_i| over the same particles
  int count = 0;             // particles with >= 2 neighbours (the ones averaged over)
};

// neighbour_factor > 0; throws std::invalid_argument otherwise.
VelocityRoughness measure_velocity_roughness(const ParticleState& state,
                                             double neighbour_factor = 3.0);

// measure_velocity_roughness(state, neighbour_factor).roughness
double velocity_roughness(const ParticleState& state, double neighbour_factor = 3.0);

}  // namespace debrisbox
