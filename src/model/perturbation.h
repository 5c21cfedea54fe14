// particles.perturbation (scene.h, docs/scene-format.md): every mobile disk of a start state moved by the same
// tiny distance, each in a direction of its own, so that two runs of one assembly differ by chaos alone. This
// is the yardstick `debrisbox verify` judges a time step against: a change of Δt perturbs a run much as a
// 10^-9 m nudge does, and what follows from either is the flow's chaos, not an error of the step.
//
// The directions depend only on the seed and the disks' order: std::mt19937_64 (fully specified by the
// standard) draws a point of the square [-1, 1]^2 until it falls inside the unit circle (and off its centre),
// which is then scaled to unit length, so no implementation-defined distribution and no trigonometric
// function enters, and the same seed moves the same disks the same way everywhere.
#pragma once

#include "common/vec2.h"
#include "model/particle_state.h"
#include "scene/scene.h"

namespace debrisbox {

// Moves every mobile disk of `state` (alive, not fixed) by p.displacement along the next direction drawn with
// p.seed, in id order; fixed and removed disks keep their place and draw nothing. Velocities are untouched.
void perturb_particles(const Perturbation& p, ParticleState& state);

// The k-th unit vector (k = 0, 1, ...) perturb_particles draws with `seed`: for tests.
Vec2d perturbation_direction(std::uint64_t seed, std::size_t k);

}  // namespace debrisbox
