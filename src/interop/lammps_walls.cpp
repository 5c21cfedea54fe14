#include "interop/lammps_walls.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "common/format.h"

namespace debrisbox {

namespace {

// The part [t0, t1] of the line a + t u inside the box (slab method); nullopt when the line misses it.
std::optional<std::pair<double, double>> chord(Vec2d a, Vec2d u, const Domain& box) {
  double t0 = -std::numeric_limits<double>::infinity(), t1 = -t0;
  const double p[2] = {a.x, a.y}, d[2] = {u.x, u.y}, lo[2] = {box.min.x, box.min.y}, hi[2] = {box.max.x, box.max.y};
  for (int k = 0; k < 2; ++k) {
    if (d[k] == 0.0) {
      if (p[k] < lo[k] || p[k] > hi[k]) return std::nullopt;
      continue;
    }
    double ta = (lo[k] - p[k]) / d[k], tb = (hi[k] - p[k]) / d[k];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
  }
  if (t0 > t1) return std::nullopt;
  return std::make_pair(t0, t1);
}

// The plane a one-edge wall is exactly, when it is one (see the header).
std::optional<LammpsPlane> exact_plane(const Wall& w, const ParticleState& start, const Domain& box) {
  if (w.points.size() != 2 || w.closed) return std::nullopt;
  const Vec2d a = w.points[0], b = w.points[1];
  const double length = std::hypot(b.x - a.x, b.y - a.y);
  if (!(length > 0.0)) return std::nullopt;
  const Vec2d u{(b.x - a.x) / length, (b.y - a.y) / length};
  const auto c = chord(a, u, box);
  const double tol = 1e-9 * length;
  if (!c || c->first < -tol || c->second > length + tol) return std::nullopt;
  const Vec2d left{-u.y, u.x};
  double side = 0.0;  // +1: the open side is the left one
  if (w.solid_side == Wall::Solid::right) side = 1.0;
  if (w.solid_side == Wall::Solid::left) side = -1.0;
  if (side == 0.0) {
    for (std::size_t i = 0; i < start.size(); ++i) {
      if (!start.mobile(i)) continue;
      const double s = (start.x[i] - a.x) * left.x + (start.y[i] - a.y) * left.y;
      const double here = s > 0.0 ? 1.0 : s < 0.0 ? -1.0 : 0.0;
      if (here == 0.0 || (side != 0.0 && here != side)) return std::nullopt;
      side = here;
    }
    if (side == 0.0) return std::nullopt;
  }
  return LammpsPlane{w.name, a, {side * left.x, side * left.y}, w.material};
}

double smallest_mobile_radius(const ParticleState& s) {
  double r = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.mobile(i)) r = std::min(r, s.radius[i]);
  }
  return r;
}

// The row of fixed disks along one wall; returns how many it added.
std::size_t add_disk_row(const Wall& w, double rw, std::vector<LammpsWallDisk>& out) {
  std::vector<Vec2d> pts = w.points;
  if (w.closed) pts.push_back(pts.front());
  const double offset = w.solid_side == Wall::Solid::none ? 0.0 : rw;
  // Disks belong on the left of a wall whose right side is solid: the centres go to the right, and the other way.
  const double to_left = w.solid_side == Wall::Solid::left ? 1.0 : -1.0;
  const std::size_t before = out.size();
  for (std::size_t e = 0; e + 1 < pts.size(); ++e) {
    const Vec2d a = pts[e], b = pts[e + 1];
    const double length = std::hypot(b.x - a.x, b.y - a.y);
    if (!(length > 0.0)) continue;
    const Vec2d u{(b.x - a.x) / length, (b.y - a.y) / length};
    const Vec2d shift{to_left * -u.y * offset, to_left * u.x * offset};
    const int parts = static_cast<int>(std::max(1.0, std::ceil(length / (2.0 * rw) - 1e-9)));
    const bool last_edge = e + 2 == pts.size();
    const int first = e == 0 ? 0 : 1;  // an inner vertex belongs to the edge ending there
    const int last = last_edge && w.closed ? parts - 1 : parts;
    for (int k = first; k <= last; ++k) {
      const double t = length * k / parts;
      out.push_back({{a.x + u.x * t + shift.x, a.y + u.y * t + shift.y}, rw, w.material});
    }
  }
  return out.size() - before;
}

}  // namespace

LammpsWalls lammps_walls(const Scene& scene, const ParticleState& start, const Domain& box) {
  LammpsWalls out;
  const double r_min = smallest_mobile_radius(start);
  for (const Wall& w : scene.walls) {
    if (std::optional<LammpsPlane> p = exact_plane(w, start, box)) {
      out.planes.push_back(*p);
      continue;
    }
    const double rw = std::isfinite(r_min) ? 0.5 * r_min : 0.5 * w.element_length;
    const std::size_t n = add_disk_row(w, rw, out.disks);
    double length = 0.0;
    for (std::size_t e = 0; e + 1 < w.points.size(); ++e) {
      length += std::hypot(w.points[e + 1].x - w.points[e].x, w.points[e + 1].y - w.points[e].y);
    }
    out.approximations.push_back(
        "wall \"" + w.name + "\" (" + std::to_string(w.points.size()) + " points, " + format_double(length) +
        " m) has no exact LAMMPS counterpart (a polyline, or a segment ending inside the box): it is a row of " +
        std::to_string(n) + " fixed disks of radius " + format_double(rw) +
        " m (half the smallest mobile radius), centres at most 2 r_w apart so that neighbours touch, " +
        (w.solid_side == Wall::Solid::none ? std::string("centred on the polyline (this thin wall becomes 2 r_w thick)")
                                           : std::string("offset r_w behind its face (their tops on the polyline)")) +
        ": a face rough by up to 0.17 r_w where it was smooth, with its contact law");
  }
  return out;
}

}  // namespace debrisbox
