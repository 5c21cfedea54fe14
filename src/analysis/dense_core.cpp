#include "analysis/dense_core.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "analysis/velocity_profile.h"

namespace debrisbox {

namespace {

constexpr double kPi = 3.14159265358979323846;

// The area of a disk of radius r below the line at offset v from its centre (v clamped to [-r, r]).
double disk_area_below(double r, double v) {
  if (!(r > 0.0)) return 0.0;
  const double s = std::clamp(v, -r, r);
  return r * r * (0.5 * kPi + std::asin(s / r)) + s * std::sqrt(std::max(r * r - s * s, 0.0));
}

struct SectionDisks {
  std::vector<double> z, r, u;
};

SectionDisks section_disks(const ParticleState& state, const Bed& bed, Vec2d d, double s_center, double half_width) {
  SectionDisks out;
  for (int id : section_members(state, d, s_center, half_width)) {
    const auto i = static_cast<std::size_t>(id);
    out.z.push_back(bed.height({state.x[i], state.y[i]}));
    out.r.push_back(state.radius[i]);
    out.u.push_back(state.vx[i] * d.x + state.vy[i] * d.y);
  }
  return out;
}

double median_diameter(std::vector<double> radii) {
  const auto mid = radii.begin() + static_cast<std::ptrdiff_t>(radii.size() / 2);
  std::nth_element(radii.begin(), mid, radii.end());
  return 2.0 * *mid;
}

// The solid fraction of each slice [k t, (k + 1) t] from the bed to the highest top, each disk adding its
// area to the few slices it spans (the part below the bed, of a disk pressed into it, is not counted).
std::vector<double> slice_fractions(const SectionDisks& p, double t, double width) {
  double top = 0.0;
  for (std::size_t k = 0; k < p.z.size(); ++k) top = std::max(top, p.z[k] + p.r[k]);
  std::vector<double> area(static_cast<std::size_t>(std::ceil(top / t)), 0.0);
  for (std::size_t k = 0; k < p.z.size(); ++k) {
    const auto first = static_cast<std::size_t>(std::max(std::floor((p.z[k] - p.r[k]) / t), 0.0));
    const auto last = std::min(static_cast<std::size_t>(std::floor((p.z[k] + p.r[k]) / t)), area.size() - 1);
    for (std::size_t s = first; s <= last; ++s) {
      area[s] += disk_area_between(p.z[k], p.r[k], static_cast<double>(s) * t, static_cast<double>(s + 1) * t);
    }
  }
  for (double& a : area) a /= width * t;
  return area;
}

}  // namespace

double disk_area_between(double zc, double r, double a, double b) {
  return disk_area_below(r, b - zc) - disk_area_below(r, a - zc);
}

DenseCore measure_dense_core(const ParticleState& state, const Bed& bed, Vec2d d, double s_center,
                             double half_width, double threshold) {
  if (!(half_width > 0.0)) throw std::invalid_argument("measure_dense_core: half_width must be > 0");
  if (!(threshold > 0.0 && threshold < 1.0)) throw std::invalid_argument("measure_dense_core: threshold must be in (0, 1)");
  DenseCore core;
  const SectionDisks p = section_disks(state, bed, d, s_center, half_width);
  core.section_count = static_cast<int>(p.z.size());
  if (p.z.empty()) return core;
  core.slice_thickness = median_diameter(p.r);
  if (!(core.slice_thickness > 0.0)) return core;  // points, not disks: no area to measure
  const double width = 2.0 * half_width;
  core.slice_fractions = slice_fractions(p, core.slice_thickness, width);
  const auto dense = std::find_if(core.slice_fractions.begin(), core.slice_fractions.end(),
                                  [&](double c) { return c < threshold; });
  core.depth = static_cast<double>(dense - core.slice_fractions.begin()) * core.slice_thickness;
  if (!(core.depth > 0.0)) return core;
  double area = 0.0, momentum = 0.0;
  for (std::size_t k = 0; k < p.z.size(); ++k) {
    const double a = disk_area_between(p.z[k], p.r[k], 0.0, core.depth);
    area += a;
    momentum += a * p.u[k];
    if (p.z[k] < core.depth) ++core.count;
  }
  core.velocity = area > 0.0 ? momentum / area : 0.0;
  core.solid_fraction = area / (width * core.depth);
  return core;
}

}  // namespace debrisbox
