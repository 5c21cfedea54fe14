// The dense core of a flow section: the bulk depth, velocity and solid fraction that a hydrodynamic load
// formula (F = alpha rho v^2 h, observers/wall_load_estimate.h) needs.
//
// The top of the highest particle is no flow depth: grains thrown out of the flow set it (16-34 m at a
// solid fraction of 0.004-0.02 in the section upstream of the dam, before), and rho = rho_s c + rho_w (1 - c)
// then fills that whole height with water that is not there. The bulk depth is instead the height below
// which the section's solid fraction, measured in slices from the bed up, stays at or above a threshold:
// the first slice below it ends the core. A packed assembly of disks has an areal solid fraction of
// 0.78 (square) to 0.91 (hexagonal), a sheared dense flow ~0.6-0.8, and the saltating cloud above a flow
// well under 0.1; the threshold, 0.25 unless the scene sets analysis.wall_dense_fraction, lies between,
// low enough that the agitated flows of debrisbox's scenes (0.3-0.5 near the bed on arrival at the dam)
// have a core at all. It is a definition, and the estimate depends on it (docs/paper.md).
//
// Slices are one median particle diameter thick (of the section's particles): a slice holds about one
// layer of grains, so its fraction is the packing's, not one grain's (thinner slices would swing with
// the grains' layering), while the core is still resolved to a grain. Each disk counts with the exact
// area of it that lies in the slice (a circular segment difference), so a grain straddling two slices
// is split between them; disks straddling the section's ends along the flow count whole.
#pragma once

#include <vector>

#include "model/bed_geometry.h"
#include "model/particle_state.h"

namespace debrisbox {

struct DenseCore {
  double depth = 0.0;           // m, h: top of the last slice of the run from the bed at >= the threshold
  double velocity = 0.0;        // m/s, mean u of the core weighted by each disk's area below h (0 if none)
  double solid_fraction = 0.0;  // c: disk area below h / (2 half_width h); 0 if no core
  double slice_thickness = 0.0;  // m, the median diameter of the section's particles
  std::vector<double> slice_fractions;  // solid fraction of each slice from the bed to the highest top
  int count = 0;                // section particles whose centre is below h
  int section_count = 0;        // all section particles
};

// The area of a disk of radius r, centred at height zc, that lies between heights a and b (a <= b).
double disk_area_between(double zc, double r, double a, double b);

// The dense core of the section |x·d - s_center| <= half_width (mobile particles; heights above `bed`,
// u along d) for a threshold solid fraction. std::invalid_argument unless half_width > 0 and
// 0 < threshold < 1. A section without particles, or whose first slice is below the threshold, has no
// core (depth 0).
DenseCore measure_dense_core(const ParticleState& state, const Bed& bed, Vec2d d, double s_center,
                             double half_width, double threshold);

}  // namespace debrisbox
