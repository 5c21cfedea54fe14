#include "model/wall_segments.h"

#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>

#include "common/format.h"

namespace debrisbox {

namespace {

// Segments are linked by std::int32_t indices (prev, next), so a scene holds at most this many. The loader
// refuses far fewer (a million, src/scene/load_scene.cpp); this guards callers that build walls themselves.
constexpr double kMaxSegments = std::numeric_limits<std::int32_t>::max();

// Elements of an edge of length `len`, counted in double: a huge or non-finite count (1e300 m in elements of
// 1e-300 m) is refused instead of overflowing an int.
std::int64_t edge_pieces(double len, const Wall& wall, std::size_t so_far) {
  const double pieces = edge_elements(len, wall.element_length);
  if (!(pieces + static_cast<double>(so_far) <= kMaxSegments)) {
    throw std::length_error("wall \"" + wall.name + "\": an edge of " + format_number(len) + " m in elements of " +
                            format_number(wall.element_length) + " m makes " + format_number(pieces) +
                            " elements, more than the " + format_number(kMaxSegments) + " a scene can hold");
  }
  return static_cast<std::int64_t>(pieces);
}

}  // namespace

std::vector<WallSegment> build_wall_segments(const std::vector<Wall>& walls) {
  std::vector<WallSegment> out;
  for (std::size_t w = 0; w < walls.size(); ++w) {
    const Wall& wall = walls[w];
    const std::size_t n = wall.points.size();
    if (n < 2) continue;  // no edge (the loader requires 2 points, 3 when closed)
    const std::size_t edges = wall.closed ? n : n - 1;
    const std::size_t first = out.size();
    for (std::size_t e = 0; e < edges; ++e) {
      const Vec2d a = wall.points[e];
      const Vec2d b = wall.points[(e + 1) % n];
      const double dx = b.x - a.x, dy = b.y - a.y;
      const double len = std::hypot(dx, dy);
      const std::int64_t pieces = edge_pieces(len, wall, out.size());
      for (std::int64_t k = 0; k < pieces; ++k) {
        WallSegment s;
        // Interpolate the endpoints from the polyline vertices so that neighbours share them exactly.
        const double t0 = static_cast<double>(k) / pieces, t1 = static_cast<double>(k + 1) / pieces;
        s.ax = a.x + dx * t0;
        s.ay = a.y + dy * t0;
        const double ex = (k + 1 == pieces) ? b.x : a.x + dx * t1;
        const double ey = (k + 1 == pieces) ? b.y : a.y + dy * t1;
        s.length = std::hypot(ex - s.ax, ey - s.ay);
        s.ux = (ex - s.ax) / s.length;
        s.uy = (ey - s.ay) / s.length;
        s.wall = static_cast<std::int32_t>(w);
        s.records = wall.record_forces;
        s.material = wall.material;
        s.open = wall.solid_side == Wall::Solid::right ? 1 : wall.solid_side == Wall::Solid::left ? -1 : 0;
        out.push_back(s);
      }
    }
    const std::size_t last = out.size();
    for (std::size_t k = first; k < last; ++k) {
      out[k].prev = k > first ? static_cast<std::int32_t>(k - 1) : -1;
      out[k].next = k + 1 < last ? static_cast<std::int32_t>(k + 1) : -1;
    }
    if (wall.closed && last > first + 1) {
      out[first].prev = static_cast<std::int32_t>(last - 1);
      out[last - 1].next = static_cast<std::int32_t>(first);
    }
  }
  return out;
}

}  // namespace debrisbox
