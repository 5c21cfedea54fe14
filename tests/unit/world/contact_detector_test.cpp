// The Box2D seam (src/world/contact_detector.h) against brute force.
//
// Random disks of four sizes (some fixed, a few dead from the start) move among wall elements for
// hundreds of updates, with random displacements: mostly small steps, some larger than Box2D's fat-box
// margin (0.1 m), some jumps of metres and teleports across the box, with velocities that point anywhere
// (the fat boxes are stretched along the velocity, which therefore must not be trusted to predict the
// motion). After insert_particles and after every update the test computes in double, over every pair,
// what the lists must hold and checks:
//  - every pair of disks within touching distance plus `reach` is a candidate, and every disk within
//    its radius plus `reach` of a wall element has that element as a candidate (a missed candidate is a
//    contact the simulation never feels: disks passing through each other or through a wall);
//  - both lists are strictly sorted by pair_less / wall_less, so without duplicates, pairs have i < j,
//    and no slot names a dead particle (the canonical order is what makes resumed runs bit-identical; a
//    duplicate would apply a contact twice);
//  - a pair of two fixed disks, or a fixed disk and a wall, is never a candidate;
//  - each new slot went through its init callback exactly once (its coefficients), starting from an
//    empty ContactState, and a slot that stays a candidate keeps what it carried (its history), so a
//    touching contact is never silently re-created with zero shear;
//  - no candidate lingers far beyond its fat boxes (stale pairs would pile up and slow every step);
//  - remove_particle drops every slot naming that particle at once.
// It runs at the origin and 10 km away (float boxes there are coarse: ~1 mm), with and without a reach.
#include "world/contact_detector.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <set>
#include <vector>

#include "model/wall_segments.h"

namespace debrisbox {
namespace {

constexpr double kBox = 14.0;  // disks live in [0, kBox]^2 around the origin of the run
constexpr double kDt = 1e-3;
constexpr double kVmax = 3.0;  // velocity components, m/s
// Box2D's fattening is 0.1 m plus up to 4 x the lookahead (here 8 dt v <= 0.024 m) per proxy; 1.5 m is
// a loose bound on how far beyond touching (plus reach, on both disks) a live candidate can be.
constexpr double kStaleBound = 1.5;

double segment_distance(const WallSegment& s, double px, double py) {
  const double rx = px - s.ax, ry = py - s.ay;
  const double t = std::clamp(rx * s.ux + ry * s.uy, 0.0, s.length);
  return std::hypot(rx - t * s.ux, ry - t * s.uy);
}

// Chebyshev distance from a point to a segment's bounding box.
double box_distance(const WallSegment& s, double px, double py) {
  const double x0 = std::min(s.ax, s.bx()), x1 = std::max(s.ax, s.bx());
  const double y0 = std::min(s.ay, s.by()), y1 = std::max(s.ay, s.by());
  return std::max({x0 - px, px - x1, y0 - py, py - y1, 0.0});
}

std::vector<WallSegment> walls(Vec2d o) {
  const auto at = [o](double x, double y) { return Vec2d{o.x + x, o.y + y}; };
  std::vector<Wall> ws(4);
  ws[0].points = {at(0, 3), at(3.5, 6), at(7, 2.5), at(10.5, 7), at(14, 4)};  // zig-zag across the box
  ws[0].element_length = 1.0;
  ws[1].points = {at(4, 9), at(9, 9.5), at(6, 13)};  // a closed triangle
  ws[1].closed = true;
  ws[1].element_length = 0.7;
  ws[2].points = {at(12, -1), at(12, 15)};  // a vertical line
  ws[2].element_length = 2.0;
  ws[3].points = {at(1, 11), at(2.5, 11)};  // one short element
  ws[3].element_length = 5.0;
  for (std::size_t k = 0; k < ws.size(); ++k) ws[k].name = "w" + std::to_string(k);
  return build_wall_segments(ws);
}

struct Counts {
  std::int64_t pair_calls = 0, wall_calls = 0;
  double serial = 0.0;  // tags handed out by the init callbacks, in contact.eta_n
  std::int64_t required_pairs = 0, required_walls = 0;
};

void run_brute_force(double reach, Vec2d origin, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0), vel(-kVmax, kVmax);
  const std::vector<WallSegment> segs = walls(origin);

