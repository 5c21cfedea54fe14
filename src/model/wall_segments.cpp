#include "model/wall_segments.h"

#include <cmath>

namespace debrisbox {

std::vector<WallSegment> build_wall_segments(const std::vector<Wall>& walls) {
  std::vector<WallSegment> out;
  for (std::size_t w = 0; w < walls.size(); ++w) {
    const Wall& wall = walls[w];
    const std::size_t n = wall.points.size();
    const std::size_t edges = wall.closed ? n : n - 1;
    const std::size_t first = out.size();
    for (std::size_t e = 0; e < edges; ++e) {
      const Vec2d a = wall.points[e];
      const Vec2d b = wall.points[(e + 1) % n];
      const double dx = b.x - a.x, dy = b.y - a.y;
      const double len = std::hypot(dx, dy);
      const int pieces = std::max(1, static_cast<int>(std::ceil(len / wall.element_length - 1e-9)));
      for (int k = 0; k < pieces; ++k) {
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
