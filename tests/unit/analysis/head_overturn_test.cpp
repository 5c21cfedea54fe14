// The head's overturning (src/analysis/head_overturn.h): rotation and turnover on states whose answers are known by
// construction. (The series a run records of them: observers/head_overturn_series_test.cpp.)
#include "analysis/head_overturn.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

#include "synthetic_states.h"

namespace debrisbox {
namespace {

using namespace analysis_fixtures;

// A 6 x 4 block of disks of radius 0.5 whose lower left disk sits at (s0, z0 + 0.5) in the frame (d, n)
// (n the up normal of the bed along d), moving rigidly: velocity `v` plus rotation `omega` (rad/s,
// anticlockwise positive) about the block's centre.
ParticleState rigid_block(Vec2d d, Vec2d n, double s0, double z0, Vec2d v, double omega) {
  ParticleState s;
  const double sc = s0 + 2.5, zc = z0 + 0.5 + 1.5;
  for (int j = 0; j < 4; ++j) {
    for (int i = 0; i < 6; ++i) {
      const double ds = s0 + i - sc, dz = z0 + 0.5 + j - zc;
      const double rx = ds * d.x + dz * n.x, ry = ds * d.y + dz * n.y;
      add(s, sc * d.x + zc * n.x + rx, sc * d.y + zc * n.y + ry, 0.5, {v.x - omega * ry, v.y + omega * rx});
    }
  }
  return s;
}

std::vector<int> all_of(const ParticleState& s) {
  std::vector<int> ids;
  for (std::size_t i = 0; i < s.size(); ++i) ids.push_back(static_cast<int>(i));
  return ids;
}

TEST(HeadRotation, ARigidBlockRollingForwardGivesExactlyOneAndItsSpinAsShear) {
  // Flowing along +x over the bed y = 0, forward rolling (the top ahead) is clockwise.
  const ParticleState fwd = rigid_block({1, 0}, {0, 1}, 10, 2, {5, 0}, -2.0);
  const HeadRotation r = head_rotation(fwd, plain(), {1, 0}, all_of(fwd));
  EXPECT_NEAR(r.forward_rotation, 1.0, 1e-12);
  EXPECT_NEAR(r.shear_rate, 2.0, 1e-12);  // u = 5 + 2 (z - z_c)
  EXPECT_NEAR(r.mean_velocity, 5.0, 1e-12);
  EXPECT_EQ(r.count, 24);
  const ParticleState back = rigid_block({1, 0}, {0, 1}, 10, 2, {5, 0}, 2.0);
  EXPECT_NEAR(head_rotation(back, plain(), {1, 0}, all_of(back)).forward_rotation, -1.0, 1e-12);
}

TEST(HeadRotation, TheSenseFollowsTheFlowAndTheBedNotTheAxes) {
  // Down a 30-degree slope (d pointing down and right): forward is still the top moving along d.
  const Bed slope({on_slope(-100, 0), on_slope(100, 0)});
  const ParticleState down = rigid_block(kSlopeD, kSlopeN, 0, 1, {3 * kSlopeD.x, 3 * kSlopeD.y}, -1.5);
  const HeadRotation r = head_rotation(down, slope, kSlopeD, all_of(down));
  EXPECT_NEAR(r.forward_rotation, 1.0, 1e-12);
  EXPECT_NEAR(r.shear_rate, 1.5, 1e-9);
  // Flowing to the left over the same plain bed: forward rolling is anticlockwise.
  const ParticleState left = rigid_block({-1, 0}, {0, 1}, 10, 2, {-5, 0}, 2.0);
  EXPECT_NEAR(head_rotation(left, plain(), {-1, 0}, all_of(left)).forward_rotation, 1.0, 1e-12);
}

TEST(HeadRotation, AUniformlyTranslatingBlockGivesZero) {
  const ParticleState s = rigid_block({1, 0}, {0, 1}, 10, 2, {4, -1}, 0.0);
  const HeadRotation r = head_rotation(s, plain(), {1, 0}, all_of(s));
  EXPECT_EQ(r.forward_rotation, 0.0);
  EXPECT_NEAR(r.shear_rate, 0.0, 1e-12);
  EXPECT_NEAR(r.mean_velocity, 4.0, 1e-12);
  EXPECT_EQ(head_rotation(s, plain(), {1, 0}, {}).count, 0);
}

TEST(HeadRotation, ASimpleShearTurnsForwardByLessThanARigidRoll) {
  // u = 2 z over the block: the top moves ahead, but part of the motion is strain, not rotation.
  ParticleState s = block();
  for (std::size_t i = 0; i < s.size(); ++i) s.vx[i] = 2.0 * s.y[i];
  const HeadRotation r = head_rotation(s, plain(), {1, 0}, all_of(s));
  EXPECT_GT(r.forward_rotation, 0.0);
  EXPECT_LT(r.forward_rotation, 1.0);
  EXPECT_NEAR(r.shear_rate, 2.0, 1e-12);
}

TEST(HeadOfMass, FrontMostMobileParticlesOfTheMassFrontFirst) {
  ParticleState s;
  for (int i = 0; i < 8; ++i) add(s, i, 0.5, 0.5);
  add(s, 7, 2.0, 0.5);        // 8: level with 7, the higher id goes second
  add(s, 30, 0.5, 0.5);       // 9: thrown far ahead (isolated)
  add(s, 20, 0.5, 0.5, {}, true);  // 10: fixed
  s.alive[6] = 0;             // 6: removed
  std::vector<std::uint8_t> isolated(s.size(), 0);
  isolated[9] = 1;
  EXPECT_EQ(head_of_mass(s, {1, 0}, 4, isolated), (std::vector<int>{7, 8, 5, 4}));
  EXPECT_EQ(head_of_mass(s, {1, 0}, 100, isolated).size(), 8u);
  EXPECT_EQ(head_of_mass(s, {-1, 0}, 2, isolated), (std::vector<int>{0, 1}));
  EXPECT_THROW(head_of_mass(s, {1, 0}, 0, isolated), std::invalid_argument);
  EXPECT_THROW(head_of_mass(s, {1, 0}, 4, {}), std::invalid_argument);
}

// Two layers of ten disks of radius 0.5 on the bed y = 0: ids 0-9 in the bed layer, 10-19 on top.
ParticleState two_layers() {
  ParticleState s;
  for (int j = 0; j < 2; ++j) {
    for (int i = 0; i < 10; ++i) add(s, 0.5 + i, 0.5 + j, 0.5);
  }
  return s;
}

constexpr double kBedGap = 0.3;

HeadZones fresh(const ParticleState& s) {
  return {std::vector<std::uint8_t>(s.size(), 0), std::vector<std::uint8_t>(s.size(), 0)};
}

TEST(HeadTurnover, ATopLaidDownAtTheFrontGivesShareOne) {
  ParticleState s = two_layers();
  HeadZones zones = fresh(s);
  HeadTurnover first = update_head_zones(s, plain(), all_of(s), kBedGap, zones);
  EXPECT_EQ(first.laid_down + first.lifted, 0);  // first sight: a zone, no event
  EXPECT_EQ(zones.last[0], static_cast<std::uint8_t>(HeadZone::bed));
  EXPECT_EQ(zones.last[10], static_cast<std::uint8_t>(HeadZone::top));
  // The top layer goes over the front and down onto the bed ahead of the bottom one.
  for (int i = 10; i < 20; ++i) {
    s.x[i] += 10.0;
    s.y[i] = 0.5;
  }
  const HeadTurnover t = update_head_zones(s, plain(), all_of(s), kBedGap, zones);
  EXPECT_EQ(t.laid_down, 10);
  EXPECT_EQ(t.lifted, 0);
  EXPECT_EQ(caterpillar_index(t), 1.0);
  EXPECT_EQ(t.through_down + t.through_up, 0);  // still in the head: their stays go on
  // They drop out of the head on the bed, as a track leaves behind what it laid down: stays that
  // entered at the top and ended in the bed layer.
  std::vector<int> ahead = all_of(s);
  ahead.erase(ahead.begin() + 10, ahead.end());
  const HeadTurnover left = update_head_zones(s, plain(), ahead, kBedGap, zones);
  EXPECT_EQ(left.through_down, 10);
  EXPECT_EQ(left.through_up, 0);
  EXPECT_EQ(through_index(left), 1.0);
  EXPECT_EQ(zones.entered[10], static_cast<std::uint8_t>(HeadZone::none));
  EXPECT_EQ(zones.last[10], static_cast<std::uint8_t>(HeadZone::none));
  EXPECT_EQ(zones.entered[0], static_cast<std::uint8_t>(HeadZone::bed));
}

TEST(HeadTurnover, MixingWithinTheHeadCancelsAndLiftingCountsBackward) {
  ParticleState s = two_layers();
  HeadZones zones = fresh(s);
  update_head_zones(s, plain(), all_of(s), kBedGap, zones);
  std::swap(s.y[3], s.y[13]);  // one grain down, one up
  HeadTurnover total = update_head_zones(s, plain(), all_of(s), kBedGap, zones);
  EXPECT_EQ(total.laid_down, 1);
  EXPECT_EQ(total.lifted, 1);
  EXPECT_EQ(caterpillar_index(total), 0.0);
  std::swap(s.y[3], s.y[13]);  // and back: each grain's two events cancel
  const HeadTurnover back = update_head_zones(s, plain(), all_of(s), kBedGap, zones);
  total.laid_down += back.laid_down;
  total.lifted += back.lifted;
  EXPECT_EQ(caterpillar_index(total), 0.0);
  EXPECT_EQ(caterpillar_index({2, 6, 0, 0}), -0.5);
  EXPECT_EQ(caterpillar_index({}), 0.0);
  EXPECT_EQ(through_index({0, 0, 1, 3}), -0.5);
  EXPECT_EQ(through_index({}), 0.0);
  // Grain 3 lifted and left from the top: a stay through the head upwards.
  std::swap(s.y[3], s.y[13]);
  update_head_zones(s, plain(), all_of(s), kBedGap, zones);
  std::vector<int> without = all_of(s);
  without.erase(without.begin() + 3);
  const HeadTurnover up = update_head_zones(s, plain(), without, kBedGap, zones);
  EXPECT_EQ(up.through_up, 1);
  EXPECT_EQ(up.through_down, 0);
}

// Three layers of ten: ids 0-9 in the bed layer, 10-19 in the middle (at the median height), 20-29 on top.
ParticleState three_layers() {
  ParticleState s = two_layers();
  for (int i = 0; i < 10; ++i) add(s, 0.5 + i, 2.5, 0.5);
  return s;
}

TEST(HeadTurnover, BetweenTheZonesAGrainKeepsItsZoneAndOutsideTheHeadForgetsIt) {
  ParticleState s = three_layers();
  HeadZones zones = fresh(s);
  update_head_zones(s, plain(), all_of(s), kBedGap, zones);
  EXPECT_EQ(zones.last[12], static_cast<std::uint8_t>(HeadZone::none));  // at the median: in neither zone
  EXPECT_EQ(zones.last[22], static_cast<std::uint8_t>(HeadZone::top));
  s.y[22] = 1.5;  // half-way down: no event, still remembered as top
  EXPECT_EQ(update_head_zones(s, plain(), all_of(s), kBedGap, zones).laid_down, 0);
  EXPECT_EQ(zones.last[22], static_cast<std::uint8_t>(HeadZone::top));
  s.y[22] = 0.5;  // on the bed now: laid down
  EXPECT_EQ(update_head_zones(s, plain(), all_of(s), kBedGap, zones).laid_down, 1);
  // Grain 25 leaves the head on top and comes back on the bed: not laid down by the head.
  std::vector<int> without = all_of(s);
  without.erase(without.begin() + 25);
  update_head_zones(s, plain(), without, kBedGap, zones);
  EXPECT_EQ(zones.last[25], static_cast<std::uint8_t>(HeadZone::none));
  s.y[25] = 0.5;
  s.x[25] = 20.0;
  EXPECT_EQ(update_head_zones(s, plain(), all_of(s), kBedGap, zones).laid_down, 0);
  EXPECT_EQ(zones.last[25], static_cast<std::uint8_t>(HeadZone::bed));
}

TEST(HeadTurnover, AOneLayerHeadIsAllBedLayer) {
  ParticleState s;
  add(s, 0.5, 0.5, 0.5);
  add(s, 2.0, 1.0, 1.0);  // a boulder: its centre above the others', its lowest point on the bed
  add(s, 3.5, 0.5, 0.5);
  HeadZones zones = fresh(s);
  update_head_zones(s, plain(), all_of(s), kBedGap, zones);
  for (std::uint8_t z : zones.last) EXPECT_EQ(z, static_cast<std::uint8_t>(HeadZone::bed));
  HeadZones wrong{std::vector<std::uint8_t>(2, 0), std::vector<std::uint8_t>(2, 0)};
  EXPECT_THROW(update_head_zones(s, plain(), all_of(s), kBedGap, wrong), std::invalid_argument);
  wrong = fresh(s);
  wrong.entered.pop_back();
  EXPECT_THROW(update_head_zones(s, plain(), all_of(s), kBedGap, wrong), std::invalid_argument);
}

}  // namespace
}  // namespace debrisbox
