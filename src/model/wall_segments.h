// Wall elements: the scene's polylines split into straight segments, with the neighbour links that
// let a contact at a shared vertex be counted once. Pure geometry, no Box2D.
#pragma once

#include <cmath>
#include <cstdint>
#include <vector>

#include "scene/scene.h"

namespace debrisbox {

struct WallSegment {
  double ax = 0, ay = 0;  // start point, m
  double ux = 0, uy = 0;  // unit direction from start to end
  double length = 0;      // m
  std::int32_t prev = -1; // segment sharing the start point (same polyline), -1 if none
  std::int32_t next = -1; // segment sharing the end point, -1 if none
  std::int32_t wall = 0;  // index of the scene wall (polyline) it belongs to
  bool records = false;   // its wall records forces (a wall probe): the step keeps its force and moment
  // +1: disks belong on its left (from start to end), the right is solid; -1: the other way; 0: a thin wall.
  std::int8_t open = 0;
  MaterialRow material = 0;  // its wall's (scene.h): with a disk's, it picks their contact's law

  double bx() const { return ax + ux * length; }
  double by() const { return ay + uy * length; }
};

// Splits every polyline edge into equal elements no longer than the wall's element_length.
std::vector<WallSegment> build_wall_segments(const std::vector<Wall>& walls);

// Whether the joint from element a to element b (a.next is b) turns towards the side of element `ref` (a or b)
// that the point (px, py) is on: a valley as the point sees it. Elements of one straight edge turn by rounding
// only, and count as straight.
inline bool valley_towards(const WallSegment& a, const WallSegment& b, const WallSegment& ref, double px, double py) {
  constexpr double kStraight = 1e-9;  // |sin| of the turn
  const double turn = a.ux * b.uy - a.uy * b.ux;
  if (std::abs(turn) <= kStraight) return false;
  const double side = ref.ux * (py - ref.ay) - ref.uy * (px - ref.ax);
  return turn * side > 0.0;
}

// Closest point of a segment to (px, py), with the vertex rule applied. Over a straight joint or a bump, a
// contact at the vertex two elements share belongs to exactly one of them: the one ending there, unless the next
// element sees the point in its interior. In a valley each element keeps its own end: a disk there touches both
// flanks, and the flank it moves away from lets go as the disk leaves its end, not while it still overlaps it
// (the old rule dropped that spring in one step, its energy with it: 10^-4 of the work on the paper's bumpy bed,
// docs/verification.md). Returns false when this segment must ignore the point.
struct SegmentPoint {
  double cx, cy;  // closest point on the segment
};
inline bool closest_point_owned(const WallSegment& s, const std::vector<WallSegment>& all, double px,
                                double py, SegmentPoint& out) {
  const double rx = px - s.ax, ry = py - s.ay;
  double proj = rx * s.ux + ry * s.uy;
  if (proj <= 0.0) {
    if (s.prev >= 0) {
      // The previous element owns the vertex for points past its end; over its interior, a valley's is ours too.
      const WallSegment& p = all[static_cast<std::size_t>(s.prev)];
      const bool past_its_end = (px - p.ax) * p.ux + (py - p.ay) * p.uy >= p.length;
      if (past_its_end || !valley_towards(p, s, p, px, py)) return false;
    }
    proj = 0.0;
  } else if (proj >= s.length) {
    if (s.next >= 0) {
      const WallSegment& n = all[static_cast<std::size_t>(s.next)];
      const bool over_next = (px - n.ax) * n.ux + (py - n.ay) * n.uy > 0.0;
      if (over_next && !valley_towards(s, n, n, px, py)) return false;  // interior of next is closer
    }
    proj = s.length;
  }
  out.cx = s.ax + s.ux * proj;
  out.cy = s.ay + s.uy * proj;
  return true;
}

// How deep a disk's centre is behind the face of a solid-sided element (> 0), within the element's extent;
// 0 when it is on the open side, beyond the element's ends, or the element is a thin wall.
inline double depth_behind(const WallSegment& s, double px, double py) {
  if (s.open == 0) return 0.0;
  const double side = s.open * (s.ux * (py - s.ay) - s.uy * (px - s.ax));
  if (side >= 0.0) return 0.0;
  const double along = (px - s.ax) * s.ux + (py - s.ay) * s.uy;
  return along > 0.0 && along < s.length ? -side : 0.0;
}

// The overlap of a disk (centre (px, py), radius r) with a segment, as measurements count it: false when the
// segment does not own the closest point (the vertex rule); else r plus the centre's depth behind a solid
// face, or r minus its distance to the closest point (> 0: touching).
inline bool owned_overlap(const WallSegment& s, const std::vector<WallSegment>& all, double px, double py, double r,
                          double& overlap) {
  SegmentPoint cp;
  if (!closest_point_owned(s, all, px, py, cp)) return false;
  const double depth = depth_behind(s, px, py);
  overlap = r + (depth > 0.0 ? depth : -std::hypot(cp.cx - px, cp.cy - py));
  return true;
}

// Whether a disk's centre, moving in a straight line by (dx, dy) to (px, py) in the last step, crossed the
// segment: its side of the segment's line changed, at a point within the segment. A wall is a line with no
// thickness, so a centre through it has tunnelled: the spring now pushes the disk out on the far side.
inline bool centre_crossed(const WallSegment& s, double px, double py, double dx, double dy) {
  const double side_now = s.ux * (py - s.ay) - s.uy * (px - s.ax);
  const double side_before = side_now - (s.ux * dy - s.uy * dx);
  if ((side_before >= 0.0) == (side_now >= 0.0)) return false;
  const double t = side_before / (side_before - side_now);  // where along the step the line was crossed
  const double qx = px - dx * (1.0 - t), qy = py - dy * (1.0 - t);
  const double along = (qx - s.ax) * s.ux + (qy - s.ay) * s.uy;
  return along >= 0.0 && along <= s.length;
}

}  // namespace debrisbox