  ParticleState s;
  const int n = 200;
  s.resize(n);
  for (int i = 0; i < n; ++i) {
    const double u = unit(rng);
    s.radius[i] = u < 0.5 ? 0.05 : u < 0.75 ? 0.15 : u < 0.9 ? 0.4 : 1.2;
    s.x[i] = origin.x + kBox * unit(rng);
    s.y[i] = origin.y + kBox * unit(rng);
    s.vx[i] = vel(rng);
    s.vy[i] = vel(rng);
    s.fixed[i] = unit(rng) < 0.12 ? 1 : 0;
    s.set_mass_properties(static_cast<std::size_t>(i), 2500.0);
  }
  s.alive[7] = 0;  // dead before the detector ever sees them
  s.alive[n - 1] = 0;

  Counts c;
  double issued_before = 0.0;  // serial at the start of the current update
  ContactDetector det(
      segs, reach,
      [&](PairSlot& p) {
        ++c.pair_calls;
        EXPECT_EQ(p.contact.eta_n, 0.0) << "a new pair slot must start empty";
        EXPECT_EQ(p.contact.shear, 0.0);
        p.contact.eta_n = ++c.serial;
      },
      [&](WallSlot& w) {
        ++c.wall_calls;
        EXPECT_EQ(w.contact.eta_n, 0.0) << "a new wall slot must start empty";
        EXPECT_EQ(w.contact.shear, 0.0);
        w.contact.eta_n = ++c.serial;
      });

  std::vector<PairSlot> prev_pairs;
  std::vector<WallSlot> prev_walls;
  std::vector<std::uint8_t> is_pair(static_cast<std::size_t>(n) * n);

