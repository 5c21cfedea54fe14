// Demo 9, segregation (docs/demos/segregation.md): a dense random mix of 0.15 m and 0.3 m disks (a quarter of the
// mass large), 48 m long and ~16 small diameters deep, sheared down a 23-degree slope (near the mix's angle of
// friction, mu 0.5) over a bed of fixed disks. Measured over the middle half of the layer along the flow (away
// from its spreading front and tail): the large disks' mean height above the bed minus the small ones', over
// the small diameter. It starts near 0 (the mix is stratified: one large cell in every four along each row) and
// is positive late in the run (kinetic sieving, Savage & Lun 1988). The layer thins as it spreads (its mean
// height falls from 9.4 to 4.8 small diameters by 12 s), which scales a mixed layer's difference towards 0,
// not away from it: a positive difference is sorting. Measured: -0.12 at the start, late mean (9-12 s) +0.85,
// final +0.78. Bounds: |initial| < 0.3 and late mean > 0.5 (and above the start).
#include <cmath>

#include "demo_fixture.h"

namespace debrisbox::testing {
namespace {

TEST(DemoSegregation, TheLargeDisksRiseAboveTheSmallOnes) {
  const ScratchDir dir("demo-segregation");
  const DemoRun run = run_demo(dir, "segregation");
  ASSERT_EQ(run.status, 0) << run.err;
  const nlohmann::json& m = run.measured();
  const double initial = m.at("initial").get<double>();
  const double late = m.at("value").get<double>();
  std::printf("(h_large - h_small) / d_small: initial %.3f, late mean %.3f, final %.3f\n", initial, late,
              m.at("final").get<double>());
  EXPECT_LT(std::abs(initial), 0.3);
  EXPECT_GT(late, 0.5);
  EXPECT_GT(late, initial);
}

}  // namespace
}  // namespace debrisbox::testing
