// Concentration of boulders in the head of the flow (paper §6, Figs 26-31), by "statistically
// pursuing each particle" (conclusion 1).
//
// Order along the flow: with d the unit flow direction and s = x·d, a particle's head rank is
// 1 for the largest s (the front), 2 for the next, ... over the mobile particles; ties in s go
// to the lower id so that ranks are a deterministic permutation.
//
//  - passes (Fig 26, "how many particles does a given particle pass"): between an initial and a
//    final state, over the particles mobile in both,
//        passes = #(ahead initially and behind finally) - #(behind initially and ahead finally)
//               = rank_initial - rank_final,
//    positive for a particle that moved towards the head. Aggregated by radius class.
//  - head radii (Figs 27-31): the radii of the n particles nearest the head against their rank,
//    with the least-squares line radius = intercept + slope * rank. A negative slope means larger
//    particles nearer the head (rank 1), the paper's boulder concentration.
#pragma once

#include <vector>

#include "model/particle_state.h"
#include "scene/scene.h"

namespace debrisbox {

// state.size() entries: the head rank of each mobile particle, -1 for the others.
std::vector<int> head_ranks(const ParticleState& state, Vec2d d);

struct RadiusClassPasses {
  double r_lo = 0.0;  // m, class [r_lo, r_hi)
  double r_hi = 0.0;
  int count = 0;
  double mean_passes = 0.0;
};

// Per-particle passes between `initial` and `final` (ids are indices into both states; only the
// ids present and mobile in both take part, and the ranks are recomputed over that common set so
// that particles lost on the way do not count as having been passed). 0 for the others.
std::vector<int> passes(const ParticleState& initial, const ParticleState& final, Vec2d d);

// Mean passes by radius class [k w, (k+1) w), k = floor(r / w), using the initial radius.
// Only non-empty classes are returned, smallest radii first. class_width > 0
// (std::invalid_argument otherwise).
std::vector<RadiusClassPasses> passes_by_radius(const ParticleState& initial,
                                                const ParticleState& final, Vec2d d,
                                                double class_width);

struct HeadRadii {
  std::vector<int> rank;       // 1 .. min(n, mobile), ascending
  std::vector<double> radius;  // m, of the particle with that rank
  double intercept = 0.0;      // m, least squares radius = intercept + slope * rank
  double slope = 0.0;          // m per rank; 0 (and intercept = mean) with fewer than 2 points
  double mean_radius = 0.0;    // m
};

// The n particles nearest the head (n >= 1, std::invalid_argument otherwise); fewer when fewer
// are mobile.
HeadRadii head_radii(const ParticleState& state, Vec2d d, int n = 100);

}  // namespace debrisbox
