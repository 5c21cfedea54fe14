// Takahashi's theoretical velocity profile of a stony debris flow (paper Fig. 23),
//
//     u(z) = u_s f(z/h),   f(zeta) = 1 - (1 - zeta)^{3/2},
//
// fitted to the layer means of a velocity profile (analysis/velocity_profile.h): u_s the surface velocity,
// h the flow depth, z the height above the bed. Its depth average is u_mean / u_s = 1 - 2/5 = 0.6.
//
// Both u_s and h are fitted. h is not "the highest particle": a grain thrown above the flow, or a few at its
// ragged top, would set it, stretch the profile and leave u_s extrapolated far beyond every measured
// velocity (73 m/s against layers of at most ~33 m/s at 10 s in the deposition, before). Instead h is the
// depth, within [h_min, h_max], whose profile fits the layers best: for a fixed h the model is linear in u_s
// (one basis function f(z/h), common/least_squares.h, weighted by the layer counts), so the fit is a 1-D
// search over h of that linear fit's weighted residual S(h). The caller's bounds say where the surface can
// be: h_min the top of the fitted layers' particles (no fitted layer sits above the surface), h_max the top
// of the highest particle of the flow. The search scans kScanPoints depths, then refines the best by golden
// section in the scan intervals on either side of it: S(h) is smooth but need not have one minimum over
// the whole range, which a golden section alone would assume.
//
// Constraining u_s to the data instead (u_s <= the fastest layer) was rejected: it leaves h wrong and only
// caps the symptom, and the fitted curve then misses every layer.
#pragma once

#include <cmath>
#include <cstddef>
#include <span>

namespace debrisbox {

// f(zeta), zeta clamped to [0, 1].
double takahashi_shape(double zeta);

// Two parameters need three layers to leave one degree of freedom: with two, any pair of layers fits
// exactly (R^2 = 1 whatever the flow does), which would report a shape that was never tested.
inline constexpr std::size_t kTakahashiMinLayers = 3;

struct TakahashiFit {
  double surface_velocity = NAN;  // m/s, u_s; NaN when not fitted
  double depth = NAN;             // m, h; NaN when not fitted
  // R^2 of the layer means about their weighted mean, weighted by the counts as fitted (least_squares.h):
  // 1 on the profile, negative when a constant would fit better (a flow that slides on the bed).
  double r_squared = NAN;
  // RMS over the layers of (u - u_s f(z/h)), unweighted, / |u_s|: the shape mismatch layer by layer, a
  // mismatch near the surface counting as much as one near the bed.
  double residual = NAN;
  std::size_t layers = 0;  // layers fitted (those with a weight > 0)
};

// Fits layers at heights z (m) with mean velocities u (m/s) and weights (particle counts; a layer of
// weight 0 is left out). Not fitted (NaN) with fewer than kTakahashiMinLayers layers, or when
// !(h_min > 0) or h_max < h_min; h_max == h_min fixes h. std::invalid_argument when the sizes differ.
TakahashiFit fit_takahashi(std::span<const double> z, std::span<const double> u, std::span<const double> weights,
                           double h_min, double h_max);

}  // namespace debrisbox
