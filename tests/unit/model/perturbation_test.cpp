// particles.perturbation (docs/scene-format.md; src/model/perturbation.h): its validation at the JSON path,
// that a scene without it keeps its hash, where it may stand in a scene with `start`, and that it moves every
// mobile disk of the start state by exactly its displacement (fixed disks not), the same way for the same seed.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "app/chain/scene_plan.h"
#include "common/scene_error.h"
#include "model/perturbation.h"
#include "model/scene_particles.h"
#include "scene/load_scene.h"
#include "unit/support/temp_dir.h"

namespace debrisbox {
namespace {

using test_support::TempDir;

// Four disks, the second fixed, and `extra` members of "particles".
std::string scene(const std::string& extra = "") {
  return R"({"particles": {"list": [{"position": [0, 1], "radius": 0.3}, {"position": [1, 1], "radius": 0.3, "fixed": true},
                                    {"position": [2, 1], "radius": 0.3}, {"position": [3, 1], "radius": 0.3}])" +
         extra + R"(},
    "contact": {"particle_particle": {"kn": 1e6, "ks": 5e5, "mu": 0.5, "restitution": 0.5}},
    "time": {"dt": 1e-4, "end": 1}})";
}

std::string perturbed(const std::string& body) { return scene(R"(, "perturbation": )" + body); }

SceneError load_error(const std::string& text, const std::string& file = "p.json") {
  try {
    load_scene_text(text, file);
  } catch (const SceneError& e) {
    return e;
  }
  ADD_FAILURE() << "expected a SceneError, the scene loaded";
  return SceneError("", "<no error>", "", "");
}

// ---- the loader ----------------------------------------------------------------------------------

TEST(Perturbation, LoadsDisplacementAndSeed) {
  const Scene s = load_scene_text(perturbed(R"({"displacement": 1e-9, "seed": 7})"), "p.json");
  ASSERT_TRUE(s.particles.perturbation);
  EXPECT_EQ(s.particles.perturbation->displacement, 1e-9);
  EXPECT_EQ(s.particles.perturbation->seed, 7u);
  const nlohmann::json e = nlohmann::json::parse(s.canonical_json).at("particles").at("perturbation");
  EXPECT_EQ(e, nlohmann::json::parse(R"({"displacement": 1e-9, "seed": 7})"));
  EXPECT_EQ(load_scene_text(perturbed(R"({"displacement": 1e-3})"), "p.json").particles.perturbation->seed, 1u)
      << "the seed defaults to 1, as the generator's";
}

TEST(Perturbation, AbsentChangesNothingAndKeepsTheHash) {
  const Scene s = load_scene_text(scene(), "p.json");
  EXPECT_FALSE(s.particles.perturbation);
  EXPECT_FALSE(nlohmann::json::parse(s.canonical_json).at("particles").contains("perturbation"));
  // The paper's scenes keep the hashes their cache entries and checkpoints carry.
  const ScenePlan plan = plan_scene(std::string(DEBRISBOX_SOURCE_DIR) + "/scenes/debris_flow.json", {});
  EXPECT_EQ(nlohmann::json::parse(plan.scene().canonical_json).count("particles"), 0u);
  const ScenePlan moved = plan_scene(std::string(DEBRISBOX_SOURCE_DIR) + "/scenes/debris_flow.json",
                                     {Override{"/particles/perturbation", R"({"displacement": 1e-9})", ""}});
  EXPECT_NE(moved.hash(), plan.hash()) << "a perturbed scene is another scene";
  EXPECT_EQ(moved.hashes.front(), plan.hashes.front()) << "its prerequisite is the same one";
}

TEST(Perturbation, EachBadValueIsRefusedAtItsPath) {
  struct Case {
    const char* body;
    const char* path;
    const char* expected;
  };
  const Case cases[] = {
      {R"({"displacement": 0})", "/particles/perturbation/displacement", "a number in (0, 0.001] (m)"},
      {R"({"displacement": -1e-9})", "/particles/perturbation/displacement", "a number in (0, 0.001] (m)"},
      {R"({"displacement": 0.01})", "/particles/perturbation/displacement", "a number in (0, 0.001] (m)"},
      {R"({"displacement": "1e-9"})", "/particles/perturbation/displacement", "a number in (0, 0.001] (m)"},
      {R"({"seed": 3})", "/particles/perturbation/displacement", "a number in (0, 0.001] (m)"},
      {R"({"displacement": 1e-9, "seed": -1})", "/particles/perturbation/seed", ""},
      {R"({"displacement": 1e-9, "seed": 1.5})", "/particles/perturbation/seed", ""},
      {R"({"displacement": 1e-9, "sed": 1})", "/particles/perturbation/sed", "one of the keys: displacement, seed"},
      {R"(1e-9)", "/particles/perturbation", "a perturbation {\"displacement\": m, \"seed\": integer}"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.body);
    const SceneError e = load_error(perturbed(c.body));
    EXPECT_EQ(e.file(), "p.json");
    EXPECT_EQ(e.json_path(), c.path);
    if (*c.expected) {
      EXPECT_EQ(e.expected(), c.expected);
    }
  }
  EXPECT_EQ(load_error(perturbed(R"({"displacement": 1e-9, "sed": 1})")).found(),
            "unknown key \"sed\" (did you mean \"seed\"?)");
}

