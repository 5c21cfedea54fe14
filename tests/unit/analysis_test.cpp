// Flow analysis measures (src/analysis/) on synthetic states whose answers are known by
// construction, plus brute-force cross-checks of the two accelerated searches (bed buckets,
// neighbour grid).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "analysis/bed_geometry.h"
#include "analysis/deposit.h"
#include "analysis/head_sample.h"
#include "analysis/scattering.h"
#include "analysis/segregation.h"
#include "analysis/velocity_profile.h"
#include "analysis/velocity_roughness.h"

namespace debrisbox {
namespace {

constexpr double kPi = 3.14159265358979323846;

int add(ParticleState& s, double x, double y, double r, Vec2d v = {}, bool fixed = false) {
  const std::size_t i = s.size();
  s.resize(i + 1);
  s.x[i] = x;
  s.y[i] = y;
  s.radius[i] = r;
  s.vx[i] = v.x;
  s.vy[i] = v.y;
  s.fixed[i] = fixed ? 1 : 0;
  s.set_mass_properties(i, 2500.0);
  return static_cast<int>(i);
}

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

// A 30-degree slope running down to the right: d along it, n its upward normal.
const Vec2d kSlopeD{std::cos(kPi / 6), -std::sin(kPi / 6)};
const Vec2d kSlopeN{std::sin(kPi / 6), std::cos(kPi / 6)};

Vec2d on_slope(double s, double z) {
  return {s * kSlopeD.x + z * kSlopeN.x, s * kSlopeD.y + z * kSlopeN.y};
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

// Ten rows of ten touching disks, r = h / 20, filling [0, h] exactly: row k's centre is the
// middle of layer k, so a velocity u(z) set per row is exactly the layer mean.
ParticleState section(double h, double (*profile)(double zeta), double u_s) {
  ParticleState s;
  const double r = h / 20;
  std::mt19937_64 rng(3);
  std::normal_distribution<double> cross(0.0, 0.7);
  for (int row = 0; row < 10; ++row) {
    const double z = (row + 0.5) * 2 * r;
    for (int col = 0; col < 10; ++col) {
      const double sd = -1.0 + (col + 0.5) * 0.2;
      const double u = u_s * profile(z / h), w = cross(rng);  // w: normal to the flow, ignored
      add(s, on_slope(sd, z).x, on_slope(sd, z).y, r,
          {u * kSlopeD.x + w * kSlopeN.x, u * kSlopeD.y + w * kSlopeN.y});
    }
  }
  add(s, on_slope(0.0, 0.5).x, on_slope(0.0, 0.5).y, r, {50, 50}, true);  // fixed: ignored
  add(s, on_slope(5.0, 0.5).x, on_slope(5.0, 0.5).y, r, {50, 50});        // outside the section
  return s;
}

Bed slope_bed() { return Bed({on_slope(-50, 0), on_slope(50, 0)}); }

TEST(VelocityProfile, TakahashiProfileIsFittedExactly) {
  const ParticleState s = section(2.0, takahashi_shape, 3.0);
  const VelocityProfile p = velocity_profile(s, slope_bed(), kSlopeD, 0.0, 1.0, 10);
  EXPECT_EQ(p.count, 100);
  EXPECT_NEAR(p.depth, 2.0, 1e-9);
  ASSERT_EQ(p.layers.size(), 10u);
  for (int k = 0; k < 10; ++k) {
    EXPECT_EQ(p.layers[k].count, 10) << k;
    EXPECT_NEAR(p.layers[k].z_mid, 0.1 + 0.2 * k, 1e-9);
    EXPECT_NEAR(p.layers[k].u_mean, 3.0 * takahashi_shape(0.05 + 0.1 * k), 1e-9);
  }
  EXPECT_NEAR(p.surface_velocity, 3.0, 1e-9);
  EXPECT_LT(p.takahashi_residual, 1e-9);
  EXPECT_NEAR(p.mean_to_surface, 0.6, 5e-3);  // midpoint rule over 10 layers
  EXPECT_NEAR(p.mean_velocity / 3.0, p.mean_to_surface, 1e-12);
  EXPECT_NEAR(p.solid_fraction, kPi / 4, 1e-9);  // square packing of touching disks
}

TEST(VelocityProfile, LinearAndPlugProfilesLeaveResiduals) {
  const Bed bed = slope_bed();
  const VelocityProfile linear = velocity_profile(
      section(2.0, [](double z) { return z; }, 2.0), bed, kSlopeD, 0.0, 1.0, 10);
  // Reference values from the normal equation evaluated independently over the 10 layer middles.
  EXPECT_NEAR(linear.surface_velocity, 2.0 * 0.856295, 1e-5);
  EXPECT_NEAR(linear.takahashi_residual, 0.059752, 1e-5);
  EXPECT_NEAR(linear.mean_velocity, 1.0, 1e-9);
  const VelocityProfile plug = velocity_profile(
      section(2.0, [](double) { return 1.0; }, 2.0), bed, kSlopeD, 0.0, 1.0, 10);
  EXPECT_NEAR(plug.takahashi_residual, 0.333574, 1e-5);
  EXPECT_NEAR(plug.surface_velocity, 2.0 * 1.334915, 1e-5);  // f < 1 below: the fit overshoots
}

TEST(VelocityProfile, EmptySectionIsAllZeroAndCentroid) {
  const ParticleState s = section(2.0, takahashi_shape, 3.0);
  const VelocityProfile p = velocity_profile(s, slope_bed(), kSlopeD, 30.0, 1.0, 5);
  EXPECT_EQ(p.count, 0);
  EXPECT_EQ(p.depth, 0.0);
  EXPECT_EQ(p.surface_velocity, 0.0);
  EXPECT_EQ(p.takahashi_residual, 0.0);
  EXPECT_EQ(p.layers.size(), 5u);
  EXPECT_THROW(velocity_profile(s, slope_bed(), kSlopeD, 0.0, 1.0, 0), std::invalid_argument);
  // 100 section particles centred on s = 0 and one at s = 5; the fixed one does not count.
  EXPECT_NEAR(flow_centroid_s(s, kSlopeD), 5.0 / 101, 1e-9);
  const std::vector<int> first_row{0, 1, 2, 3, 4, 5, 6, 7, 8, 9};
  EXPECT_NEAR(flow_centroid_s(s, kSlopeD, &first_row), 0.0, 1e-9);
  const std::vector<int> none;
  EXPECT_TRUE(std::isnan(flow_centroid_s(s, kSlopeD, &none)));
  EXPECT_EQ(section_members(s, kSlopeD, 5.0, 0.5), std::vector<int>{101});
}

TEST(HeadSample, NinetyOnThePlainGiveSixtyFromTheFront) {
  ParticleState s;
  for (int k = 0; k < 30; ++k) add(s, -1.0 - k, 0.5, 0.4, {1, 0});   // still on the slope
  for (int k = 1; k <= 90; ++k) add(s, k, 0.5, 0.4, {k <= 30 ? 1.0 : 2.0, 0});
  add(s, 200, 0.5, 0.4, {}, true);                                    // fixed: not counted
  const int gone = add(s, 300, 0.5, 0.4);
  s.alive[gone] = 0;                                                  // removed: not counted
  const std::vector<int> head = head_sample(s, {1, 0}, 0.0);
  ASSERT_EQ(head.size(), 60u);
  EXPECT_EQ(head.front(), 30 + 89);  // x = 90, the front
  EXPECT_EQ(head.back(), 30 + 30);   // x = 31
  EXPECT_TRUE(std::is_sorted(head.begin(), head.end(), std::greater<int>()));
  EXPECT_NEAR(mean_flow_velocity(s, {1, 0}, head), 2.0, 1e-12);
  EXPECT_NEAR(mean_flow_velocity(s, {1, 0}), (30 + 30 + 60 * 2.0) / 120, 1e-12);
  EXPECT_EQ(mean_flow_velocity(s, {1, 0}, std::vector<int>{}), 0.0);
  EXPECT_EQ(head_sample(s, {1, 0}, 89.5).size(), 1u);  // one on the plain is still the head
  EXPECT_EQ(head_sample(s, {1, 0}, 88.5).size(), 1u);  // floor(4/3)
  EXPECT_EQ(head_sample(s, {1, 0}, 87.5).size(), 2u);
  EXPECT_TRUE(head_sample(s, {1, 0}, 1000).empty());
}

// 20 x 5 touching disks of radius 0.5 on the bed y = 0, occupying [0, 20] x [0, 5].
ParticleState block() {
  ParticleState s;
  for (int j = 0; j < 5; ++j) {
    for (int i = 0; i < 20; ++i) add(s, 0.5 + i, 0.5 + j, 0.5, {0.1, 0});
  }
  return s;
}

Bed plain() { return Bed({{-1000, 0}, {1000, 0}}); }

TEST(Deposit, RectangularBlockIgnoringScatteredGrains) {
  ParticleState s = block();
  add(s, 60, 30, 0.5);        // thrown far ahead: isolated, not part of the deposit
  add(s, -5, -0.5, 0.5, {}, true);  // a fixed bed disk
  const Deposit dep = measure_deposit(s, plain(), {1, 0});
  EXPECT_EQ(dep.count, 100);
  EXPECT_NEAR(dep.s_min, 0.0, 1e-12);
  EXPECT_NEAR(dep.s_max, 20.0, 1e-12);
  EXPECT_NEAR(dep.length, 20.0, 1e-12);
  EXPECT_NEAR(dep.max_thickness, 5.0, 1e-12);
  const Deposit all = measure_deposit(s, plain(), {1, 0}, std::vector<std::uint8_t>(s.size(), 0));
  EXPECT_EQ(all.count, 101);
  EXPECT_NEAR(all.length, 60.5, 1e-12);
  EXPECT_EQ(measure_deposit(ParticleState{}, plain(), {1, 0}).count, 0);
}

TEST(Scattering, IsolatedParticlesAndMaxHeight) {
  ParticleState s = block();
  const int a = add(s, 100, 50, 0.5), b = add(s, 200, 30, 0.5), c = add(s, -50, 40, 0.5);
  add(s, 300, 1.4, 0.5);                 // alone but near the bed: gap 0.9 <= diameter
  add(s, 400, 20, 0.5, {}, true);        // a fixed disk ...
  add(s, 401.9, 20, 0.5);                // ... keeps this one attached (gap 0.9)
  add(s, 500, 25, 0.5);                  // a pair 0.9 apart: attached to each other
  add(s, 501.9, 25, 0.5);
  const int d = add(s, 600, 25, 0.5);    // 1.1 from its neighbour: isolated
  add(s, 602.1, 25, 0.5, {}, true);
  const int e = add(s, 700, 25, 0.2);    // small grain 0.5 from a boulder: isolated (0.5 > 0.4)
  add(s, 701.7, 25, 1.0);                // the boulder itself is not (0.5 < 2.0)
  const int gone = add(s, 201, 30, 0.5); // removed: does not attach b
  s.alive[gone] = 0;
  const Scattering sc = measure_scattering(s, plain());
  EXPECT_EQ(sc.isolated, 5);
  EXPECT_EQ(sc.mobile, 110);
  EXPECT_NEAR(sc.isolated_fraction, 5.0 / 110, 1e-12);
  EXPECT_NEAR(sc.max_height, 49.5, 1e-12);
  const std::vector<std::uint8_t> mask = isolated_mask(s, plain());
  std::vector<int> ids;
  for (std::size_t i = 0; i < mask.size(); ++i) {
    if (mask[i]) ids.push_back(static_cast<int>(i));
  }
  EXPECT_EQ(ids, (std::vector<int>{a, b, c, d, e}));
}

TEST(Scattering, GridAgreesWithBruteForce) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> px(0, 60), py(0, 20), pr(0.05, 0.6);
  ParticleState s;
  for (int k = 0; k < 1500; ++k) add(s, px(rng), py(rng), pr(rng), {}, k % 10 == 0);
  const std::vector<std::uint8_t> mask = isolated_mask(s, plain());
  int isolated = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    bool expect = s.mobile(i) && s.y[i] - s.radius[i] > 2 * s.radius[i];
    for (std::size_t j = 0; expect && j < s.size(); ++j) {
      const double gap = std::hypot(s.x[i] - s.x[j], s.y[i] - s.y[j]) - s.radius[i] - s.radius[j];
      if (j != i && gap <= 2 * s.radius[i]) expect = false;
    }
    ASSERT_EQ(mask[i] != 0, expect) << i;
    isolated += expect;
  }
  EXPECT_GT(isolated, 10);  // the sparse cloud makes the check meaningful
  EXPECT_LT(isolated, 1350);
}

ParticleState lattice(int n, Vec2d v) {
  ParticleState s;
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) add(s, i * 0.2, j * 0.2, 0.1, v);
  }
  return s;
}

