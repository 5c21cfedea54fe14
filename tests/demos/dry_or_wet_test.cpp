// Demo 6, dry or wet (docs/demos/dry_or_wet.md): the same heap on the same rough 30-degree slope, once with the
// paper's water drag and once without it (--set /water=null). Each run's lesson value is its mean velocity
// along the slope at 8 s; the lesson's number is their ratio, wet / dry. The paper (conclusion 3, Fig. 12)
// says only "less velocity"; the full paper scenes here give 0.72 at 6 s and 0.61 at 10 s. The bound below
// (wet at most 0.85 of dry) is a margin from this demo's runs (wet 16.7 m/s, dry 25.7 m/s at 8 s: 0.65), far
// enough from 1 that a drag term switched off or of the wrong sign fails it, and 0.2 above the measured
// ratio so that a change of seed or step (the paper scenes' 0.61-0.72 span) does not.
#include "demo_fixture.h"

namespace debrisbox::testing {
namespace {

TEST(DemoDryOrWet, TheWetFlowIsSlowerThanTheDryOne) {
  const ScratchDir dir("demo-dry-wet");
  const DemoRun wet = run_demo(dir, "dry_or_wet", "", "wet");
  ASSERT_EQ(wet.status, 0) << wet.err;
  const DemoRun dry = run_demo(dir, "dry_or_wet", "--set /water=null", "dry");
  ASSERT_EQ(dry.status, 0) << dry.err;
  EXPECT_TRUE(wet.measured().at("water").get<bool>());
  EXPECT_FALSE(dry.measured().at("water").get<bool>());
  EXPECT_FALSE(dry.summary.at("settings").contains("water"));
  const double v_wet = wet.measured().at("value").get<double>();
  const double v_dry = dry.measured().at("value").get<double>();
  ASSERT_GT(v_dry, 1.0);  // the dry heap has left its start and flows
  const double ratio = v_wet / v_dry;
  std::printf("mean velocity at 8 s: wet %.3g m/s, dry %.3g m/s, wet / dry = %.3f\n", v_wet, v_dry, ratio);
  EXPECT_GT(ratio, 0.2);
  EXPECT_LT(ratio, 0.85);
}

}  // namespace
}  // namespace debrisbox::testing
