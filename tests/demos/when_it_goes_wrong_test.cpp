// Demo 8, when it goes wrong (docs/demos/when_it_goes_wrong.md): a box of disks run at a time step about twice
// the critical one (time.allow_unstable_dt) blows up and the watchdog stops it, exit 3, with a message naming
// the particle; the same scene at the paper's step (dt / dt_c about 0.03) runs to its end, exit 0. The step
// ratio is the plan's own number (summary.json time.dt_ratio), so it is checked only to be above 1 and below
// 0.2 (the loader's refusal threshold) in the safe run; the watchdog must act within the first second: above
// the critical step a contact's oscillation grows by a factor of order one every step, so from the first
// contacts (disks fall at most 6 m, about 1.1 s) to an overlap past 0.8 of a radius takes a few steps.
#include "demo_fixture.h"

namespace debrisbox::testing {
namespace {

TEST(DemoWhenItGoesWrong, TooLargeAStepIsStoppedByTheWatchdogAndASafeOneIsNot) {
  const ScratchDir dir("demo-wrong");
  const DemoRun bad = run_demo(dir, "when_it_goes_wrong", "", "unstable");
  ASSERT_EQ(bad.status, 3) << bad.err;
  const nlohmann::json& w = bad.summary.at("watchdog");
  EXPECT_EQ(w.at("state"), "tripped");
  EXPECT_GE(w.at("particle").get<int>(), 0);
  const std::string message = w.at("message").get<std::string>();
  EXPECT_NE(message.find("particle #" + std::to_string(w.at("particle").get<int>())), std::string::npos) << message;
  EXPECT_LT(w.at("time").get<double>(), 2.0);
  const nlohmann::json& m = bad.measured();
  EXPECT_GT(m.at("value").get<double>(), 1.0);
  EXPECT_EQ(m.at("stopped_at_s"), w.at("time"));
  std::printf("unstable: dt / dt_c = %.3g (dt_c = %.3g s), stopped at t = %.3g s: %s\n", m.at("value").get<double>(),
              m.at("critical_dt_s").get<double>(), w.at("time").get<double>(), message.c_str());

  const DemoRun good = run_demo(dir, "when_it_goes_wrong", "--set /time/dt=0.00025 --set /time/output_interval=0.05",
                                "safe");
  ASSERT_EQ(good.status, 0) << good.err;
  EXPECT_EQ(good.summary.at("watchdog").at("state"), "ok");
  EXPECT_LT(good.measured().at("value").get<double>(), 0.2);
  EXPECT_LT(good.measured().at("largest_overlap_ratio_at_output_times").get<double>(), 0.8);
}

}  // namespace
}  // namespace debrisbox::testing