TEST(VelocityRoughness, ZeroForRigidTranslationPositiveForNoise) {
  const VelocityRoughness rigid = measure_velocity_roughness(lattice(30, {2.0, -1.0}));
  EXPECT_EQ(rigid.count, 900);
  EXPECT_NEAR(rigid.roughness, 0.0, 1e-12);
  EXPECT_NEAR(rigid.mean_speed, std::sqrt(5.0), 1e-12);

  ParticleState noisy = lattice(30, {});
  std::mt19937_64 rng(5);
  std::normal_distribution<double> noise(0.0, 0.5);
  for (std::size_t i = 0; i < noisy.size(); ++i) {
    noisy.vx[i] = 2.0 + noise(rng);
    noisy.vy[i] = noise(rng);
  }
  const double rough = velocity_roughness(noisy);
  EXPECT_GT(rough, 0.25);
  EXPECT_LT(rough, 0.5);  // ~ 0.5 sqrt(2 (1 + 1/N)) / 2.06 for N ~ 28 neighbours
  for (std::size_t i = 0; i < noisy.size(); ++i) {
    noisy.vx[i] *= 3.0;
    noisy.vy[i] *= 3.0;
  }
  EXPECT_NEAR(velocity_roughness(noisy), rough, 1e-12);  // scale-free
  EXPECT_EQ(velocity_roughness(ParticleState{}), 0.0);
  EXPECT_THROW(velocity_roughness(noisy, 0.0), std::invalid_argument);
}

