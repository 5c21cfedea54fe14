// Wall elements (src/model/wall_segments.h): polylines split into equal elements with their neighbour
// links, and the vertex rule of closest_point_owned that makes a disk at a joint or a bump one contact
// and a disk in a valley two.
#include "model/wall_segments.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

namespace debrisbox {
namespace {

Wall polyline(std::vector<Vec2d> points, double element_length, bool closed = false) {
  Wall w;
  w.name = "w";
  w.points = std::move(points);
  w.element_length = element_length;
  w.closed = closed;
  return w;
}

TEST(WallSegments, EdgeIsSplitIntoEqualElementsNoLongerThanTheElementLength) {
  // 10 m with elements of at most 3 m: ceil(10 / 3) = 4 elements of 2.5 m.
  const auto segs = build_wall_segments({polyline({{0, 0}, {10, 0}}, 3.0)});
  ASSERT_EQ(segs.size(), 4u);
  for (std::size_t k = 0; k < 4; ++k) {
    EXPECT_NEAR(segs[k].ax, 2.5 * static_cast<double>(k), 1e-12) << k;
    EXPECT_EQ(segs[k].ay, 0.0);
    EXPECT_NEAR(segs[k].length, 2.5, 1e-12) << k;
    EXPECT_EQ(segs[k].ux, 1.0);
    EXPECT_EQ(segs[k].uy, 0.0);
  }
  EXPECT_EQ(segs.back().bx(), 10.0);  // the last element ends on the polyline's vertex
  // An edge shorter than the element length is one element; a diagonal one keeps its direction.
  EXPECT_EQ(build_wall_segments({polyline({{0, 0}, {0.5, 0}}, 1.0)}).size(), 1u);
  const auto diag = build_wall_segments({polyline({{1, 2}, {4, 6}}, 1.0)});  // 5 m along (0.6, 0.8)
  ASSERT_EQ(diag.size(), 5u);
  for (const WallSegment& s : diag) {
    EXPECT_NEAR(s.length, 1.0, 1e-12);
    EXPECT_NEAR(s.ux, 0.6, 1e-12);
    EXPECT_NEAR(s.uy, 0.8, 1e-12);
  }
  EXPECT_NEAR(diag[3].ax, 1 + 3 * 0.6, 1e-12);
  EXPECT_NEAR(diag[3].ay, 2 + 3 * 0.8, 1e-12);
}

TEST(WallSegments, LengthThatIsAWholeNumberOfElementsUpToRoundingIsNotSplitOnceMore) {
  // 2.1 / 0.15 = 14.000000000000002 in double: still 14 elements of 0.15 m, not 15 of 0.14.
  ASSERT_GT(2.1 / 0.15, 14.0);
  const auto segs = build_wall_segments({polyline({{0, 0}, {2.1, 0}}, 0.15)});
  ASSERT_EQ(segs.size(), 14u);
  for (const WallSegment& s : segs) EXPECT_NEAR(s.length, 0.15, 1e-12);
  // An exact multiple: 10 / 2.5 = 4.
  EXPECT_EQ(build_wall_segments({polyline({{0, 0}, {10, 0}}, 2.5)}).size(), 4u);
}

TEST(WallSegments, NeighboursShareTheirVerticesAndAreLinkedWithinAPolylineOnly) {
  Wall a = polyline({{0, 0}, {2, 0}, {2, 3}}, 1.0);  // 2 + 3 elements
  a.record_forces = true;
  const Wall b = polyline({{10, 0}, {12, 0}}, 1.5);  // 2 elements of 1 m
  const auto segs = build_wall_segments({a, b});
  ASSERT_EQ(segs.size(), 7u);
  for (int k = 0; k < 5; ++k) {
    const WallSegment& s = segs[static_cast<std::size_t>(k)];
    EXPECT_EQ(s.wall, 0);
    EXPECT_TRUE(s.records);
    EXPECT_EQ(s.prev, k == 0 ? -1 : k - 1) << k;
    EXPECT_EQ(s.next, k == 4 ? -1 : k + 1) << k;
    if (s.next >= 0) {
      const WallSegment& n = segs[static_cast<std::size_t>(s.next)];
      EXPECT_NEAR(s.bx(), n.ax, 1e-12) << k;
      EXPECT_NEAR(s.by(), n.ay, 1e-12) << k;
    }
  }
  // Across the polyline's vertex (2, 0): element 1 ends there and element 2 starts there, going up.
  EXPECT_EQ(segs[2].ax, 2.0);
  EXPECT_EQ(segs[2].ay, 0.0);
  EXPECT_EQ(segs[2].ux, 0.0);
  EXPECT_EQ(segs[2].uy, 1.0);
  // The second wall: its own index, no links to the first, not recording.
  EXPECT_EQ(segs[5].wall, 1);
  EXPECT_EQ(segs[5].prev, -1);
  EXPECT_EQ(segs[5].next, 6);
  EXPECT_EQ(segs[6].prev, 5);
  EXPECT_EQ(segs[6].next, -1);
  EXPECT_FALSE(segs[6].records);
}

TEST(WallSegments, ClosedWallJoinsItsLastElementToItsFirst) {
  // A 4 x 2 rectangle with elements of at most 1 m: 4 + 2 + 4 + 2 = 12 elements in a ring.
  const auto segs = build_wall_segments({polyline({{0, 0}, {4, 0}, {4, 2}, {0, 2}}, 1.0, true)});
  ASSERT_EQ(segs.size(), 12u);
  for (int k = 0; k < 12; ++k) {
    const WallSegment& s = segs[static_cast<std::size_t>(k)];
    EXPECT_EQ(s.prev, (k + 11) % 12) << k;
    EXPECT_EQ(s.next, (k + 1) % 12) << k;
    const WallSegment& n = segs[static_cast<std::size_t>(s.next)];
    EXPECT_NEAR(s.bx(), n.ax, 1e-12) << k;
    EXPECT_NEAR(s.by(), n.ay, 1e-12) << k;
  }
  // The closing edge runs from (0, 2) back to (0, 0).
  EXPECT_EQ(segs[10].ax, 0.0);
  EXPECT_EQ(segs[10].ay, 2.0);
  EXPECT_EQ(segs[10].uy, -1.0);
  EXPECT_NEAR(segs[11].by(), 0.0, 1e-12);
}

// ---- the vertex rule --------------------------------------------------------------------------------

// The segments that own the point p and whose owned closest point lies within r of it: the contacts a
// disk of radius r at p has.
std::vector<int> contacts(const std::vector<WallSegment>& segs, Vec2d p, double r,
                          std::vector<SegmentPoint>* points = nullptr) {
  std::vector<int> out;
  for (std::size_t k = 0; k < segs.size(); ++k) {
    SegmentPoint cp;
    if (!closest_point_owned(segs[k], segs, p.x, p.y, cp)) continue;
    if (std::hypot(cp.cx - p.x, cp.cy - p.y) < r) {
      out.push_back(static_cast<int>(k));
      if (points) points->push_back(cp);
    }
  }
  return out;
}

TEST(WallSegments, InteriorAndOpenEndsGiveThePlainClosestPoint) {
  const auto segs = build_wall_segments({polyline({{0, 0}, {4, 0}}, 4.0)});
  SegmentPoint cp;
  ASSERT_TRUE(closest_point_owned(segs[0], segs, 1.5, 0.7, cp));
  EXPECT_EQ(cp.cx, 1.5);
  EXPECT_EQ(cp.cy, 0.0);
  ASSERT_TRUE(closest_point_owned(segs[0], segs, -0.3, 0.2, cp));  // before the free start: its end point
  EXPECT_EQ(cp.cx, 0.0);
  ASSERT_TRUE(closest_point_owned(segs[0], segs, 4.5, -0.2, cp));  // past the free end
  EXPECT_EQ(cp.cx, 4.0);
}

TEST(WallSegments, AtAJointOfAStraightWallEveryPointHasOneOwner) {
  // A straight 4 m wall in four 1 m elements: whatever the point, exactly one element owns it, and its
  // closest point is the wall's.
  const auto segs = build_wall_segments({polyline({{0, 0}, {4, 0}}, 1.0)});
  ASSERT_EQ(segs.size(), 4u);
  for (double x = 0.05; x < 4.0; x += 0.05) {
    std::vector<SegmentPoint> cps;
    const auto who = contacts(segs, {x, 0.3}, 0.4, &cps);
    ASSERT_EQ(who.size(), 1u) << x;
    EXPECT_NEAR(cps[0].cx, x, 1e-12);
    EXPECT_EQ(cps[0].cy, 0.0);
  }
  // Exactly over the joint at x = 1: the element ending there owns it (the next sees it at its start).
  EXPECT_EQ(contacts(segs, {1.0, 0.3}, 0.4), std::vector<int>{0});
  EXPECT_EQ(contacts(segs, {1.0001, 0.3}, 0.4), std::vector<int>{1});
}

TEST(WallSegments, ABumpIsOneContactAndAValleyTwo) {
  // Roof /\ with its apex at (0, 1): a disk on top touches the apex once, owned by the rising element.
  const auto roof = build_wall_segments({polyline({{-1, 0}, {0, 1}, {1, 0}}, 2.0)});
  ASSERT_EQ(roof.size(), 2u);
  std::vector<SegmentPoint> cps;
  EXPECT_EQ(contacts(roof, {0.0, 1.3}, 0.4, &cps), std::vector<int>{0});
  EXPECT_NEAR(cps[0].cx, 0.0, 1e-12);
  EXPECT_NEAR(cps[0].cy, 1.0, 1e-12);
  // A little to the right, still closest to the apex: the vertex is still element 0's.
  EXPECT_EQ(contacts(roof, {0.05, 1.3}, 0.4), std::vector<int>{0});
  // Further right the descending element sees the point in its interior and takes it over.
  EXPECT_EQ(contacts(roof, {0.4, 1.1}, 0.4), std::vector<int>{1});

  // Valley \/ with its bottom at (0, 0): a disk resting in it touches both flanks, at (-0.15, 0.15) and
  // (0.15, 0.15) for a centre at (0, 0.3).
  const auto valley = build_wall_segments({polyline({{-1, 1}, {0, 0}, {1, 1}}, 2.0)});
  cps.clear();
  const auto two = contacts(valley, {0.0, 0.3}, 0.4, &cps);
  ASSERT_EQ(two, (std::vector<int>{0, 1}));
  EXPECT_NEAR(cps[0].cx, -0.15, 1e-12);
  EXPECT_NEAR(cps[0].cy, 0.15, 1e-12);
  EXPECT_NEAR(cps[1].cx, 0.15, 1e-12);
  EXPECT_NEAR(cps[1].cy, 0.15, 1e-12);
  // The same vertex seen from below is a bump: one contact, at the vertex.
  cps.clear();
  EXPECT_EQ(contacts(valley, {0.0, -0.3}, 0.4, &cps), std::vector<int>{0});
  EXPECT_NEAR(cps[0].cx, 0.0, 1e-12);
  EXPECT_NEAR(cps[0].cy, 0.0, 1e-12);
}

TEST(WallSegments, AValleysFlankLetsGoOfADiskAsItLeavesTheFlanksEnd) {
  // A flat element, then a ramp rising at 20.6 degrees from the valley's vertex (0, 0); a disk of radius 0.3
  // slides up the ramp 0.25 above it, from over the flat to well up the ramp. The flat's overlap must fall
  // continuously to nothing (each flank keeps its own end in a valley); the old rule cut it by 0.033 m in one
  // place, where the centre passed the vertex's normal. Over the ramp its contact is there throughout.
  const auto segs = build_wall_segments({polyline({{-2, 0}, {0, 0}, {2, 0.75}}, 3.0)});
  ASSERT_EQ(segs.size(), 2u);
  const WallSegment& ramp = segs[1];
  const double r = 0.3, above = 0.25;
  const auto overlap_of = [&](std::size_t k, Vec2d p) {
    SegmentPoint cp;
    if (!closest_point_owned(segs[k], segs, p.x, p.y, cp)) return 0.0;
    return std::max(0.0, r - std::hypot(cp.cx - p.x, cp.cy - p.y));
  };
  double last = -1.0, largest_step = 0.0;
  for (double t = -0.3; t <= 0.6; t += 0.001) {
    const Vec2d p{ramp.ax + t * ramp.ux - above * ramp.uy, ramp.ay + t * ramp.uy + above * ramp.ux};
    const double flat = overlap_of(0, p);
    if (last >= 0.0) largest_step = std::max(largest_step, std::abs(flat - last));
    last = flat;
    if (t >= 0.0) {
      EXPECT_NEAR(overlap_of(1, p), r - above, 1e-12) << t;  // over the ramp: its own face
    }
  }
  EXPECT_LT(largest_step, 0.002);  // a 1 mm move changes a distance by at most 1 mm
  EXPECT_EQ(last, 0.0) << "let go by the end";
}

TEST(WallSegments, AValleySeenFromItsSolidSideIsStillABump) {
  // The same joint from below (behind the flat and the ramp): one owner at the vertex, as before.
  const auto segs = build_wall_segments({polyline({{-2, 0}, {0, 0}, {2, 0.75}}, 3.0)});
  EXPECT_EQ(contacts(segs, {0.05, -0.2}, 0.3), std::vector<int>{0});
  EXPECT_EQ(contacts(segs, {-0.05, -0.2}, 0.3), std::vector<int>{0});
}

// Distance from p to the boundary of the rectangle [0, 4] x [0, 2].
double box_distance(Vec2d p) {
  const double dx = std::max({0.0 - p.x, 0.0, p.x - 4.0}), dy = std::max({0.0 - p.y, 0.0, p.y - 2.0});
  if (dx > 0 || dy > 0) return std::hypot(dx, dy);
  return std::min({p.x, 4.0 - p.x, p.y, 2.0 - p.y});
}

TEST(WallSegments, ClosedRectangleOutsideOneContactInsideCornerTwoInBothOrientations) {
  const std::vector<Vec2d> ccw{{0, 0}, {4, 0}, {4, 2}, {0, 2}};
  const std::vector<Vec2d> cw{{0, 0}, {0, 2}, {4, 2}, {4, 0}};
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> px(-0.5, 4.5), py(-0.5, 2.5);
  const double r = 0.3;
  for (const auto& pts : {ccw, cw}) {
    const auto segs = build_wall_segments({polyline(pts, 0.5, true)});  // 24 elements
    int outside = 0, corner = 0;
    for (int n = 0; n < 20000; ++n) {
      const Vec2d p{px(rng), py(rng)};
      const double d = box_distance(p);
      if (!(d < r - 1e-9)) continue;
      // Skip points within round-off of being r from a wall's line: there "touching" is a coin toss.
      bool marginal = false;
      for (double g : {p.x, 4 - p.x, p.y, 2 - p.y}) marginal = marginal || std::abs(std::abs(g) - r) < 1e-9;
      if (marginal) continue;
      std::vector<SegmentPoint> cps;
      const auto who = contacts(segs, p, r, &cps);
      const bool inside = p.x > 0 && p.x < 4 && p.y > 0 && p.y < 2;
      // Inside, near a corner, both walls of the corner are within r: a valley, two contacts.
      const bool near_two = inside && (std::min(p.x, 4 - p.x) < r) && (std::min(p.y, 2 - p.y) < r);
      ASSERT_EQ(who.size(), near_two ? 2u : 1u) << p.x << " " << p.y;
      // The nearest contact point is the true nearest point of the rectangle.
      double nearest = 1e9;
      for (const SegmentPoint& cp : cps) nearest = std::min(nearest, std::hypot(cp.cx - p.x, cp.cy - p.y));
      EXPECT_NEAR(nearest, d, 1e-12) << p.x << " " << p.y;
      outside += !inside;
      corner += near_two;
    }
    EXPECT_GT(outside, 500);  // both kinds were sampled
    EXPECT_GT(corner, 50);
  }
}

// Segments are linked by 32-bit indices: an edge that would split into more elements than that is refused with
// std::length_error before anything is allocated (the loader refuses far fewer, 1e6, for scenes; this guards
// callers that build walls themselves). Counted in double: 1e300 / 1e-300 is infinite, not an int overflow.
TEST(WallSegments, EdgeOfMoreElementsThanAnIndexCanHoldIsALengthError) {
  for (const auto& [len, el] : {std::pair{1e300, 1e-300}, std::pair{1e300, 1.0}, std::pair{1.0, 1e-300}}) {
    SCOPED_TRACE(std::to_string(len) + " m in " + std::to_string(el) + " m elements");
    Wall w = polyline({{0, 0}, {len, 0}}, el);
    w.name = "slope";
    try {
      build_wall_segments({w});
      ADD_FAILURE() << "expected std::length_error";
    } catch (const std::length_error& e) {
      EXPECT_NE(std::string(e.what()).find("wall \"slope\": an edge of "), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("more than the 2.14748e+09 a scene can hold"), std::string::npos) << e.what();
    }
  }
  // A second wall counts from the elements before it, and is refused alike.
  EXPECT_THROW(build_wall_segments({polyline({{0, 0}, {1, 0}}, 1.0), polyline({{0, 0}, {1e300, 0}}, 1.0)}),
               std::length_error);
  // Far below: a 100 m wall in 1 mm elements is built, 1e5 elements.
  EXPECT_EQ(build_wall_segments({polyline({{0, 0}, {100, 0}}, 1e-3)}).size(), 100000u);
}

}  // namespace
}  // namespace debrisbox
