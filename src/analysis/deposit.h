// The deposit a debris flow leaves on the plain (paper §5, Fig 25: "The deposited particles
// formed a mass that was 86.8 m long and of 10.7 m thick").
//
// Only the bulk counts: mobile particles that are not isolated in the sense of scattering.h
// (a few grains thrown clear of the mass would otherwise stretch the length arbitrarily), and, when the
// scene has a plain, only those whose centre is on it (s >= plain_start): the paper's deposit is the mass
// on the plain, while a third of the assembly may still be on the slope at 18 s (before 0.5.0 the slope's
// tail was counted, and it made most of a 380 m "deposit").
//  - length = s_max - s_min, the along-flow extent of the bulk's disks, s = x·d, each disk
//    spanning [s - r, s + r];
//  - central_length: the along-flow extent of the middle 95 % of the bulk's disk area (from the centre
//    at which 2.5 % of it lies behind to the one at which 97.5 % does), which a few grains still rolling
//    ahead of the heap do not stretch;
//  - max_thickness = max over the bulk of z + r, the top of the highest disk above the bed.
// d is the unit flow direction. With no bulk particle everything is 0.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "model/bed_geometry.h"
#include "model/particle_state.h"
#include "scene/scene.h"

namespace debrisbox {

struct Deposit {
  double length = 0.0;         // m, s_max - s_min
  double max_thickness = 0.0;  // m, max over the bulk of z + r
  double s_min = 0.0;          // m, min over the bulk of s - r
  double s_max = 0.0;          // m, max over the bulk of s + r
  double central_length = 0.0; // m, extent of the middle 95 % of the bulk's disk area
  int count = 0;               // bulk particles
  int behind = 0;              // mobile particles whose centre is not yet on the plain (0 without a plain)
};

// `plain_start`: the s at which the plain begins (no plain: every position counts).
Deposit measure_deposit(const ParticleState& state, const Bed& bed, Vec2d d,
                        std::optional<double> plain_start = std::nullopt);

// The same measure over the mobile particles with exclude[i] == 0 (exclude has state.size()
// entries, e.g. from isolated_mask()), for callers that already hold the mask.
Deposit measure_deposit(const ParticleState& state, const Bed& bed, Vec2d d,
                        const std::vector<std::uint8_t>& exclude, std::optional<double> plain_start = std::nullopt);

// The deposit as the paper measures it (§5: "the deposited particles formed a mass that was 86.8 m long and of
// 10.7 m thick", at rest by 18 s, Fig. 24): the disks at rest on the plain, and how much of the assembly they are.
//  - fraction: of all mobile disks, those whose centre is on the plain (every position without a plain) and whose
//    speed is below `rest_speed`, isolated ones included: 1 when all of the mass has come to rest on the plain, as
//    the paper's had, however its shape;
//  - length, max_thickness, count: measured as measure_deposit does, over those of them that are not isolated.
// Beside measure_deposit's bulk, which takes every disk on the plain whether it still moves or not, this says
// whether the mass the paper describes exists at all: a flow still moving has a bulk but little at rest.
struct RestingMass {
  double fraction = 0.0;       // of the mobile disks
  double length = 0.0;         // m
  double max_thickness = 0.0;  // m
  int count = 0;
};

RestingMass measure_resting_mass(const ParticleState& state, const Bed& bed, Vec2d d, double rest_speed,
                                 std::optional<double> plain_start = std::nullopt);

}  // namespace debrisbox
