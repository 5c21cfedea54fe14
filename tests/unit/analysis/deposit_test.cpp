// The deposit measure (src/analysis/deposit.h) on a rectangular block with scattered grains.
#include "analysis/deposit.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "synthetic_states.h"

namespace debrisbox {
namespace {

using namespace analysis_fixtures;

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

// With a plain beginning at s = 10, only the half of the block on it is the deposit; the other half is
// counted as behind. Equal disks in 10 columns: the middle 95 % of the area lies between the centres of the
// columns holding its 2.5 % and 97.5 % points, the first (10.5) and the last (19.5).
TEST(Deposit, OnlyTheMassOnThePlainIsTheDeposit) {
  const ParticleState s = block();
  const Deposit dep = measure_deposit(s, plain(), {1, 0}, 10.0);
  EXPECT_EQ(dep.count, 50);
  EXPECT_EQ(dep.behind, 50);
  EXPECT_NEAR(dep.s_min, 10.0, 1e-12);
  EXPECT_NEAR(dep.length, 10.0, 1e-12);
  EXPECT_NEAR(dep.central_length, 9.0, 1e-12);
  EXPECT_EQ(measure_deposit(s, plain(), {1, 0}).behind, 0);
}

// A few grains rolling ahead stretch the full extent but not the central one: 100 disks in a 20 m block
// and a pair of touching grains 40 m ahead (not isolated: each touches the other).
TEST(Deposit, CentralLengthIgnoresAFewGrainsAhead) {
  ParticleState s = block();
  for (int k = 0; k < 2; ++k) add(s, 60.5 + k, 0.5, 0.5);
  const Deposit dep = measure_deposit(s, plain(), {1, 0});
  EXPECT_EQ(dep.count, 102);
  EXPECT_NEAR(dep.length, 62.0, 1e-12);
  EXPECT_NEAR(dep.central_length, 19.0, 1e-12);  // centres 0.5 .. 19.5: the pair is under 2.5 % of the area
}

// The paper's deposit is the mass at rest on the plain. The 100-disk block (columns at x = 0.5 .. 19.5) on a
// plain from s = 10: its half on the plain at rest but for its front two columns (10 disks still rolling), and
// the half behind moving but for 10 disks (at rest, but not on the plain: not deposited). 40 of 100 disks are the
// resting mass, from the column at 10.5 to the one at 17.5.
TEST(Deposit, TheRestingMassIsTheDisksAtRestOnThePlain) {
  ParticleState s = block();
  int still_behind = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    s.vx[i] = 0.0;
    if (s.x[i] > 18.0) s.vx[i] = 0.5;                       // the front, still rolling
    if (s.x[i] < 10.0 && still_behind++ >= 10) s.vx[i] = 2.0;  // behind: all but 10 moving
  }
  const RestingMass rest = measure_resting_mass(s, plain(), {1, 0}, 0.1, 10.0);
  EXPECT_DOUBLE_EQ(rest.fraction, 0.4);
  EXPECT_EQ(rest.count, 40);
  EXPECT_NEAR(rest.length, 8.0, 1e-12);  // s - r from 10 to s + r = 18
  EXPECT_NEAR(rest.max_thickness, 5.0, 1e-12);
  const RestingMass all = measure_resting_mass(s, plain(), {1, 0}, 10.0, 10.0);  // everything slower than 10 m/s
  EXPECT_DOUBLE_EQ(all.fraction, 0.5);
  EXPECT_EQ(all.count, 50);
  EXPECT_EQ(measure_resting_mass(ParticleState{}, plain(), {1, 0}, 0.1).count, 0);
}

}  // namespace
}  // namespace debrisbox
