// The laws of a scene with materials (sim/model_terms.h, MaterialLaws): each pair's law where it joins its two
// materials, in either order and for disk-disk and disk-wall contacts alike, the default classes elsewhere; the
// step limit of the stiffest law; and the step's look-up, which with laws equal to the defaults must give the
// same state bit for bit as the scene without materials (whose terms have no table at all).
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <utility>

#include "model/scene_particles.h"
#include "scene/load_scene.h"
#include "sim/model_terms.h"
#include "sim/simulation.h"

namespace debrisbox {
namespace {

Scene scene(const std::string& contact) {
  return load_scene_text(R"({
    "particles": {"list": [{"position": [0, 1], "radius": 0.1}]},
    "geometry": {"walls": [{"name": "floor", "points": [[-5, 0], [5, 0]], "element_length": 10}]},
    "contact": )" + contact + R"(,
    "time": {"dt": 1e-5, "end": 1}})",
                         "laws.json");
}

const std::string kDefaults = R"("particle_particle": {"kn": 1e6, "ks": 5e5, "mu": 0.5, "eta_n": 400, "eta_s": 30},
    "particle_wall": {"kn": 2e6, "ks": 1e6, "mu": 0.3, "restitution": 0.5})";

TEST(MaterialLaws, ASceneWithoutPairsHasOnlyItsClasses) {
  const ModelTerms t = ModelTerms::from_scene(scene("{" + kDefaults + R"(, "materials": ["rock"]})"));
  EXPECT_FALSE(t.has_pairs());
  EXPECT_TRUE(t.materials.particle_particle.empty());
  EXPECT_TRUE(t.pairs.empty());
  EXPECT_EQ(&t.pair_law(0, 0), &t.particle_particle);
  EXPECT_EQ(&t.wall_law(0, 0), &t.particle_wall);
  EXPECT_FALSE(t.particle_rolling);
  EXPECT_FALSE(t.wall_rolling);
}

TEST(MaterialLaws, APairActsWhereItJoinsItsMaterialsInEitherOrderAndTheDefaultsElsewhere) {
  const ModelTerms t = ModelTerms::from_scene(scene("{" + kDefaults + R"(, "materials": ["rubber", "rock", "ice"],
      "pairs": [{"materials": ["rubber", "rock"], "kn": 3e6, "ks": 1e6, "mu": 0.9, "restitution": 0.8},
                {"materials": ["ice", "ice"], "kn": 4e6, "ks": 1e6, "mu": 0.05, "eta_n": 10, "eta_s": 5,
                 "rolling_resistance": 0.1}]})"));
  ASSERT_TRUE(t.has_pairs());
  ASSERT_EQ(t.materials.rows, 4u);  // none, rubber, rock, ice
  const MaterialRow none = 0, rubber = 1, rock = 2, ice = 3;
  for (const InteractionLaw* l : {&t.pair_law(rubber, rock), &t.pair_law(rock, rubber), &t.wall_law(rubber, rock),
                                  &t.wall_law(rock, rubber)}) {
    EXPECT_EQ(l->law.kn, 3e6);
    EXPECT_EQ(l->law.mu, 0.9);
    EXPECT_TRUE(l->from_restitution);
  }
  EXPECT_EQ(t.pair_law(ice, ice).law.kn, 4e6);
  EXPECT_EQ(t.pair_law(ice, ice).eta_n, 10.0);
  EXPECT_EQ(t.wall_law(ice, ice).law.mu_r, 0.1);
  // No pair: the default class of the contact's kind, a disk without a material included.
  const std::pair<MaterialRow, MaterialRow> unpaired[] = {{rubber, rubber}, {rubber, ice}, {none, rock}, {rock, none},
                                                          {none, none}};
  for (const auto& [a, b] : unpaired) {
    EXPECT_EQ(t.pair_law(a, b).law.kn, 1e6) << int(a) << "-" << int(b);
    EXPECT_EQ(t.wall_law(a, b).law.kn, 2e6) << int(a) << "-" << int(b);
  }
  EXPECT_TRUE(t.particle_rolling);  // the ice pair's, in both loops
  EXPECT_TRUE(t.wall_rolling);
}

