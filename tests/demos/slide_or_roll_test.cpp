// Demo 2, slide or roll (docs/demos/slide_or_roll.md): four disks on a 30 degree incline (a level bed under
// tilted gravity), with friction mu = 0.6 and 0.3 against the bed (above tan 30 / 3 = 0.192: they roll without
// slipping, a = (2/3) g sin 30) and 0.15 and 0.05 (below: they slide, a = g (sin 30 - mu cos 30)). Each disk's
// along-slope acceleration, fitted to its velocity from 0.05 s to 1 s, is checked within 1 % of its closed form:
// the law is exact for a rigid disk, and the contact's springs add only a transient of the normal spring's
// period (~3 ms, overlap mg cos/kn ~ 2e-5 m of r = 5 cm) and, for a rolling disk, a tangential spring
// stretched by (m g sin theta / 3) / ks ~ 1e-5 m, both left out of the fit or far below 1 % of the velocity.
#include <cmath>

#include "demo_fixture.h"

namespace debrisbox::testing {
namespace {

TEST(DemoSlideOrRoll, EachDiskAcceleratesAsItsClosedFormSaysRollingOrSliding) {
  const ScratchDir dir("demo-slide-roll");
  const DemoRun run = run_demo(dir, "slide_or_roll");
  ASSERT_EQ(run.status, 0) << run.err;
  const nlohmann::json& m = run.measured();
  EXPECT_NEAR(m.at("incline_deg").get<double>(), 30.0, 1e-6);
  ASSERT_EQ(m.at("disks").size(), 4u);
  const double g = 9.81, s = 0.5, c = std::sqrt(3.0) / 2.0;
  for (const nlohmann::json& d : m.at("disks")) {
    const double mu = d.at("mu").get<double>();
    const double a = d.at("acceleration_m_per_s2").get<double>();
    const bool rolls = mu >= std::tan(M_PI / 6.0) / 3.0;
    const double expected = rolls ? 2.0 / 3.0 * g * s : g * (s - mu * c);
    EXPECT_NEAR(d.at("expected_acceleration_m_per_s2").get<double>(), expected, 1e-9 * expected);
    EXPECT_EQ(d.at("expected_motion").get<std::string>(), rolls ? "rolls" : "slides");
    EXPECT_NEAR(a / expected, 1.0, 0.01) << "mu = " << mu;
    // Rolling without slipping: the contact point stays at rest (up to the spring's creep, far below 1 mm/s);
    // a sliding disk's contact point runs ahead at g (sin theta - 3 mu cos theta) t, 1.1 and 3.4 m/s by t = 1 s.
    const double slip = std::abs(d.at("final_slip_speed_m_per_s").get<double>());
    if (rolls) EXPECT_LT(slip, 1e-3) << "mu = " << mu;
    else EXPECT_GT(slip, 0.1) << "mu = " << mu;
    std::printf("mu = %.2f (%s): a = %.4f m/s^2, expected %.4f, error %+.3f %%\n", mu, rolls ? "rolls" : "slides", a,
                expected, 100.0 * (a / expected - 1.0));
  }
  EXPECT_LT(m.at("value").get<double>(), 0.01);
}

TEST(DemoSlideOrRoll, ALevelBedIsRefusedAtItsParameter) {
  const ScratchDir dir("demo-slide-roll-bad");
  const DemoRun run = run_demo(dir, "slide_or_roll", "--set '/gravity=[0,-9.81]'");
  EXPECT_EQ(run.status, 2);
  EXPECT_NE(run.err.find("/lesson/parameters/bed"), std::string::npos) << run.err;
}

}  // namespace
}  // namespace debrisbox::testing