TEST(Perturbation, AContinuedSceneMayHoldOnlyAPerturbation) {
  const TempDir dir("perturbation");
  std::ofstream(dir / "root.json") << scene();
  const std::string child = (dir / "child.json").string();
  const auto continued = [](const std::string& particles) {
    return R"({"start": {"from": "root.json", "at": "end"}, )" + particles + R"(
      "contact": {"particle_particle": {"kn": 1e6, "ks": 5e5, "mu": 0.5, "restitution": 0.5}},
      "time": {"dt": 1e-4, "end": 2}})";
  };
  const Scene s = load_scene_text(continued(R"("particles": {"perturbation": {"displacement": 1e-9, "seed": 2}},)"), child);
  ASSERT_TRUE(s.particles.perturbation);
  EXPECT_EQ(s.particles.perturbation->seed, 2u);
  EXPECT_FALSE(load_scene_text(continued(""), child).particles.perturbation);

  const SceneError list = load_error(continued(R"("particles": {"list": [], "perturbation": {"displacement": 1e-9}},)"), child);
  EXPECT_EQ(list.json_path(), "/particles");
  EXPECT_EQ(list.expected(), "a particles block holding only \"perturbation\" in a scene with /start (its disks come "
                             "from the scene it starts from), or none");
  EXPECT_EQ(list.found(), "a particles block with \"list\"");
  EXPECT_EQ(load_error(continued(R"("particles": {"overlaps": "accept"},)"), child).found(),
            "a particles block with \"overlaps\"");
  const SceneError empty = load_error(continued(R"("particles": {},)"), child);
  EXPECT_EQ(empty.json_path(), "/particles");
  EXPECT_EQ(empty.found(), "{}");
}

// ---- the displacement ----------------------------------------------------------------------------

TEST(Perturbation, EveryMobileDiskMovesByExactlyTheDisplacementAndFixedOnesStay) {
  const Scene plain = load_scene_text(scene(), "p.json");
  const Scene moved = load_scene_text(perturbed(R"({"displacement": 1e-3, "seed": 5})"), "p.json");
  const ParticleState a = initial_state(plain), b = initial_state(moved);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    SCOPED_TRACE(i);
    const double d = std::hypot(b.x[i] - a.x[i], b.y[i] - a.y[i]);
    if (a.fixed[i]) {
      EXPECT_EQ(d, 0.0);
      continue;
    }
    EXPECT_NEAR(d, 1e-3, 1e-15);
    EXPECT_EQ(b.vx[i], a.vx[i]);
    EXPECT_EQ(b.radius[i], a.radius[i]);
  }
  // A 10^-9 m nudge too, to the precision the coordinates allow (|x| <= 3 m: a spacing of 4.4e-16 m).
  const ParticleState c = initial_state(load_scene_text(perturbed(R"({"displacement": 1e-9, "seed": 5})"), "p.json"));
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (!a.fixed[i]) {
      EXPECT_NEAR(std::hypot(c.x[i] - a.x[i], c.y[i] - a.y[i]), 1e-9, 2e-15);
    }
  }
}

TEST(Perturbation, TheSameSeedMovesTheSameWayAndAnotherOtherwise) {
  ParticleState s;
  s.resize(50);
  ParticleState same = s, other = s;
  perturb_particles(Perturbation{1.0, 11}, s);
  perturb_particles(Perturbation{1.0, 11}, same);
  perturb_particles(Perturbation{1.0, 12}, other);
  int differ = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    EXPECT_EQ(s.x[i], same.x[i]);
    EXPECT_EQ(s.y[i], same.y[i]);
    differ += s.x[i] != other.x[i];
    EXPECT_NEAR(std::hypot(s.x[i], s.y[i]), 1.0, 1e-15);
  }
  EXPECT_GT(differ, 45);
  // The directions cover the circle: all four quadrants among 50 disks.
  int quadrants[4] = {};
  for (std::size_t i = 0; i < s.size(); ++i) ++quadrants[(s.x[i] < 0) + 2 * (s.y[i] < 0)];
  for (const int q : quadrants) EXPECT_GT(q, 3);
  EXPECT_EQ(perturbation_direction(11, 3).x, s.x[3]);
}

TEST(Perturbation, RemovedDisksDrawNothing) {
  ParticleState s;
  s.resize(3);
  s.alive[0] = 0;
  ParticleState all;
  all.resize(3);
  perturb_particles(Perturbation{1.0, 4}, s);
  perturb_particles(Perturbation{1.0, 4}, all);
  EXPECT_EQ(s.x[0], 0.0);
  EXPECT_EQ(s.x[1], all.x[0]) << "the first mobile disk gets the first direction";
}

}  // namespace
}  // namespace debrisbox
