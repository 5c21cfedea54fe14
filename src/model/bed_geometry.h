// The bed a flow runs on (a slope, a plain, a rough up-and-down profile), as a polyline, and the
// height of a point above it. The analysis measures (velocity profiles, deposit thickness,
// scattering) all need "how far above the ground is this particle", for up to ~100 000 particles
// against beds of up to a few thousand segments, so the queries go through a bounding-box tree
// rather than brute force.
//
// The tree is built over the polyline in segment order: consecutive segments are neighbours in
// space, so halving the index range gives tight boxes without any spatial sorting, and beds that
// are not monotone in x (vertical steps, overhangs) need no special case. A query descends the
// nearer child first and prunes every box farther than the best hit: O(log n) for points near
// the bed and for points high above it alike (a uniform strip bucketing along x, the obvious
// alternative, has to walk every strip within the point's height, which for a particle thrown
// 20 m up over a 5 cm-segment bed is hundreds of strips).
//
// Height is the *unsigned* distance to the nearest bed segment. The bed is below the flow, so a
// signed distance would add nothing but an orientation convention for the polyline to get wrong;
// the price is that a point under the bed also gets a positive height.
#pragma once

#include <cstddef>
#include <vector>

#include "scene/scene.h"

namespace debrisbox {

class Bed {
 public:
  // At least one point (one point = a bed that is a single point). Throws std::invalid_argument
  // for an empty polyline or a non-finite coordinate. Consecutive duplicate points are allowed.
  explicit Bed(std::vector<Vec2d> polyline);

  // Distance from p to the nearest point of the polyline (m).
  double height(Vec2d p) const;

  // The nearest point of the polyline to p (on a tie, any one of the tied points).
  Vec2d closest_point(Vec2d p) const;

  std::size_t segment_count() const { return points_.size() > 1 ? points_.size() - 1 : 1; }

 private:
  struct Hit {
    double distance2;
    Vec2d point;
  };
  struct Box {
    double x_min, y_min, x_max, y_max;
  };
  // Node n covers segments [first, last); a leaf when last - first <= kLeafSegments, otherwise
  // its children are `left` and left + 1 (stored in pairs, so no right index is needed).
  struct Node {
    Box box;
    int first = 0, last = 0;
    int left = -1;
  };
  static constexpr int kLeafSegments = 4;

  Hit nearest(Vec2d p) const;
  Hit segment_hit(int s, Vec2d p) const;
  Vec2d segment_end(int s) const;
  void build(int node);

  std::vector<Vec2d> points_;
  std::vector<Node> nodes_;  // nodes_[0] is the root
};

// The polyline of the scene's analysis bed (/analysis/bed names one of its walls), closed walls closed.
std::vector<Vec2d> bed_polyline(const Scene& scene);

}  // namespace debrisbox
