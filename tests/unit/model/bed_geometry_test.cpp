// The bed polyline (src/model/bed_geometry.h): heights and closest points on shapes whose answers are
// known, and a brute-force cross-check of its accelerated search on a rough 2000-vertex profile.
#include "model/bed_geometry.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

#include "unit/analysis/synthetic_states.h"

namespace debrisbox {
namespace {

using namespace analysis_fixtures;

double brute_height(const std::vector<Vec2d>& bed, Vec2d p) {
  double best = std::hypot(p.x - bed[0].x, p.y - bed[0].y);
  for (std::size_t k = 0; k + 1 < bed.size(); ++k) {
    const Vec2d a = bed[k], b = bed[k + 1];
    const double ex = b.x - a.x, ey = b.y - a.y;
    const double t = std::clamp(((p.x - a.x) * ex + (p.y - a.y) * ey) / (ex * ex + ey * ey), 0.0, 1.0);
    best = std::min(best, std::hypot(p.x - a.x - t * ex, p.y - a.y - t * ey));
  }
  return best;
}

TEST(BedGeometry, VShapeHeightsAndClosestPoints) {
  const Bed bed({{-10, 10}, {0, 0}, {10, 10}});
  EXPECT_NEAR(bed.height({0, 5}), 5 / std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(bed.height({5, 0}), 5 / std::sqrt(2.0), 1e-12);  // below a branch: still unsigned
  EXPECT_NEAR(bed.height({0, -3}), 3.0, 1e-12);                // nearest to the vertex
  EXPECT_NEAR(bed.height({20, 10}), 10.0, 1e-12);              // beyond the right end
  EXPECT_NEAR(bed.height({0, 100}), std::hypot(10.0, 90.0), 1e-12);  // the right end is nearest
  const Vec2d q = bed.closest_point({0, 5});
  EXPECT_NEAR(std::abs(q.x), 2.5, 1e-12);
  EXPECT_NEAR(q.y, 2.5, 1e-12);
  EXPECT_NEAR(bed.closest_point({-30, 12}).x, -10.0, 1e-12);
}

TEST(BedGeometry, ThirtyDegreeSlopeThenPlain) {
  const Vec2d foot = on_slope(100, 0);
  const Bed bed({{0, 0}, foot, {foot.x + 80, foot.y}});
  for (double z : {0.0, 0.3, 2.0, 7.5}) {
    EXPECT_NEAR(bed.height(on_slope(40, z)), z, 1e-9) << z;
    EXPECT_NEAR(bed.height({foot.x + 40, foot.y + z}), z, 1e-9) << z;
  }
  const Vec2d q = bed.closest_point(on_slope(40, 3));
  EXPECT_NEAR(q.x, on_slope(40, 0).x, 1e-9);
  EXPECT_NEAR(q.y, on_slope(40, 0).y, 1e-9);
}

TEST(BedGeometry, RoughProfileMatchesBruteForce) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> bump(-0.5, 0.5), step(0.05, 0.5);
  std::vector<Vec2d> pts{{0, 100}};
  for (int k = 0; k < 2000; ++k) {
    // Down a 30-degree slope with bumps, a vertical step now and then, then a plain.
    const double dx = (k % 97 == 0) ? 0.0 : step(rng);
    const double dy = (k < 1200 ? -std::tan(kPi / 6) * dx : 0.0) + bump(rng);
    pts.push_back({pts.back().x + dx, pts.back().y + dy});
  }
  const Bed bed(pts);
  const double x_max = pts.back().x;
  std::uniform_real_distribution<double> px(-50, x_max + 50), py(-50, 200);
  for (int k = 0; k < 3000; ++k) {
    const Vec2d p{px(rng), py(rng)};
    ASSERT_NEAR(bed.height(p), brute_height(pts, p), 1e-9) << p.x << " " << p.y;
  }
}

TEST(BedGeometry, DegenerateBeds) {
  EXPECT_THROW(Bed({}), std::invalid_argument);
  EXPECT_NEAR(Bed({{1, 1}}).height({4, 5}), 5.0, 1e-12);
  EXPECT_NEAR(Bed({{0, 0}, {0, 10}}).height({3, 4}), 3.0, 1e-12);  // vertical: no x extent
}

}  // namespace
}  // namespace debrisbox
