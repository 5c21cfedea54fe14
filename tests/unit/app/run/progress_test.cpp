// The progress line of a run (src/app/run/progress.h): silent when disabled, redrawn at most four times a second,
// and at the end one closing line with the simulated time reached; it has no state for checkpoints.
#include "app/run/progress.h"

#include <gtest/gtest.h>

#include "model/scene_particles.h"
#include "scene/load_scene.h"
#include "unit/support/expect.h"

namespace debrisbox {
namespace {

using test_support::stderr_of;

Scene fall() {
  return load_scene_text(R"({"particles": {"list": [{"position": [0, 10], "radius": 0.1}]},
    "contact": {"particle_particle": {"kn": 1e6, "ks": 5e5, "mu": 0.5, "restitution": 0.5}},
    "time": {"dt": 1e-3, "end": 0.05}})",
                         "fall.json");
}

TEST(Progress, ItDescribesTheProcessAndHasNoState) {
  const Scene s = fall();
  const auto sim = make_simulation(s, initial_state(s));
  const Progress p("fall", *sim, 0.05, true);
  EXPECT_EQ(p.name(), "progress");
  EXPECT_FALSE(p.has_state());
  EXPECT_TRUE(p.every_step());
  EXPECT_FALSE(Progress("fall", *sim, 0.05, false).every_step()) << "disabled, it costs the steps nothing";
}

TEST(Progress, TheClosingLineSaysWhereTheRunGotAndHowLongItTook) {
  const Scene s = fall();
  const auto sim = make_simulation(s, initial_state(s));
  Progress p("fall", *sim, 0.05, true);
  int unused = 0;
  const std::string during = stderr_of(unused, [&] {
    for (int k = 0; k < 512; ++k) {
      sim->step();
      p.on_step(*sim);
    }
    return 0;
  });
  EXPECT_EQ(during, "") << "not within the first quarter of a second";
  const std::string end = stderr_of(unused, [&] {
    p.write_files(*sim, Observer::Stage::end);
    return 0;
  });
  EXPECT_EQ(end.rfind("\r\033[Kfall  t = 0.512 / 0.050 s  ", 0), 0u) << end;
  EXPECT_CONTAINS(end, " took ");
  EXPECT_EQ(end.back(), '\n');
  const std::string at_checkpoint = stderr_of(unused, [&] {
    p.write_files(*sim, Observer::Stage::checkpoint);
    return 0;
  });
  EXPECT_EQ(at_checkpoint, "");
}

TEST(Progress, DisabledItPrintsNothing) {
  const Scene s = fall();
  const auto sim = make_simulation(s, initial_state(s));
  Progress p("fall", *sim, 0.05, false);
  int unused = 0;
  EXPECT_EQ(stderr_of(unused, [&] {
              p.write_files(*sim, Observer::Stage::end);
              return 0;
            }),
            "");
}

}  // namespace
}  // namespace debrisbox
