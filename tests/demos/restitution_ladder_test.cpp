// Demo 1, the restitution ladder (docs/demos/restitution_ladder.md): five disks of e = 0.1 ... 0.9 and one of
// the default class dropped on a rock bed. Each first rebound over its drop, h1/h0, is checked against
// e_clip^2, the restitution of the clipped spring-dashpot squared (model/contact_law.h), within 2 %: the
// scene's step (w dt = 0.014) keeps the explicit dashpot's first-order error below that (at w dt = 0.14 it is
// 15 % for e = 0.1), and its stiff contact keeps the gravity impulse during the contact, g t_c / v, under 1 %.
// The textbook e^2 is not the relation: for e = 0.1 the clipped contact bounces 6.4 times higher.
#include <cmath>

#include "demo_fixture.h"
#include "model/contact_law.h"

namespace debrisbox::testing {
namespace {

TEST(DemoRestitutionLadder, EachReboundOverItsDropIsTheClippedRestitutionSquared) {
  const ScratchDir dir("demo-ladder");
  const DemoRun run = run_demo(dir, "restitution_ladder");
  ASSERT_EQ(run.status, 0) << run.err;
  const nlohmann::json& m = run.measured();
  ASSERT_EQ(m.at("disks").size(), 6u);
  for (const nlohmann::json& d : m.at("disks")) {
    const double e = d.at("restitution").get<double>();
    const double ratio = d.at("ratio").get<double>();
    EXPECT_NEAR(d.at("drop_height_m").get<double>(), 1.0, 1e-12);
    EXPECT_NEAR(ratio / std::pow(clipped_restitution(e), 2), 1.0, 0.02) << "e = " << e;
    std::printf("e = %.1f: h1/h0 = %.4f, e_clip^2 = %.4f, e^2 = %.4f\n", e, ratio, std::pow(clipped_restitution(e), 2),
                e * e);
  }
  EXPECT_LT(m.at("value").get<double>(), 0.02);
  // The sixth disk names no material: the default class (e = 0.5) applies.
  EXPECT_DOUBLE_EQ(m.at("disks")[5].at("restitution").get<double>(), 0.5);
  EXPECT_FALSE(m.at("disks")[5].contains("material"));
}

// The measure is an observer like the others: a run stopped between the impacts and the tops of the rebounds
// (every disk is in the air at 0.6 s) and resumed writes the same lesson.csv and lesson block.
TEST(DemoRestitutionLadder, AResumedRunMeasuresWhatTheWholeRunMeasures) {
  const ScratchDir dir("demo-ladder-resume");
  const std::string at = "--set /output/checkpoints=[0.6] ";
  const DemoRun whole = run_demo(dir, "restitution_ladder", at, "whole");
  ASSERT_EQ(run_demo(dir, "restitution_ladder", at + "--until 0.6", "resumed").status, 0);
  const DemoRun resumed = run_demo(dir, "restitution_ladder", at + "--resume auto", "resumed");
  ASSERT_EQ(whole.status, 0) << whole.err;
  ASSERT_EQ(resumed.status, 0) << resumed.err;
  EXPECT_EQ(whole.summary.at("lesson"), resumed.summary.at("lesson"));
  EXPECT_EQ(slurp(dir / "whole" / "lesson.csv"), slurp(dir / "resumed" / "lesson.csv"));
}

TEST(DemoRestitutionLadder, AnUnknownMeasureIsRefusedWithTheNearestName) {
  const ScratchDir dir("demo-ladder-bad");
  const DemoRun run = run_demo(dir, "restitution_ladder", "--set /lesson/measure='\"bounce_height\"'");
  EXPECT_EQ(run.status, 2);
  EXPECT_NE(run.err.find("/lesson/measure"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("did you mean \"bounce_heights\""), std::string::npos) << run.err;
  EXPECT_TRUE(run.summary.is_null());
}

}  // namespace
}  // namespace debrisbox::testing
