// The velocity distribution across the depth of a flow section (paper Figs 5, 6 for the slope,
// Figs 22, 23 for the plain), compared with Takahashi's theoretical profile of a stony debris
// flow (Fig 23):
//
//     u(z) / u_s = 1 - (1 - z/h)^{3/2}
//
// with z the height above the bed, h the flow depth and u_s the surface velocity. Its depth
// average is u_mean / u_s = 1 - 2/5 = 0.6, which is what mean_to_surface is checked against.
//
// A section is the slab of mobile particles whose along-flow coordinate s = x·d lies within
// half_width of s_center, d being the unit downslope direction. u is the velocity component
// along d. The state's velocities are leapfrog half-step values; for a profile that is immaterial.
#pragma once

#include <vector>

#include "analysis/bed_geometry.h"
#include "model/particle_state.h"
#include "scene/scene.h"

namespace debrisbox {

struct Layer {
  double z_mid = 0.0;   // m, height of the layer's middle above the bed
  double u_mean = 0.0;  // m/s, mean u of the particles whose centre is in the layer (0 if none)
  int count = 0;
};

struct VelocityProfile {
  double time = 0.0;        // s; not known here, set by the caller
  double s_center = 0.0;    // m
  double half_width = 0.0;  // m
  double depth = 0.0;       // m, h: max over section particles of z + r
  std::vector<Layer> layers;  // equal slices of [0, depth] by centre height, bed first
  double surface_velocity = 0.0;  // m/s, u_s fitted to the layers (least squares, see .cpp)
  double mean_velocity = 0.0;     // m/s, mean u of the section particles
  // RMS over non-empty layers of (u_layer - u_s f(z_mid/h)), divided by |u_s|; 0 if u_s == 0.
  double takahashi_residual = 0.0;
  double mean_to_surface = 0.0;   // mean_velocity / u_s (theory 0.6); 0 if u_s == 0
  // Sum of disk areas / (2 half_width * depth): approximate, since disks straddling the section
  // edges or the bed are counted whole.
  double solid_fraction = 0.0;
  int count = 0;                  // section particles
};

// Takahashi's shape function f(zeta) = 1 - (1 - zeta)^{3/2}, zeta clamped to [0, 1].
double takahashi_shape(double zeta);

// Ids of the mobile particles with |x·d - s_center| <= half_width, ascending.
std::vector<int> section_members(const ParticleState& state, Vec2d d, double s_center,
                                 double half_width);

// layers >= 1 and half_width > 0 (std::invalid_argument otherwise). An empty section gives
// count 0 and every number 0 (layers then holds `layers` empty entries with z_mid 0).
VelocityProfile velocity_profile(const ParticleState& state, const Bed& bed, Vec2d d,
                                 double s_center, double half_width, int layers);

// Mean along-flow coordinate s = x·d of the mobile particles (subset == nullptr), or of the
// mobile members of *subset. NaN when there are none: 0 would be a plausible but false position,
// and a section centred on it would silently measure the wrong place.
double flow_centroid_s(const ParticleState& state, Vec2d d,
                       const std::vector<int>* subset = nullptr);

}  // namespace debrisbox