  // Checks the lists after insert_particles (update = -1) or update number `u`.
  const auto check = [&](int u, std::int64_t pair_calls, std::int64_t wall_calls) {
    SCOPED_TRACE("update " + std::to_string(u));
    const auto& pairs = det.pairs();
    const auto& wps = det.wall_pairs();
    std::set<double> tags;
    std::fill(is_pair.begin(), is_pair.end(), 0);
    std::int64_t new_pairs = 0, new_walls = 0;
    for (std::size_t k = 0; k < pairs.size(); ++k) {
      const PairSlot& p = pairs[k];
      ASSERT_LT(p.i, p.j);
      ASSERT_GE(p.i, 0);
      ASSERT_LT(p.j, n);
      if (k > 0) {
        ASSERT_TRUE(pair_less(pairs[k - 1], p)) << "unsorted or duplicate at " << k << ": (" << p.i << ", " << p.j << ")";
      }
      const auto i = static_cast<std::size_t>(p.i), j = static_cast<std::size_t>(p.j);
      ASSERT_TRUE(s.alive[i] && s.alive[j]) << "slot names a dead particle: (" << p.i << ", " << p.j << ")";
      ASSERT_FALSE(s.fixed[i] && s.fixed[j]) << "fixed-fixed pair (" << p.i << ", " << p.j << ")";
      const double gap = std::max(std::abs(s.x[j] - s.x[i]), std::abs(s.y[j] - s.y[i])) - s.radius[i] - s.radius[j] - 2 * reach;
      ASSERT_LT(gap, kStaleBound) << "stale candidate (" << p.i << ", " << p.j << ")";
      is_pair[i * n + j] = 1;
      ASSERT_TRUE(tags.insert(p.contact.eta_n).second) << "two slots share one init";
      const auto it = std::lower_bound(prev_pairs.begin(), prev_pairs.end(), p, pair_less);
      if (it != prev_pairs.end() && it->i == p.i && it->j == p.j) {
        ASSERT_EQ(p.contact.eta_n, it->contact.eta_n) << "slot re-created: (" << p.i << ", " << p.j << ")";
        ASSERT_EQ(p.contact.shear, it->contact.shear) << "history lost: (" << p.i << ", " << p.j << ")";
      } else {
        ++new_pairs;
        ASSERT_GT(p.contact.eta_n, issued_before) << "new slot not initialised: (" << p.i << ", " << p.j << ")";
      }
    }
    for (std::size_t k = 0; k < wps.size(); ++k) {
      const WallSlot& w = wps[k];
      ASSERT_GE(w.i, 0);
      ASSERT_LT(w.i, n);
      ASSERT_GE(w.seg, 0);
      ASSERT_LT(w.seg, static_cast<int>(segs.size()));
      if (k > 0) {
        ASSERT_TRUE(wall_less(wps[k - 1], w)) << "unsorted or duplicate at " << k << ": (" << w.i << ", " << w.seg << ")";
      }
      const auto i = static_cast<std::size_t>(w.i);
      ASSERT_TRUE(s.alive[i]) << "wall slot names a dead particle " << w.i;
      ASSERT_FALSE(s.fixed[i]) << "fixed disk " << w.i << " against a wall";
      const double gap = box_distance(segs[static_cast<std::size_t>(w.seg)], s.x[i], s.y[i]) - s.radius[i] - reach;
      ASSERT_LT(gap, kStaleBound) << "stale wall candidate (" << w.i << ", " << w.seg << ")";
      ASSERT_TRUE(tags.insert(w.contact.eta_n).second) << "two slots share one init";
      const auto it = std::lower_bound(prev_walls.begin(), prev_walls.end(), w, wall_less);
      if (it != prev_walls.end() && it->i == w.i && it->seg == w.seg) {
        ASSERT_EQ(w.contact.eta_n, it->contact.eta_n) << "wall slot re-created: (" << w.i << ", " << w.seg << ")";
        ASSERT_EQ(w.contact.shear, it->contact.shear) << "wall history lost: (" << w.i << ", " << w.seg << ")";
      } else {
        ++new_walls;
        ASSERT_GT(w.contact.eta_n, issued_before) << "new wall slot not initialised";
      }
    }
    // Exactly one init per new slot, none for anything else.
    ASSERT_EQ(pair_calls, new_pairs);
    ASSERT_EQ(wall_calls, new_walls);
    // What must be there: every pair and disk-element within touching distance plus reach.
    for (int i = 0; i < n; ++i) {
      const auto ui = static_cast<std::size_t>(i);
      if (!s.alive[ui]) continue;
      for (int j = i + 1; j < n; ++j) {
        const auto uj = static_cast<std::size_t>(j);
        if (!s.alive[uj] || (s.fixed[ui] && s.fixed[uj])) continue;
        const double d = std::hypot(s.x[uj] - s.x[ui], s.y[uj] - s.y[ui]);
        if (d <= s.radius[ui] + s.radius[uj] + reach) {
          ++c.required_pairs;
          ASSERT_TRUE(is_pair[ui * n + uj]) << "missed pair (" << i << ", " << j << "), gap "
                                            << d - s.radius[ui] - s.radius[uj];
        }
      }
      if (s.fixed[ui]) continue;
      for (std::size_t k = 0; k < segs.size(); ++k) {
        if (segment_distance(segs[k], s.x[ui], s.y[ui]) > s.radius[ui] + reach) continue;
        ++c.required_walls;
        WallSlot key;
        key.i = i;
        key.seg = static_cast<std::int32_t>(k);
        ASSERT_TRUE(std::binary_search(wps.begin(), wps.end(), key, wall_less))
            << "missed wall contact (" << i << ", " << k << ")";
      }
    }
  };

