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

}  // namespace
}  // namespace debrisbox
