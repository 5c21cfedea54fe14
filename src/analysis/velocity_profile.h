// The velocity distribution across the depth of a flow section (paper Figs 5, 6 for the slope,
// Figs 22, 23 for the plain), compared with Takahashi's theoretical profile of a stony debris
// flow (Fig 23, analysis/takahashi_fit.h):
//
//     u(z) / u_s = 1 - (1 - z/h)^{3/2}
//
// with z the height above the bed, h the flow depth and u_s the surface velocity. Its depth
// average is u_mean / u_s = 1 - 2/5 = 0.6, which is what mean_to_surface is checked against.
//
// A section is the slab of mobile particles whose along-flow coordinate s = x·d lies within
// half_width of s_center, d being the unit downslope direction. u is the velocity component
// along d. The state's velocities are leapfrog half-step values; for a profile that is immaterial.
//
// The profile is of the flow, not of the grains thrown out of it: a section particle that is
// isolated (analysis/scattering.h: more than its diameter from every other particle and from the
// bed) is in flight, carried by no contact, and is left out and counted as a flyer. Its height
// says nothing about the flow's depth, yet it would set the layers' range: in the deposition at
// 10 s one grain 41 m up made 5 m layers of a flow 3-6 m deep.
//
// The remaining particles are sliced by centre height into `layers` equal layers of [0, depth],
// depth the top of the highest of them. Only layers holding at least `min_layer_count` particles
// are fitted (the scene's analysis.profiles.min_layer_count, default 5): the mean of one or two
// grains at the ragged top of a flow is a sample of its scatter, not of its profile, and would
// weigh as much in the shape as a layer of thirty. u_s and h are fitted together
// (takahashi_fit.h), h between the top of the fitted layers' particles and depth.
#pragma once

#include <vector>

#include "analysis/takahashi_fit.h"
#include "model/bed_geometry.h"
#include "model/particle_state.h"
#include "scene/scene.h"

namespace debrisbox {

struct Layer {
  double z_mid = 0.0;   // m, height of the layer's middle above the bed
  double u_mean = 0.0;  // m/s, mean u of the particles whose centre is in the layer (0 if none)
  double u_std = NAN;   // m/s, their sample standard deviation (n - 1); NaN with fewer than 2
  int count = 0;
  bool fitted = false;  // count >= min_layer_count: the Takahashi fit uses it
};

struct VelocityProfile {
  double time = 0.0;        // s; not known here, set by the caller
  double s_center = 0.0;    // m
  double half_width = 0.0;  // m
  double depth = 0.0;       // m, max over the profile's particles (flyers left out) of z + r
  double max_top = 0.0;     // m, the same over every section particle, flyers included
  std::vector<Layer> layers;  // equal slices of [0, depth] by centre height, bed first
  int min_layer_count = 0;    // the least count of a fitted layer
  int fitted_layers = 0;      // layers with fitted == true
  TakahashiFit fit;           // u_s, h, R^2, residual; NaN with fewer than kTakahashiMinLayers fitted layers
  double mean_velocity = 0.0;     // m/s, mean u of the profile's particles (flyers left out)
  double mean_to_surface = NAN;   // mean_velocity / u_s (theory 0.6); NaN when not fitted or u_s == 0
  // Sum of the profile's disk areas / (2 half_width * depth): approximate, since disks straddling the
  // section edges or the bed are counted whole.
  double solid_fraction = 0.0;
  int count = 0;    // the profile's particles: section particles less the flyers
  int flyers = 0;   // isolated section particles, left out
};

// Ids of the mobile particles with |x·d - s_center| <= half_width, ascending.
std::vector<int> section_members(const ParticleState& state, Vec2d d, double s_center,
                                 double half_width);

// layers >= 1, half_width > 0 and min_layer_count >= 1 (std::invalid_argument otherwise). A section with
// no particle in the flow gives count 0, depth 0, no fit, and `layers` empty entries with z_mid 0.
VelocityProfile velocity_profile(const ParticleState& state, const Bed& bed, Vec2d d, double s_center,
                                 double half_width, int layers, int min_layer_count);

// Mean along-flow coordinate s = x·d of the mobile particles (subset == nullptr), or of the
// mobile members of *subset. NaN when there are none: 0 would be a plausible but false position,
// and a section centred on it would silently measure the wrong place.
double flow_centroid_s(const ParticleState& state, Vec2d d,
                       const std::vector<int>* subset = nullptr);

}  // namespace debrisbox
