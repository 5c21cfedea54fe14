#include "analysis/velocity_profile.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>

#include "analysis/scattering.h"

namespace debrisbox {

namespace {

double along(const ParticleState& state, std::size_t i, Vec2d d) {
  return state.x[i] * d.x + state.y[i] * d.y;
}

// The section's particles in the flow (centre height above the bed, radius, u along d), and the flyers.
struct SectionSample {
  std::vector<double> z, r, u;
  int flyers = 0;
  double max_top = 0.0;  // m, flyers included
};

SectionSample sample_section(const ParticleState& state, const Bed& bed, Vec2d d, const std::vector<int>& ids) {
  SectionSample out;
  if (ids.empty()) return out;
  const std::vector<std::uint8_t> isolated = isolated_mask(state, bed);
  for (int id : ids) {
    const auto i = static_cast<std::size_t>(id);
    const double z = bed.height({state.x[i], state.y[i]});
    out.max_top = std::max(out.max_top, z + state.radius[i]);
    if (isolated[i]) {
      ++out.flyers;
      continue;
    }
    out.z.push_back(z);
    out.r.push_back(state.radius[i]);
    out.u.push_back(state.vx[i] * d.x + state.vy[i] * d.y);
  }
  return out;
}

// Slices [0, out.depth] into out.layers by centre height: counts, means, standard deviations and which
// are fitted. Returns each particle's layer. A centre is at most depth - r, so only a zero-radius particle
// at the very top could reach index `layers`; it joins the top layer.
std::vector<std::size_t> fill_layers(const SectionSample& p, VelocityProfile& out) {
  const auto n = out.layers.size();
  const double thickness = out.depth / static_cast<double>(n);
  std::vector<std::size_t> slot(p.z.size());
  std::vector<double> sum(n, 0.0), squares(n, 0.0);
  for (std::size_t k = 0; k < p.z.size(); ++k) {
    slot[k] = static_cast<std::size_t>(std::clamp(std::floor(p.z[k] / thickness), 0.0, static_cast<double>(n - 1)));
    sum[slot[k]] += p.u[k];
    ++out.layers[slot[k]].count;
  }
  for (std::size_t l = 0; l < n; ++l) {
    Layer& layer = out.layers[l];
    layer.z_mid = (static_cast<double>(l) + 0.5) * thickness;
    if (layer.count > 0) layer.u_mean = sum[l] / layer.count;
    layer.fitted = layer.count >= out.min_layer_count;
    out.fitted_layers += layer.fitted ? 1 : 0;
  }
  // Deviations from the means, not sums of squares less the square of the sum: no cancellation.
  for (std::size_t k = 0; k < p.z.size(); ++k) {
    const double e = p.u[k] - out.layers[slot[k]].u_mean;
    squares[slot[k]] += e * e;
  }
  for (std::size_t l = 0; l < n; ++l) {
    if (out.layers[l].count > 1) out.layers[l].u_std = std::sqrt(squares[l] / (out.layers[l].count - 1));
  }
  return slot;
}

// The Takahashi fit to the fitted layers, weighted by their counts: the same as a per-particle fit with
// each particle placed at its layer's middle, so that sparsely filled layers (the surface) weigh less.
// h ranges from the top of the fitted layers' particles (never below a fitted layer's middle) to depth.
void fit_profile(const SectionSample& p, const std::vector<std::size_t>& slot, VelocityProfile& out) {
  double h_min = 0.0;
  for (std::size_t k = 0; k < p.z.size(); ++k) {
    if (out.layers[slot[k]].fitted) h_min = std::max({h_min, p.z[k] + p.r[k], out.layers[slot[k]].z_mid});
  }
  std::vector<double> z, u, w;
  for (const Layer& layer : out.layers) {
    z.push_back(layer.z_mid);
    u.push_back(layer.u_mean);
    w.push_back(layer.fitted ? layer.count : 0.0);
  }
  out.fit = fit_takahashi(z, u, w, std::min(h_min, out.depth), out.depth);
  if (std::isfinite(out.fit.surface_velocity) && out.fit.surface_velocity != 0.0) {
    out.mean_to_surface = out.mean_velocity / out.fit.surface_velocity;
  }
}

}  // namespace

std::vector<int> section_members(const ParticleState& state, Vec2d d, double s_center,
                                 double half_width) {
  std::vector<int> ids;
  for (std::size_t i = 0; i < state.size(); ++i) {
    if (state.mobile(i) && std::abs(along(state, i, d) - s_center) <= half_width) {
      ids.push_back(static_cast<int>(i));
    }
  }
  return ids;
}

VelocityProfile velocity_profile(const ParticleState& state, const Bed& bed, Vec2d d, double s_center,
                                 double half_width, int layers, int min_layer_count) {
  if (layers < 1) throw std::invalid_argument("velocity_profile: layers must be >= 1");
  if (!(half_width > 0.0)) throw std::invalid_argument("velocity_profile: half_width must be > 0");
  if (min_layer_count < 1) throw std::invalid_argument("velocity_profile: min_layer_count must be >= 1");
  VelocityProfile out;
  out.s_center = s_center;
  out.half_width = half_width;
  out.min_layer_count = min_layer_count;
  out.layers.assign(static_cast<std::size_t>(layers), Layer{});

  const SectionSample p = sample_section(state, bed, d, section_members(state, d, s_center, half_width));
  out.flyers = p.flyers;
  out.max_top = p.max_top;
  out.count = static_cast<int>(p.z.size());
  if (p.z.empty()) return out;
  constexpr double kPi = 3.14159265358979323846;
  double area = 0.0, u_sum = 0.0;
  for (std::size_t k = 0; k < p.z.size(); ++k) {
    out.depth = std::max(out.depth, p.z[k] + p.r[k]);
    area += kPi * p.r[k] * p.r[k];
    u_sum += p.u[k];
  }
  out.mean_velocity = u_sum / static_cast<double>(p.z.size());
  if (!(out.depth > 0.0)) return out;  // zero-radius particles lying on the bed: no depth to split
  out.solid_fraction = area / (2.0 * half_width * out.depth);
  fit_profile(p, fill_layers(p, out), out);
  return out;
}

double flow_centroid_s(const ParticleState& state, Vec2d d, const std::vector<int>* subset) {
  double sum = 0.0;
  std::size_t n = 0;
  const auto add = [&](std::size_t i) {
    if (!state.mobile(i)) return;
    sum += along(state, i, d);
    ++n;
  };
  if (subset == nullptr) {
    for (std::size_t i = 0; i < state.size(); ++i) add(i);
  } else {
    for (int id : *subset) add(static_cast<std::size_t>(id));
  }
  return n ? sum / static_cast<double>(n) : std::numeric_limits<double>::quiet_NaN();
}

}  // namespace debrisbox