TEST(Segregation, ReversedOrderPassesAndRadiusClasses) {
  ParticleState initial, final;
  for (int i = 0; i < 10; ++i) {
    add(initial, i, 0, 0.105 + 0.01 * i);
    add(final, 9 - i, 0, 0.105 + 0.01 * i);
  }
  const std::vector<int> r0 = head_ranks(initial, {1, 0});
  const std::vector<int> r1 = head_ranks(final, {1, 0});
  const std::vector<int> moved = passes(initial, final, {1, 0});
  for (int i = 0; i < 10; ++i) {
    EXPECT_EQ(r0[i], 10 - i);
    EXPECT_EQ(r1[i], i + 1);
    // Count overtakes pair by pair, as the paper defines passes.
    int overtakes = 0;
    for (int j = 0; j < 10; ++j) {
      const bool ahead0 = r0[j] < r0[i], ahead1 = r1[j] < r1[i];
      overtakes += (ahead0 && !ahead1) - (!ahead0 && ahead1 && j != i);
    }
    EXPECT_EQ(moved[i], overtakes);
    EXPECT_EQ(moved[i], 9 - 2 * i);
  }
  const std::vector<RadiusClassPasses> classes = passes_by_radius(initial, final, {1, 0}, 0.05);
  ASSERT_EQ(classes.size(), 2u);
  EXPECT_NEAR(classes[0].r_lo, 0.10, 1e-12);
  EXPECT_NEAR(classes[0].r_hi, 0.15, 1e-12);
  EXPECT_EQ(classes[0].count, 5);
  EXPECT_NEAR(classes[0].mean_passes, 5.0, 1e-12);   // 9 7 5 3 1: small ones went to the head
  EXPECT_NEAR(classes[1].mean_passes, -5.0, 1e-12);
  EXPECT_THROW(passes_by_radius(initial, final, {1, 0}, 0.0), std::invalid_argument);

  // A particle lost on the way drops out of both rankings, ties go to the lower id.
  final.alive[0] = 0;
  final.x[1] = final.x[2];
  const std::vector<int> lost = passes(initial, final, {1, 0});
  EXPECT_EQ(lost[0], 0);
  EXPECT_EQ(head_ranks(final, {1, 0})[1], 1);
  EXPECT_EQ(head_ranks(final, {1, 0})[2], 2);
  EXPECT_EQ(lost[1], (9 - 1) - 0);
}

