// The dense core of a flow section (src/analysis/dense_core.h) on blocks of touching disks, whose slices of
// one diameter each hold exactly one row's area: a square packing's fraction pi/4 per slice.
#include "analysis/dense_core.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "synthetic_states.h"

namespace debrisbox {
namespace {

using namespace analysis_fixtures;

constexpr Vec2d kAlongX{1.0, 0.0};
constexpr double kThreshold = 0.25;  // the scene default of analysis.wall_dense_fraction

// Row j (centre at y = 0.5 + j) of disks of radius 0.5 across x in [0, 20], every `every`-th place
// filled, moving at u along x.
void add_row(ParticleState& s, int j, int every, double u) {
  for (int i = 0; i < 20; i += every) add(s, 0.5 + i, 0.5 + j, 0.5, {u, 0.0});
}

TEST(DiskAreaBetween, CircularSegmentsAddUp) {
  const double r = 0.4;
  EXPECT_NEAR(disk_area_between(1.0, r, 0.0, 2.0), kPi * r * r, 1e-15);      // all of it
  EXPECT_NEAR(disk_area_between(1.0, r, 0.0, 1.0), 0.5 * kPi * r * r, 1e-15);  // the lower half
  EXPECT_EQ(disk_area_between(1.0, r, 2.0, 3.0), 0.0);                       // none of it
  // The band |v| <= r/2 through the centre: r^2 (2 asin(1/2)) + 2 (r/2)(r sqrt(3)/2) = r^2 (pi/3 + sqrt(3)/2).
  EXPECT_NEAR(disk_area_between(1.0, r, 1.0 - r / 2, 1.0 + r / 2), r * r * (kPi / 3 + std::sqrt(3.0) / 2), 1e-15);
}

TEST(DenseCore, ADenseBlockUnderFlyersHasTheBlocksDepth) {
  ParticleState s = block();  // 20 x 5 touching disks of radius 0.5 on y = 0: [0, 20] x [0, 5]
  for (std::size_t i = 0; i < s.size(); ++i) s.vx[i] = 4.0;
  // Grains thrown up to 9, 14 and 25 m, fast: they must set neither the depth nor the velocity.
  add(s, 5.0, 9.0, 0.5, {40.0, 0.0});
  add(s, 12.0, 14.0, 0.5, {40.0, 0.0});
  add(s, 17.0, 25.0, 0.5, {40.0, 0.0});
  const DenseCore core = measure_dense_core(s, plain(), kAlongX, 10.0, 10.0, kThreshold);
  EXPECT_EQ(core.section_count, 103);
  EXPECT_EQ(core.slice_thickness, 1.0);
  ASSERT_EQ(core.slice_fractions.size(), 26u);  // up to the highest top, 25.5 m
  for (int k = 0; k < 5; ++k) EXPECT_NEAR(core.slice_fractions[k], kPi / 4, 1e-12) << k;
  EXPECT_NEAR(core.depth, 5.0, 1e-12);
  EXPECT_NEAR(core.solid_fraction, kPi / 4, 1e-12);
  EXPECT_NEAR(core.velocity, 4.0, 1e-12);
  EXPECT_EQ(core.count, 100);
}

TEST(DenseCore, TheFirstDiluteSliceEndsTheCore) {
  // Three dense rows, two with every fourth place filled (fraction pi/16 = 0.196), one dense row on top.
  ParticleState s;
  for (int j = 0; j < 3; ++j) add_row(s, j, 1, 2.0);
  for (int j = 3; j < 5; ++j) add_row(s, j, 4, 6.0);
  add_row(s, 5, 1, 6.0);
  const DenseCore core = measure_dense_core(s, plain(), kAlongX, 10.0, 10.0, kThreshold);
  EXPECT_NEAR(core.slice_fractions[3], kPi / 16, 1e-12);
  EXPECT_NEAR(core.depth, 3.0, 1e-12);
  EXPECT_NEAR(core.velocity, 2.0, 1e-12);
  EXPECT_NEAR(core.solid_fraction, kPi / 4, 1e-12);
  // Below the sparse rows' fraction, the threshold takes them in, and the lid: all six slices, holding
  // 4 rows of 5 pi and 2 of 5 pi / 4 = 22.5 pi over 20 m x 6 m; the velocity weighted by area.
  const DenseCore loose = measure_dense_core(s, plain(), kAlongX, 10.0, 10.0, 0.15);
  EXPECT_NEAR(loose.depth, 6.0, 1e-12);
  EXPECT_NEAR(loose.solid_fraction, 22.5 * kPi / 120.0, 1e-12);
  EXPECT_NEAR(loose.velocity, (3 * 5 * kPi * 2.0 + 7.5 * kPi * 6.0) / (22.5 * kPi), 1e-12);
}

TEST(DenseCore, ADiluteSectionHasNoCore) {
  ParticleState s;
  add_row(s, 0, 5, 3.0);  // four grains on the bed: fraction pi/20 = 0.157
  const DenseCore core = measure_dense_core(s, plain(), kAlongX, 10.0, 10.0, kThreshold);
  EXPECT_EQ(core.section_count, 4);
  EXPECT_EQ(core.depth, 0.0);
  EXPECT_EQ(core.velocity, 0.0);
  EXPECT_EQ(core.solid_fraction, 0.0);
  const DenseCore empty = measure_dense_core(s, plain(), kAlongX, 500.0, 10.0, kThreshold);
  EXPECT_EQ(empty.section_count, 0);
  EXPECT_EQ(empty.depth, 0.0);
}

TEST(DenseCore, InputsAreChecked) {
  const ParticleState s = block();
  EXPECT_THROW(measure_dense_core(s, plain(), kAlongX, 10.0, 0.0, kThreshold), std::invalid_argument);
  EXPECT_THROW(measure_dense_core(s, plain(), kAlongX, 10.0, 10.0, 0.0), std::invalid_argument);
  EXPECT_THROW(measure_dense_core(s, plain(), kAlongX, 10.0, 10.0, 1.0), std::invalid_argument);
}

}  // namespace
}  // namespace debrisbox
