// The hashed neighbour grid (src/common/neighbour_grid.h) against brute force, and the two analyses that
// use it (scattering, velocity roughness) on a 100 000-particle state.
#include "common/neighbour_grid.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

#include "analysis/scattering.h"
#include "analysis/velocity_roughness.h"
#include "unit/analysis/synthetic_states.h"

namespace debrisbox {
namespace {

using namespace analysis_fixtures;

// visit() promises a superset of the members inside the query square, each exactly once; early stop when
// f says so. Members on both sides of the origin (negative cell indices), queries with ranges from a
// fraction of a cell to several cells, and a member list that is a shuffled subset of the state.
TEST(NeighbourGrid, VisitsEveryMemberInTheSquareOnceAgainstBruteForce) {
  std::mt19937_64 rng(21);
  std::uniform_real_distribution<double> px(-30, 30), py(-12, 12), prange(0.05, 4.0);
  ParticleState s;
  for (int k = 0; k < 2000; ++k) add(s, px(rng), py(rng), 0.1);
  std::vector<int> members;
  for (int k = 0; k < 2000; ++k) {
    if (k % 3 != 0) members.push_back(k);  // every third particle is not a member
  }
  std::shuffle(members.begin(), members.end(), rng);
  const double cell = 0.7;
  const NeighbourGrid grid(s.x, s.y, members, cell);
  std::vector<int> member_flag(s.size(), 0);
  for (int m : members) member_flag[static_cast<std::size_t>(m)] = 1;
  for (int q = 0; q < 400; ++q) {
    const Vec2d p{px(rng), py(rng)};
    const double range = prange(rng);
    std::vector<int> seen(s.size(), 0);
    const bool stopped = grid.visit(p, range, [&](int j) {
      ++seen[static_cast<std::size_t>(j)];
      return false;
    });
    EXPECT_FALSE(stopped);
    for (std::size_t j = 0; j < s.size(); ++j) {
      ASSERT_LE(seen[j], 1) << "member " << j << " visited twice, query " << q;
      if (seen[j]) {
        ASSERT_TRUE(member_flag[j]) << "not a member: " << j;
      }
      // Superset of the square: every member with a cell overlapping it; at least every member in it.
      const bool inside = std::abs(s.x[j] - p.x) <= range && std::abs(s.y[j] - p.y) <= range;
      if (member_flag[j] && inside) {
        ASSERT_EQ(seen[j], 1) << "member " << j << " missed, query " << q;
      }
      // ...and nothing whose cell lies wholly outside the square.
      if (seen[j]) {
        ASSERT_LE(std::abs(s.x[j] - p.x), range + cell) << j;
        ASSERT_LE(std::abs(s.y[j] - p.y), range + cell) << j;
      }
    }
  }
}

TEST(NeighbourGrid, StopsAtTheFirstHitAndRefusesABadCell) {
  ParticleState s;
  for (int k = 0; k < 10; ++k) add(s, k * 1.0, 0.0, 0.1);
  const std::vector<int> members{0, 1, 2, 3, 4, 5, 6, 7, 8, 9};
  const NeighbourGrid grid(s.x, s.y, members, 1.0);
  int calls = 0;
  EXPECT_TRUE(grid.visit({4.5, 0.0}, 3.0, [&](int) { return ++calls == 1; }));
  EXPECT_EQ(calls, 1);
  EXPECT_FALSE(grid.visit({4.5, 50.0}, 3.0, [&](int) { return true; }));  // nothing near
  EXPECT_THROW(NeighbourGrid(s.x, s.y, members, 0.0), std::invalid_argument);
  EXPECT_THROW(NeighbourGrid(s.x, s.y, members, std::nan("")), std::invalid_argument);
}

TEST(AnalysisScale, HundredThousandParticles) {
  std::mt19937_64 rng(13);
  std::uniform_real_distribution<double> px(0, 200), py(0, 20), pr(0.05, 0.15), pv(-1, 1);
  ParticleState s;
  for (int k = 0; k < 100000; ++k) add(s, px(rng), py(rng), pr(rng), {2 + pv(rng), pv(rng)});
  for (int k = 0; k < 10; ++k) add(s, 1000 + 100 * k, 500, 0.1, {5, 5});  // thrown clear
  const Scattering sc = measure_scattering(s, plain());
  EXPECT_EQ(sc.mobile, 100010);
  EXPECT_GE(sc.isolated, 10);
  const VelocityRoughness vr = measure_velocity_roughness(s);
  EXPECT_LE(vr.count, 100000);  // the ten far ones have no neighbours
  EXPECT_GT(vr.count, 99900);   // ~25 per m^2: nearly every particle has two neighbours
  EXPECT_GT(vr.roughness, 0.0);
}

}  // namespace
}  // namespace debrisbox