  // What the simulation does between updates: write a history into every slot.
  const auto write_histories = [&](int u) {
    for (PairSlot& p : det.pairs()) p.contact.shear = 1e-6 * (u + 1) + 1e-9 * p.contact.eta_n;
    for (WallSlot& w : det.wall_pairs()) w.contact.shear = -1e-6 * (u + 1) - 1e-9 * w.contact.eta_n;
  };

  det.insert_particles(s);
  check(-1, c.pair_calls, c.wall_calls);
  if (::testing::Test::HasFatalFailure()) return;

  const int updates = 600;
  for (int u = 0; u < updates; ++u) {
    write_histories(u);
    // Every 25 updates a particle leaves (a fixed one now and then): its slots must go at once.
    if (u % 25 == 12) {
      int victim = -1;
      while (victim < 0) {
        const int k = static_cast<int>(unit(rng) * n);
        if (s.alive[static_cast<std::size_t>(k)]) victim = k;
      }
      const auto uv = static_cast<std::size_t>(victim);
      s.alive[uv] = 0;
      s.vx[uv] = s.vy[uv] = 0.0;
      det.remove_particle(victim);
      for (const PairSlot& p : det.pairs()) {
        ASSERT_TRUE(p.i != victim && p.j != victim) << "removed particle " << victim << " still in a pair";
      }
      for (const WallSlot& w : det.wall_pairs()) {
        ASSERT_NE(w.i, victim) << "removed particle " << victim << " still against a wall";
      }
      ASSERT_TRUE(std::is_sorted(det.pairs().begin(), det.pairs().end(), pair_less));
      ASSERT_TRUE(std::is_sorted(det.wall_pairs().begin(), det.wall_pairs().end(), wall_less));
    }
    prev_pairs = det.pairs();
    prev_walls = det.wall_pairs();
    // Move the mobile disks.
    for (int i = 0; i < n; ++i) {
      const auto ui = static_cast<std::size_t>(i);
      if (!s.mobile(ui)) continue;
      const double kind = unit(rng);
      double dx, dy;
      if (kind < 0.80) {  // a step well inside the fat margin
        dx = 0.02 * (2 * unit(rng) - 1);
        dy = 0.02 * (2 * unit(rng) - 1);
      } else if (kind < 0.92) {  // beyond the 0.1 m margin
        dx = (0.05 + 0.25 * unit(rng)) * (unit(rng) < 0.5 ? -1 : 1);
        dy = (0.05 + 0.25 * unit(rng)) * (unit(rng) < 0.5 ? -1 : 1);
      } else if (kind < 0.97) {  // a jump of metres
        dx = 5 * (2 * unit(rng) - 1);
        dy = 5 * (2 * unit(rng) - 1);
      } else {  // anywhere
        dx = origin.x + kBox * unit(rng) - s.x[ui];
        dy = origin.y + kBox * unit(rng) - s.y[ui];
      }
      // Stay in the box (reflect), so that the density stays high.
      double x = s.x[ui] + dx - origin.x, y = s.y[ui] + dy - origin.y;
      x = x < 0 ? -x : x > kBox ? 2 * kBox - x : x;
      y = y < 0 ? -y : y > kBox ? 2 * kBox - y : y;
      s.x[ui] = origin.x + std::clamp(x, 0.0, kBox);
      s.y[ui] = origin.y + std::clamp(y, 0.0, kBox);
      if (unit(rng) < 0.3) {  // velocities unrelated to the motion
        s.vx[ui] = vel(rng);
        s.vy[ui] = vel(rng);
      }
    }
    issued_before = c.serial;
    const std::int64_t p0 = c.pair_calls, w0 = c.wall_calls;
    det.update(s, kDt);
    check(u, c.pair_calls - p0, c.wall_calls - w0);
    if (::testing::Test::HasFatalFailure()) return;
  }
  // The run was dense enough to mean something: many contacts were required, of both kinds.
  EXPECT_GT(c.required_pairs, 20000);
  EXPECT_GT(c.required_walls, 2000);
}

TEST(ContactDetector, MatchesBruteForceAtTheOrigin) { run_brute_force(0.0, {0.0, 0.0}, 1); }

TEST(ContactDetector, MatchesBruteForceWithAReach) { run_brute_force(0.25, {0.0, 0.0}, 2); }

TEST(ContactDetector, MatchesBruteForceTenKilometresAway) { run_brute_force(0.0, {1e4, -5e3}, 3); }

TEST(ContactDetector, MatchesBruteForceTenKilometresAwayWithAReach) { run_brute_force(0.1, {-7e3, 1e4}, 4); }

// A disk exactly touching another, and one exactly touching a wall, are candidates (the micron slack of
// the tight boxes); a fixed pair that overlaps is not; nothing moving changes nothing.
TEST(ContactDetector, ExactContactIsACandidateAndFixedPairsAreNot) {
  std::vector<Wall> ws(1);
  ws[0].name = "floor";
  ws[0].points = {{-5, 0}, {5, 0}};
  ws[0].element_length = 10.0;  // one element
  const auto segs = build_wall_segments(ws);
  ParticleState s;
  s.resize(5);
  const double xs[] = {0.0, 1.0, 3.0, 3.5, -3.0}, ys[] = {2.0, 2.0, 2.0, 2.0, 0.5};
  const double rs[] = {0.5, 0.5, 0.4, 0.4, 0.5};
  for (std::size_t i = 0; i < 5; ++i) {
    s.x[i] = xs[i];
    s.y[i] = ys[i];
    s.radius[i] = rs[i];
    s.fixed[i] = (i == 2 || i == 3) ? 1 : 0;  // 2 and 3 overlap by 0.3 m, both fixed
    s.set_mass_properties(i, 2500.0);
  }
  int pair_inits = 0, wall_inits = 0;
  ContactDetector det(segs, 0.0, [&](PairSlot&) { ++pair_inits; }, [&](WallSlot&) { ++wall_inits; });
  det.insert_particles(s);
  // 0 and 1 touch exactly (1.0 = 0.5 + 0.5); 4 touches the floor exactly (0.5 above it).
  ASSERT_EQ(det.pairs().size(), 1u);
  EXPECT_EQ(det.pairs()[0].i, 0);
  EXPECT_EQ(det.pairs()[0].j, 1);
  ASSERT_EQ(det.wall_pairs().size(), 1u);
  EXPECT_EQ(det.wall_pairs()[0].i, 4);
  EXPECT_EQ(det.wall_pairs()[0].seg, 0);
  EXPECT_EQ(pair_inits, 1);
  EXPECT_EQ(wall_inits, 1);
  // Nothing moves: an update changes nothing and initialises nothing.
  det.update(s, kDt);
  EXPECT_EQ(det.pairs().size(), 1u);
  EXPECT_EQ(det.wall_pairs().size(), 1u);
  EXPECT_EQ(pair_inits, 1);
  EXPECT_EQ(wall_inits, 1);
  EXPECT_EQ(det.proxy_moves(), 0);
  // Disk 1 leaves for good: the pair goes once its box has left the other's.
  s.x[1] = 4.0;
  s.y[1] = -4.0;
  det.update(s, kDt);
  EXPECT_TRUE(det.pairs().empty());
  EXPECT_EQ(det.proxy_moves(), 1);
  // Removing 4 drops its wall slot.
  s.alive[4] = 0;
  det.remove_particle(4);
  EXPECT_TRUE(det.wall_pairs().empty());
  det.remove_particle(4);  // twice is harmless
  det.update(s, kDt);
  EXPECT_TRUE(det.wall_pairs().empty());
}

}  // namespace
}  // namespace debrisbox
