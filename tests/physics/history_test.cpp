// Verification 8: tangential history survives a checkpoint. A disk wedged between a 30 degree slope and
// a parallel lid cannot roll (its two contact points would move in opposite directions), so only the
// stretched tangential springs hold it against gravity. Restarting from a checkpoint must keep it put;
// the same restart with the springs' history dropped lets it slip, which shows the test can fail.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "io/checkpoint.h"
#include "physics_fixture.h"

namespace debrisbox {
namespace {

const double kTheta = 30.0 * M_PI / 180.0;

std::string wedge_json() {
  const double ux = std::cos(kTheta), uy = -std::sin(kTheta);
  const double nx = -uy, ny = ux;
  const double r = 0.3, squeeze = 0.005;  // each wall overlaps the disk by 5 mm
  const double gap = 2 * r - 2 * squeeze;
  const double px = 5 * ux + 0.5 * gap * nx, py = 5 * uy + 0.5 * gap * ny;
  char json[2048];
  std::snprintf(json, sizeof json, R"({
    "particles": {"list": [{"position": [%.17g, %.17g], "radius": 0.3}]},
    "geometry": {"walls": [
      {"name": "slope", "points": [[0, 0], [%.17g, %.17g]], "element_length": 100},
      {"name": "lid", "points": [[%.17g, %.17g], [%.17g, %.17g]], "element_length": 100}]},
    "contact": {"particle_particle": {"kn": 9e6, "ks": 3e6, "mu": 0.5, "restitution": 0.3},
                "particle_wall": {"kn": 9e6, "ks": 3e6, "mu": 0.5, "restitution": 0.3}},
    "time": {"dt": 2.5e-4, "end": 10, "output_interval": 0.1}})",
                px, py, 10 * ux, 10 * uy, gap * nx, gap * ny, 10 * ux + gap * nx, 10 * uy + gap * ny);
  return json;
}

std::unique_ptr<Simulation> resume(const Checkpoint& c) {
  const Scene scene = load_scene_text(wedge_json(), "test.json");
  auto sim = std::make_unique<Simulation>(ModelTerms::from_scene(scene), build_wall_segments(scene.walls),
                                          std::vector<std::uint8_t>{}, checkpoint_state(c, scene.density),
                                          c.time_origin, c.steps);
  sim->restore_history(c.pairs, c.walls);
  return sim;
}

TEST(History, StaticFrictionHoldsAcrossACheckpoint) {
  auto one_go = testing::make_simulation(wedge_json());
  while (one_go->time() < 1.0 - 1e-9) one_go->step();
  const Checkpoint saved = decode_checkpoint(encode_checkpoint(make_checkpoint(*one_go, "wedge", "h", {}, {})), "mem");
  ASSERT_EQ(saved.walls.size(), 2u);  // both wall contacts carry a stretched spring
  const double x1 = one_go->state().x[0], y1 = one_go->state().y[0];
  while (one_go->time() < 2.0 - 1e-9) one_go->step();

  auto resumed = resume(saved);
  while (resumed->time() < 2.0 - 1e-9) resumed->step();
  EXPECT_EQ(resumed->state().x[0], one_go->state().x[0]);  // bit for bit
  EXPECT_EQ(resumed->state().y[0], one_go->state().y[0]);
  EXPECT_LT(std::hypot(resumed->state().x[0] - x1, resumed->state().y[0] - y1), 1e-6);

  Checkpoint forgetful = saved;
  forgetful.walls.clear();
  auto slipped = resume(forgetful);
  while (slipped->time() < 2.0 - 1e-9) slipped->step();
  // Without history the springs must stretch again: the disk drops by about m g sin(theta) / (2 Ks).
  EXPECT_GT(std::hypot(slipped->state().x[0] - x1, slipped->state().y[0] - y1), 1e-4);
}

}  // namespace
}  // namespace debrisbox
