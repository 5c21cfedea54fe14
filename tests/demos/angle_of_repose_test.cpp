// Demo 3, the angle of repose (docs/demos/angle_of_repose.md): 800 disks poured in a narrow stream from a hopper
// onto a rough bed of fixed disks, a cone about 12 diameters high, run at grain friction mu = 0.1, 0.3 and 0.5.
// There is no exact number to check: the estimates for 2D disks without rolling resistance (6-11, 12-17,
// 14-20 degrees) come from critical-state friction, and a heap of 800 disks, each flank fitted over about a
// dozen bins, scatters by one to two degrees with the seed (seed 1: 10.2, 12.7, 15.0; seed 2: 8.3, 14.7, 13.7).
// So the test asserts what is robust: the angle rises from mu = 0.1 to 0.3 and is higher at 0.5 than at 0.1;
// the rise flattens from 0.3 to 0.5, within the seed scatter (1 degree allowed: at seed 1 the two steps are
// about equal, at seed 2 the angle falls); all stay below 25 degrees (under atan 0.5 = 26.6). It prints the
// numbers (both flanks), and checks each heap has settled (no disk faster than 5 cm/s) before it was measured.
#include <cmath>

#include "demo_fixture.h"

namespace debrisbox::testing {
namespace {

TEST(DemoAngleOfRepose, TheAngleRisesWithFrictionAndFlattens) {
  const ScratchDir dir("demo-repose");
  const double mus[] = {0.1, 0.3, 0.5};
  double angle[3];
  for (int k = 0; k < 3; ++k) {
    const std::string tag = "mu" + std::to_string(k);
    char set[80];
    std::snprintf(set, sizeof set, "--set /contact/particle_particle/mu=%.1f", mus[k]);
    const DemoRun run = run_demo(dir, "angle_of_repose", set, tag);
    ASSERT_EQ(run.status, 0) << run.err;
    const nlohmann::json& m = run.measured();
    ASSERT_TRUE(m.at("value").is_number()) << m.dump(2);
    EXPECT_DOUBLE_EQ(m.at("mu").get<double>(), mus[k]);
    EXPECT_LT(m.at("max_speed_m_per_s").get<double>(), 0.05) << "mu = " << mus[k];
    angle[k] = m.at("value").get<double>();
    std::printf("mu = %.1f: angle of repose %.1f deg (left %.1f, right %.1f), heap %.3f m high\n", mus[k], angle[k],
                m.at("left").at("angle_deg").get<double>(), m.at("right").at("angle_deg").get<double>(),
                m.at("heap_height_m").get<double>());
    EXPECT_GT(angle[k], 0.0);
    EXPECT_LT(angle[k], 25.0) << "mu = " << mus[k];
  }
  EXPECT_GT(angle[1], angle[0]);
  EXPECT_GT(angle[2], angle[0]);
  EXPECT_LT(angle[2] - angle[1], angle[1] - angle[0] + 1.0);  // flattens, within the seed scatter
}

}  // namespace
}  // namespace debrisbox::testing
