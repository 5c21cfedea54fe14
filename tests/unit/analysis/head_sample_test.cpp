// The head sample of §5 and mean flow velocities (src/analysis/head_sample.h).
#include "analysis/head_sample.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <vector>

#include "synthetic_states.h"

namespace debrisbox {
namespace {

using namespace analysis_fixtures;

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

}  // namespace
}  // namespace debrisbox
