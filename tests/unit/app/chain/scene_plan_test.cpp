// Everything a run knows before it starts (src/app/chain/scene_plan.h): the chain of a scene root first, its
// refusals (a cycle, a start after the prerequisite's end), the hashes that change from the changed scene on, the
// root's particles, each scene's step limit, and a step above the allowed one refused with the numbers behind it.
#include "app/chain/scene_plan.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "common/scene_error.h"
#include "unit/support/expect.h"
#include "unit/support/temp_dir.h"

namespace debrisbox {
namespace {

using test_support::scene_error_of;
using test_support::TempDir;
using test_support::write_text;

std::string body(const std::string& dt, const std::string& end) {
  return R"("geometry": {"walls": [{"name": "floor", "points": [[-3, 0], [3, 0]]}]},
    "contact": {"particle_particle": {"kn": 1e6, "ks": 5e5, "mu": 0.5, "eta_n": 0, "eta_s": 0},
                "particle_wall": {"kn": 1e6, "ks": 5e5, "mu": 0.5, "eta_n": 0, "eta_s": 0}},
    "time": {"dt": )" + dt + R"(, "end": )" + end + "}";
}

// root.json <- mid.json (at 0.5 s) <- top.json (at mid's end).
void write_chain(const TempDir& dir, const std::string& mid_start = R"({"from": "root.json", "at": 0.5})") {
  write_text(dir / "root.json", R"({"particles": {"list": [{"position": [0, 0.5], "radius": 0.1},
      {"position": [1, 0.5], "radius": 0.2}, {"position": [2, 0.5], "radius": 0.05, "fixed": true}]}, )" +
                                    body("1e-4", "1") + "}");
  write_text(dir / "mid.json", R"({"start": )" + mid_start + ", " + body("1e-4", "2") + "}");
  write_text(dir / "top.json", R"({"start": {"from": "mid.json", "at": "end"}, "material": {"density": 1000}, )" +
                                   body("1e-4", "3") + "}");
}

TEST(ScenePlan, TheChainIsLoadedRootFirst) {
  TempDir dir("scene_plan");
  write_chain(dir);
  const std::vector<Scene> chain = load_chain((dir / "top.json").string(), {});
  ASSERT_EQ(chain.size(), 3u);
  EXPECT_EQ(chain[0].name, "root");
  EXPECT_EQ(chain[1].name, "mid");
  EXPECT_EQ(chain[2].name, "top");
  EXPECT_FALSE(chain[0].start);
  EXPECT_EQ(chain[1].start->at, 0.5);
  EXPECT_TRUE(chain[2].start->at_end);
  EXPECT_EQ(load_chain((dir / "root.json").string(), {}).size(), 1u);
}

TEST(ScenePlan, ACycleAndAStartAfterThePrerequisitesEndAreRefused) {
  TempDir dir("scene_plan");
  write_chain(dir, R"({"from": "top.json", "at": 0.5})");
  const SceneError cycle = scene_error_of([&] { load_chain((dir / "top.json").string(), {}); });
  EXPECT_EQ(cycle.json_path(), "/start/from");
  EXPECT_EQ(cycle.expected(), "a chain of scenes without a cycle");
  EXPECT_EQ(cycle.found(), "\"top.json\", which is already in the chain");
  write_chain(dir, R"({"from": "root.json", "at": 1.5})");
  const SceneError late = scene_error_of([&] { load_chain((dir / "mid.json").string(), {}); });
  EXPECT_EQ(late.file(), (dir / "mid.json").string());
  EXPECT_EQ(late.json_path(), "/start/at");
  EXPECT_EQ(late.expected(), "a time within root.json's run (<= its /time/end = 1 s)");
  EXPECT_EQ(late.found(), "1.5 s");
}

TEST(ScenePlan, AChangeToAScenesChangesTheHashesFromItOn) {
  TempDir dir("scene_plan");
  write_chain(dir);
  const auto a = chain_hashes(load_chain((dir / "top.json").string(), {}));
  ASSERT_EQ(a.size(), 3u);
  EXPECT_EQ(a[0].size(), 16u) << "hex16";
  EXPECT_NE(a[0], a[1]);
  EXPECT_EQ(chain_hashes(load_chain((dir / "top.json").string(), {})), a) << "the same files, the same hashes";
  const auto b = chain_hashes(load_chain((dir / "top.json").string(), {parse_override("/time/end=4")}));
  EXPECT_EQ(b[0], a[0]);
  EXPECT_EQ(b[1], a[1]);
  EXPECT_NE(b[2], a[2]);
  EXPECT_EQ(chain_hashes(load_chain((dir / "mid.json").string(), {}))[1], a[1]) << "a scene's hash is its chain's";
}

TEST(ScenePlan, ThePlanHasTheRootsParticlesAndEachScenesStepLimit) {
  TempDir dir("scene_plan");
  write_chain(dir);
  const ScenePlan plan = plan_scene((dir / "top.json").string(), {});
  EXPECT_EQ(plan.scene().name, "top");
  EXPECT_EQ(plan.hash(), plan.hashes.back());
  ASSERT_EQ(plan.root_state.size(), 3u);
  EXPECT_EQ(plan.root_state.radius[1], 0.2);
  ASSERT_EQ(plan.materials.size(), 3u);
  EXPECT_EQ(plan.materials[2], (std::vector<MaterialRow>{0, 0, 0}));
  ASSERT_EQ(plan.limits.size(), 3u);
  // Undamped: 2 sqrt(m_min / K_max), m_min of the smallest mobile disk (r 0.1 m; the fixed one left out) at each
  // scene's own density: 2500 for the root, 1000 for top.
  EXPECT_NEAR(plan.limits[0].critical, 2.0 * std::sqrt(2500 * M_PI * 0.01 / 1e6), 1e-15);
  EXPECT_NEAR(plan.limits[2].critical, 2.0 * std::sqrt(1000 * M_PI * 0.01 / 1e6), 1e-15);
  EXPECT_DOUBLE_EQ(plan.limits[0].m_min, 2500 * M_PI * 0.01);
}

TEST(ScenePlan, AStepAboveTheAllowedOneIsRefusedWithTheNumbersBehindIt) {
  TempDir dir("scene_plan");
  write_text(dir / "coarse.json", R"({"particles": {"list": [{"position": [0, 0.5], "radius": 0.1}]}, )" +
                                      body("4e-3", "1") + "}");
  const SceneError e = scene_error_of([&] { plan_scene((dir / "coarse.json").string(), {}); });
  EXPECT_EQ(e.json_path(), "/time/dt");
  // Critical 2 sqrt(78.54 / 1e6) = 0.01772 s; 4e-3 s is 0.2257 of it.
  EXPECT_CONTAINS(e.expected(), "critical 2*sqrt(m_min/K_max) = 0.01772 s for m_min = 78.54 kg, K_max = 1e+06 N/m");
  EXPECT_EQ(e.found(), "0.004 s, 0.2257 x critical");
  EXPECT_NO_THROW(plan_scene((dir / "coarse.json").string(), {parse_override("/time/allow_unstable_dt=true")}));
  EXPECT_NO_THROW(plan_scene((dir / "coarse.json").string(), {parse_override("/time/dt=3e-3")}));
}

}  // namespace
}  // namespace debrisbox
