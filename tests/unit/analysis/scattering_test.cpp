// Isolated (thrown) particles (src/analysis/scattering.h): known cases, and the grid search against
// brute force.
#include "analysis/scattering.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "synthetic_states.h"

namespace debrisbox {
namespace {

using namespace analysis_fixtures;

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

}  // namespace
}  // namespace debrisbox
