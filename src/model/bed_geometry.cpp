#include "model/bed_geometry.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace debrisbox {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

double sq(double v) { return v * v; }

}  // namespace

Bed::Bed(std::vector<Vec2d> polyline) : points_(std::move(polyline)) {
  if (points_.empty()) throw std::invalid_argument("Bed: the polyline has no points");
  for (const Vec2d& p : points_) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) {
      throw std::invalid_argument("Bed: the polyline has a non-finite coordinate");
    }
  }
  const int segments = static_cast<int>(segment_count());
  // A tree over n segments with leaves of up to kLeafSegments has fewer than 2 n / k + 1 nodes.
  nodes_.reserve(static_cast<std::size_t>(2 * segments / kLeafSegments + 2));
  nodes_.push_back(Node{Box{}, 0, segments, -1});
  build(0);
}

Vec2d Bed::segment_end(int s) const {
  // A single-point bed is one degenerate segment from the point to itself.
  return points_.size() > 1 ? points_[static_cast<std::size_t>(s) + 1] : points_.front();
}

void Bed::build(int node) {
  const int first = nodes_[static_cast<std::size_t>(node)].first;
  const int last = nodes_[static_cast<std::size_t>(node)].last;
  Box box{kInf, kInf, -kInf, -kInf};
  for (int s = first; s < last; ++s) {
    for (const Vec2d& p : {points_[static_cast<std::size_t>(s)], segment_end(s)}) {
      box.x_min = std::min(box.x_min, p.x);
      box.y_min = std::min(box.y_min, p.y);
      box.x_max = std::max(box.x_max, p.x);
      box.y_max = std::max(box.y_max, p.y);
    }
  }
  nodes_[static_cast<std::size_t>(node)].box = box;
  if (last - first <= kLeafSegments) return;
  const int mid = first + (last - first) / 2;
  const int left = static_cast<int>(nodes_.size());
  nodes_[static_cast<std::size_t>(node)].left = left;
  // Both children are appended before either is built, so that they sit side by side.
  nodes_.push_back(Node{Box{}, first, mid, -1});
  nodes_.push_back(Node{Box{}, mid, last, -1});
  build(left);
  build(left + 1);
}

Bed::Hit Bed::segment_hit(int s, Vec2d p) const {
  const Vec2d a = points_[static_cast<std::size_t>(s)];
  const Vec2d b = segment_end(s);
  const double ex = b.x - a.x, ey = b.y - a.y;
  const double len2 = ex * ex + ey * ey;
  double t = 0.0;
  if (len2 > 0.0) t = std::clamp(((p.x - a.x) * ex + (p.y - a.y) * ey) / len2, 0.0, 1.0);
  const Vec2d q{a.x + t * ex, a.y + t * ey};
  return {sq(p.x - q.x) + sq(p.y - q.y), q};
}

Bed::Hit Bed::nearest(Vec2d p) const {
  const auto box_distance2 = [&](int node) {
    const Box& b = nodes_[static_cast<std::size_t>(node)].box;
    const double dx = std::max({0.0, b.x_min - p.x, p.x - b.x_max});
    const double dy = std::max({0.0, b.y_min - p.y, p.y - b.y_max});
    return dx * dx + dy * dy;
  };
  Hit best{kInf, points_.front()};
  // Depth-first, nearer child first: the first leaf reached is usually the right one, and the
  // best distance it gives prunes nearly every other box. The stack holds at most one pending
  // sibling per level, and the tree is at most ~32 levels deep for any int-sized bed.
  int stack[128];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const int node = stack[--top];
    if (box_distance2(node) >= best.distance2) continue;
    const Node& n = nodes_[static_cast<std::size_t>(node)];
    if (n.left < 0) {
      for (int s = n.first; s < n.last; ++s) {
        const Hit h = segment_hit(s, p);
        if (h.distance2 < best.distance2) best = h;
      }
      continue;
    }
    const double d_left = box_distance2(n.left), d_right = box_distance2(n.left + 1);
    const bool left_first = d_left <= d_right;
    stack[top++] = left_first ? n.left + 1 : n.left;  // the farther one waits
    stack[top++] = left_first ? n.left : n.left + 1;
  }
  return best;
}

double Bed::height(Vec2d p) const { return std::sqrt(nearest(p).distance2); }

Vec2d Bed::closest_point(Vec2d p) const { return nearest(p).point; }

std::vector<Vec2d> bed_polyline(const Scene& scene) {
  for (const Wall& w : scene.walls) {
    if (w.name == scene.analysis->bed) {
      std::vector<Vec2d> p = w.points;
      if (w.closed) p.push_back(w.points.front());
      return p;
    }
  }
  return {};
}

}  // namespace debrisbox
