#include "analysis/velocity_profile.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace debrisbox {

namespace {

double along(const ParticleState& state, std::size_t i, Vec2d d) {
  return state.x[i] * d.x + state.y[i] * d.y;
}

}  // namespace

double takahashi_shape(double zeta) {
  const double c = 1.0 - std::clamp(zeta, 0.0, 1.0);
  return 1.0 - c * std::sqrt(c);
}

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

VelocityProfile velocity_profile(const ParticleState& state, const Bed& bed, Vec2d d,
                                 double s_center, double half_width, int layers) {
  if (layers < 1) throw std::invalid_argument("velocity_profile: layers must be >= 1");
  if (!(half_width > 0.0)) throw std::invalid_argument("velocity_profile: half_width must be > 0");
  VelocityProfile out;
  out.s_center = s_center;
  out.half_width = half_width;
  out.layers.assign(static_cast<std::size_t>(layers), Layer{});

  const std::vector<int> ids = section_members(state, d, s_center, half_width);
  if (ids.empty()) return out;
  out.count = static_cast<int>(ids.size());

  std::vector<double> z(ids.size());
  std::vector<double> u(ids.size());
  double area = 0.0;
  double u_sum = 0.0;
  constexpr double kPi = 3.14159265358979323846;
  for (std::size_t k = 0; k < ids.size(); ++k) {
    const auto i = static_cast<std::size_t>(ids[k]);
    const double r = state.radius[i];
    z[k] = bed.height({state.x[i], state.y[i]});
    u[k] = state.vx[i] * d.x + state.vy[i] * d.y;
    out.depth = std::max(out.depth, z[k] + r);
    area += kPi * r * r;
    u_sum += u[k];
  }
  out.mean_velocity = u_sum / static_cast<double>(ids.size());
  if (!(out.depth > 0.0)) return out;  // zero-radius particles lying on the bed: no depth to split
  out.solid_fraction = area / (2.0 * half_width * out.depth);

  // Layers slice [0, h] by the particle centre's height. A centre is at most h - r, so only a
  // zero-radius particle at the very top could reach index `layers`; it joins the top layer.
  const double thickness = out.depth / layers;
  std::vector<double> layer_u(out.layers.size(), 0.0);
  for (std::size_t k = 0; k < ids.size(); ++k) {
    const double slot = std::floor(z[k] / thickness);
    const auto l = static_cast<std::size_t>(std::clamp(slot, 0.0, static_cast<double>(layers - 1)));
    layer_u[l] += u[k];
    ++out.layers[l].count;
  }
  for (std::size_t l = 0; l < out.layers.size(); ++l) {
    Layer& layer = out.layers[l];
    layer.z_mid = (static_cast<double>(l) + 0.5) * thickness;
    if (layer.count > 0) layer.u_mean = layer_u[l] / layer.count;
  }

  // u_s minimises sum_l n_l (u_l - u_s f_l)^2 with f_l = f(z_mid_l / h): linear in u_s, so
  //   u_s = sum n_l f_l u_l / sum n_l f_l^2.
  // Weighting by the counts makes the fit the same as a per-particle fit with each particle
  // placed at its layer's middle, so sparsely filled layers (the surface) do not dominate.
  double num = 0.0, den = 0.0;
  for (const Layer& layer : out.layers) {
    if (layer.count == 0) continue;
    const double f = takahashi_shape(layer.z_mid / out.depth);
    num += layer.count * f * layer.u_mean;
    den += layer.count * f * f;
  }
  out.surface_velocity = den > 0.0 ? num / den : 0.0;
  if (out.surface_velocity == 0.0) return out;

  // The residual is unweighted on purpose: it measures the *shape* of the profile layer by
  // layer, and a shape mismatch near the surface matters as much as one near the bed.
  double r2 = 0.0;
  int filled = 0;
  for (const Layer& layer : out.layers) {
    if (layer.count == 0) continue;
    const double e = layer.u_mean - out.surface_velocity * takahashi_shape(layer.z_mid / out.depth);
    r2 += e * e;
    ++filled;
  }
  out.takahashi_residual = std::sqrt(r2 / filled) / std::abs(out.surface_velocity);
  out.mean_to_surface = out.mean_velocity / out.surface_velocity;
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