TEST(Segregation, HeadRadiiRegression) {
  ParticleState s;
  // Rank k (x = 200 - k) has radius 0.3 - 0.001 k: exactly linear, larger nearer the head.
  for (int k = 150; k >= 1; --k) add(s, 200 - k, 0, 0.3 - 0.001 * k);
  add(s, 500, 0, 5.0, {}, true);  // fixed: no rank
  const HeadRadii h = head_radii(s, {1, 0});
  ASSERT_EQ(h.rank.size(), 100u);
  EXPECT_EQ(h.rank.front(), 1);
  EXPECT_EQ(h.rank.back(), 100);
  EXPECT_NEAR(h.radius.front(), 0.299, 1e-12);
  EXPECT_NEAR(h.slope, -0.001, 1e-12);
  EXPECT_NEAR(h.intercept, 0.3, 1e-12);
  EXPECT_NEAR(h.mean_radius, 0.3 - 0.001 * 50.5, 1e-12);

  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> jitter(-0.02, 0.02);
  for (std::size_t i = 0; i < s.size(); ++i) s.radius[i] += jitter(rng);
  EXPECT_LT(head_radii(s, {1, 0}, 100).slope, 0.0);
  EXPECT_EQ(head_radii(s, {1, 0}, 1).slope, 0.0);
  EXPECT_THROW(head_radii(s, {1, 0}, 0), std::invalid_argument);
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