TEST(MaterialLaws, TheStepLimitIsTheStiffestAndMostDampedOfEveryLaw) {
  // Undamped defaults: 2 sqrt(m / 2e6). A pair of Ks 8e6 halves it; its damping lowers it further.
  const std::string undamped = R"("particle_particle": {"kn": 1e6, "ks": 5e5, "mu": 0.5, "eta_n": 0, "eta_s": 0},
      "particle_wall": {"kn": 2e6, "ks": 1e6, "mu": 0.3, "eta_n": 0, "eta_s": 0}, "materials": ["a", "b"])";
  EXPECT_NEAR(step_limit(ModelTerms::from_scene(scene("{" + undamped + "}")), 2.0).critical, 2e-3, 1e-15);
  const StepLimit l = step_limit(ModelTerms::from_scene(scene("{" + undamped + R"(, "pairs": [
      {"materials": ["a", "b"], "kn": 1e6, "ks": 8e6, "mu": 0.5, "eta_n": 0, "eta_s": 0}]})")), 2.0);
  EXPECT_EQ(l.k_max, 8e6);
  EXPECT_NEAR(l.critical, 1e-3, 1e-15);  // 2 sqrt(2 / 8e6)
  const StepLimit d = step_limit(ModelTerms::from_scene(scene("{" + undamped + R"(, "pairs": [
      {"materials": ["a", "a"], "kn": 1e6, "ks": 5e5, "mu": 0.5, "restitution": 0.5}]})")), 2.0);
  EXPECT_NEAR(d.zeta_max, 0.2154537619662468, 1e-15);  // e = 0.5
  EXPECT_NEAR(d.critical, 2e-3 * (std::sqrt(1.0 + 4.0 * d.zeta_max * d.zeta_max) - 2.0 * d.zeta_max), 1e-15);
}

// 82 disks poured into a box with water, rolling resistance and a wall probe, once with no materials and once
// with every disk and wall given one and pairs whose laws are the defaults: the look-up path must reproduce the
// class path bit for bit, forces, histories and energy ledger alike.
std::string box(const std::string& materials, const std::string& pairs, const std::string& disks,
                const std::string& walls) {
  const std::string pp = R"({"kn": 2e6, "ks": 7e5, "mu": 0.4, "eta_n": 300, "eta_s": 100, "rolling_resistance": 0.05})";
  const std::string pw = R"({"kn": 3e6, "ks": 1e6, "mu": 0.6, "restitution": 0.3})";
  return R"({
    "particles": {"generator": {"region": {"min": [0.1, 0.1], "max": [3.9, 5]}, "count": 80, "median_radius": 0.15,
                  "sigma": 0.2, "min_radius": 0.1, "max_radius": 0.2, "seed": 7, "velocity": [1, 0], )" + disks + R"(
                  "boulders": {"count": 2, "radius": 0.3}}},
    "geometry": {"walls": [{"name": "box", "points": [[0, 6], [0, 0], [4, 0], [4, 6]], "element_length": 0.5,
                            "solid_side": "right", )" + walls + R"( "record_forces": true}]},
    "contact": {"particle_particle": )" + pp + R"(, "particle_wall": )" + pw + materials +
         (pairs.empty() ? "" : R"(, "pairs": [{"materials": ["sand", "sand"], )" + pp.substr(1) + R"(,
                                              {"materials": ["sand", "steel"], )" + pw.substr(1) + "]") + R"(},
    "water": {"density": 1000, "drag_coefficients": [{"cd": 0.7}], "gap": 0.01},
    "time": {"dt": 1e-4, "end": 1}})";
}

TEST(MaterialLaws, PairsEqualToTheDefaultsGiveTheSameStateBitForBit) {
  const Scene plain = load_scene_text(box("", "", "", ""), "plain.json");
  const Scene tagged = load_scene_text(box(R"(, "materials": ["sand", "steel"])", "pairs", R"("material": "sand",)",
                                           R"("material": "steel",)"),
                                       "tagged.json");
  ASSERT_FALSE(ModelTerms::from_scene(plain).has_pairs());
  ASSERT_TRUE(ModelTerms::from_scene(tagged).has_pairs());
  auto a = make_simulation(plain, initial_state(plain));
  auto b = make_simulation(tagged, initial_state(tagged));
  a->begin_ledger();
  b->begin_ledger();
  for (int k = 0; k < 10000; ++k) {
    a->step();
    b->step();
  }
  const ParticleState &sa = a->state(), &sb = b->state();
  EXPECT_EQ(sa.x, sb.x);
  EXPECT_EQ(sa.y, sb.y);
  EXPECT_EQ(sa.vx, sb.vx);
  EXPECT_EQ(sa.vy, sb.vy);
  EXPECT_EQ(sa.omega, sb.omega);
  EXPECT_EQ(a->segment_force_x(), b->segment_force_x());
  const EnergyLedger la = a->ledger(), lb = b->ledger();
  EXPECT_EQ(la.friction, lb.friction);
  EXPECT_EQ(la.normal_damping, lb.normal_damping);
  EXPECT_EQ(la.rolling_resistance, lb.rolling_resistance);
  EXPECT_EQ(la.drag, lb.drag);
  EXPECT_EQ(a->measure_contacts().elastic_energy, b->measure_contacts().elastic_energy);
  EXPECT_GT(a->measure_contacts().touching, 40);  // the pour has landed in a heap: contacts were exercised
  EXPECT_GT(la.rolling_resistance, 0.0);
}

}  // namespace
}  // namespace debrisbox
