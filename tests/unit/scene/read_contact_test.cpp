// The contact block (src/scene/read_contact.h): its two default classes read directly (the damping models, the
// particle-wall default and what it writes into the effective JSON), then materials and pair laws in a scene
// (contact.materials, contact.pairs, and the `material` of list entries, the generator, its boulders and walls):
// what the loader resolves, and what it refuses, each at its JSON path with the declared names and the nearest
// one suggested.
#include "scene/read_contact.h"

#include <gtest/gtest.h>

#include <string>

#include <nlohmann/json.hpp>

#include "common/scene_error.h"
#include "scene/load_scene.h"
#include "unit/support/expect.h"

namespace debrisbox {
namespace {

using test_support::scene_error_of;

// ---- read_contact, read_material_names and read_material on a JSON tree ---------------------------

// The contact block `contact` read into `s` (whose walls say whether particle_wall is required); the effective
// JSON it writes lands in `out`.
void read_contact_json(const std::string& contact, Scene& s, nlohmann::json& out) {
  static const std::string file = "c.json";
  const nlohmann::json in = nlohmann::json::parse(R"({"contact": )" + contact + "}");
  JsonReader root(in, file, "", &out);
  root.expect_object({"contact"});
  read_contact(root, s);
}

TEST(ReadContact, EachClassHasExactlyOneDampingModel) {
  Scene s;
  nlohmann::json out;
  read_contact_json(R"({"particle_particle": {"kn": 1e6, "ks": 5e5, "mu": 0.5, "eta_n": 40, "eta_s": 3},
                        "particle_wall": {"kn": 2e6, "ks": 0, "mu": 0, "restitution": 1, "rolling_resistance": 1}})",
                    s, out);
  EXPECT_EQ(s.particle_particle.damping, InteractionClass::Damping::coefficients);
  EXPECT_EQ(s.particle_particle.eta_n, 40.0);
  EXPECT_EQ(s.particle_particle.eta_s, 3.0);
  EXPECT_EQ(s.particle_particle.rolling_resistance, 0.0) << "absent: the paper's law";
  EXPECT_EQ(s.particle_wall.damping, InteractionClass::Damping::restitution);
  EXPECT_EQ(s.particle_wall.restitution, 1.0) << "(0, 1] includes 1";
  EXPECT_EQ(s.particle_wall.rolling_resistance, 1.0) << "[0, 1] includes 1";
  const auto refusal = [](const std::string& pp) {
    Scene scene;
    nlohmann::json o;
    return scene_error_of([&] { read_contact_json(R"({"particle_particle": )" + pp + "}", scene, o); });
  };
  const SceneError neither = refusal(R"({"kn": 1e6, "ks": 5e5, "mu": 0.5})");
  EXPECT_EQ(neither.json_path(), "/contact/particle_particle");
  EXPECT_EQ(neither.found(), "neither");
  EXPECT_EQ(refusal(R"({"kn": 1e6, "ks": 5e5, "mu": 0.5, "eta_n": 1})").json_path(), "/contact/particle_particle/eta_s")
      << "eta_n without eta_s";
  EXPECT_EQ(refusal(R"({"kn": 1e6, "ks": 5e5, "mu": 0.5, "restitution": 0})").json_path(),
            "/contact/particle_particle/restitution");
  EXPECT_EQ(refusal(R"({"kn": 0, "ks": 5e5, "mu": 0.5, "restitution": 0.5})").json_path(), "/contact/particle_particle/kn");
  EXPECT_EQ(refusal(R"({"kn": 1e6, "ks": 5e5, "mu": 0.5, "restitution": 0.5, "rolling_resistance": 1.5})").json_path(),
            "/contact/particle_particle/rolling_resistance");
}

TEST(ReadContact, WithoutWallsParticleWallIsACopyOfParticleParticleWrittenOut) {
  Scene s;
  nlohmann::json out;
  read_contact_json(R"({"particle_particle": {"kn": 1e6, "ks": 5e5, "mu": 0.5, "restitution": 0.5}})", s, out);
  EXPECT_EQ(s.particle_wall.kn, 1e6);
  EXPECT_EQ(s.particle_wall.restitution, 0.5);
  EXPECT_EQ(out["contact"]["particle_wall"],
            nlohmann::json::parse(R"({"kn": 1e6, "ks": 5e5, "mu": 0.5, "rolling_resistance": 0, "restitution": 0.5})"));
  EXPECT_EQ(out["contact"]["particle_wall"], out["contact"]["particle_particle"]) << "the defaults filled in alike";
  Scene walled;
  walled.walls.push_back(Wall{});
  nlohmann::json o;
  const SceneError e = scene_error_of(
      [&] { read_contact_json(R"({"particle_particle": {"kn": 1e6, "ks": 5e5, "mu": 0.5, "restitution": 0.5}})", walled, o); });
  EXPECT_EQ(e.json_path(), "/contact/particle_wall");
  EXPECT_CONTAINS(e.expected(), "(required because the scene has walls)");
}

TEST(ReadContact, MaterialNamesAreReadAheadAndAMaterialIsItsRow) {
  const std::string file = "m.json";
  EXPECT_TRUE(read_material_names(nlohmann::json::parse(R"({"time": {}})"), file).empty()) << "no contact block";
  EXPECT_TRUE(read_material_names(nlohmann::json::parse(R"({"contact": 3})"), file).empty()) << "read_contact says why";
  EXPECT_TRUE(read_material_names(nlohmann::json::parse(R"({"contact": {}})"), file).empty());
  const std::vector<std::string> names =
      read_material_names(nlohmann::json::parse(R"({"contact": {"materials": ["sand", "steel"]}})"), file);
  EXPECT_EQ(names, (std::vector<std::string>{"sand", "steel"}));
  const SceneError bad = scene_error_of(
      [&] { read_material_names(nlohmann::json::parse(R"({"contact": {"materials": ["sand", "sand"]}})"), file); });
  EXPECT_EQ(bad.file(), "m.json");
  EXPECT_EQ(bad.json_path(), "/contact/materials/1");

  const nlohmann::json disk = nlohmann::json::parse(R"({"material": "steel"})"), plain = nlohmann::json::object();
  JsonReader with(disk, file, "/particles/list/0"), without(plain, file, "/particles/list/1");
  with.expect_object({"material"});
  without.expect_object({"material"});
  EXPECT_EQ(read_material(with, names), 2);
  EXPECT_EQ(read_material(without, names), 0) << "absent: the default classes";
  EXPECT_EQ(scene_error_of([&] { read_material(with, {"sand"}); }).json_path(), "/particles/list/0/material");
}

// ---- through the loader -----------------------------------------------------------------------------

const std::string kClass = R"({"kn": 1e6, "ks": 5e5, "mu": 0.5, "restitution": 0.5})";

// A scene with two listed disks, a generator with boulders and a floor, each given `material` text (a JSON
// member ending in a comma, or nothing), and `contact_extra` inside the contact block.
std::string scene(const std::string& contact_extra, const std::string& disk_material = "",
                  const std::string& wall_material = "", const std::string& generator_material = "",
                  const std::string& boulder_material = "") {
  return R"({
    "particles": {"list": [{"position": [0, 1], "radius": 0.3, )" + disk_material + R"( "fixed": true},
                           {"position": [2, 1], "radius": 0.3}],
                  "generator": {"region": {"min": [-5, 3], "max": [5, 6]}, "count": 10, "median_radius": 0.2,
                                "sigma": 0.1, "min_radius": 0.15, "max_radius": 0.25, )" + generator_material + R"(
                                "boulders": {"count": 1, )" + boulder_material + R"( "radius": 0.5}}},
    "geometry": {"walls": [{"name": "floor", )" + wall_material + R"( "points": [[-6, 0], [6, 0]]}]},
    "contact": {"particle_particle": )" + kClass + R"(, "particle_wall": )" + kClass + contact_extra + R"(},
    "time": {"dt": 1e-4, "end": 1}})";
}

SceneError load_error(const std::string& text) {
  try {
    load_scene_text(text, "bad.json");
  } catch (const SceneError& e) {
    return e;
  }
  ADD_FAILURE() << "expected a SceneError, the scene loaded";
  return SceneError("", "<no error>", "", "");
}

const std::string kTwoMaterials = R"(, "materials": ["rubber", "rock"])";
const std::string kPair = R"(, "pairs": [{"materials": ["rubber", "rock"], "kn": 2e6, "ks": 1e6, "mu": 0.8,
                                         "restitution": 0.9, "rolling_resistance": 0.05}])";

TEST(SceneMaterials, EveryCarrierGetsTheRowOfItsDeclaredName) {
  const Scene s = load_scene_text(scene(kTwoMaterials + kPair, R"("material": "rock",)", R"("material": "rock",)",
                                        R"("material": "rubber",)", R"("material": "rock",)"),
                                  "ok.json");
  ASSERT_EQ(s.materials, (std::vector<std::string>{"rubber", "rock"}));
  EXPECT_EQ(s.particles.list[0].material, 2);  // rock
  EXPECT_EQ(s.particles.list[1].material, 0);  // none: the defaults
  EXPECT_EQ(s.particles.generator->material, 1);
  EXPECT_EQ(s.particles.generator->boulder_material, 2);
  EXPECT_EQ(s.walls[0].material, 2);
  ASSERT_EQ(s.pairs.size(), 1u);
  EXPECT_EQ(s.pairs[0].a, 1);
  EXPECT_EQ(s.pairs[0].b, 2);
  EXPECT_EQ(s.pairs[0].law.kn, 2e6);
  EXPECT_EQ(s.pairs[0].law.mu, 0.8);
  EXPECT_EQ(s.pairs[0].law.damping, InteractionClass::Damping::restitution);
  EXPECT_EQ(s.pairs[0].law.restitution, 0.9);
  EXPECT_EQ(s.pairs[0].law.rolling_resistance, 0.05);
  // The effective JSON holds them as written, and loads again to the same scene.
  const nlohmann::json c = nlohmann::json::parse(s.canonical_json);
  EXPECT_EQ(c["contact"]["materials"], nlohmann::json::parse(R"(["rubber", "rock"])"));
  EXPECT_EQ(c["contact"]["pairs"][0]["materials"], nlohmann::json::parse(R"(["rubber", "rock"])"));
  EXPECT_EQ(c["geometry"]["walls"][0]["material"], "rock");
  EXPECT_EQ(load_scene_text(s.canonical_json, "ok.json").canonical_json, s.canonical_json);
}

TEST(SceneMaterials, ASceneWithoutThemWritesNothingOfThemSoItsHashIsUnchanged) {
  const Scene s = load_scene_text(scene(""), "plain.json");
  EXPECT_TRUE(s.materials.empty());
  EXPECT_TRUE(s.pairs.empty());
  const nlohmann::json id = nlohmann::json::parse(s.identity_json);
  EXPECT_FALSE(id["contact"].contains("materials"));
  EXPECT_FALSE(id["contact"].contains("pairs"));
  for (const nlohmann::json* o : {&id["particles"]["list"][0], &id["particles"]["generator"],
                                  &id["particles"]["generator"]["boulders"], &id["geometry"]["walls"][0]}) {
    EXPECT_FALSE(o->contains("material")) << o->dump();
  }
}

TEST(SceneMaterials, AParticlesUnknownMaterialIsRefusedWithTheNearestDeclaredOne) {
  const SceneError e = load_error(scene(kTwoMaterials, R"("material": "rubbr",)"));
  EXPECT_EQ(e.json_path(), "/particles/list/0/material");
  EXPECT_EQ(e.expected(), R"(a material declared in /contact/materials ("rubber", "rock"))");
  EXPECT_EQ(e.found(), R"("rubbr" (did you mean "rubber"?))");
}

TEST(SceneMaterials, TheGeneratorsBouldersAndWallsNamesAreCheckedAtTheirPaths) {
  EXPECT_EQ(load_error(scene(kTwoMaterials, "", "", R"("material": "Rock",)")).json_path(), "/particles/generator/material");
  EXPECT_EQ(load_error(scene(kTwoMaterials, "", "", "", R"("material": "granite",)")).json_path(),
            "/particles/generator/boulders/material");
  const SceneError wall = load_error(scene(kTwoMaterials, "", R"("material": "rocks",)"));
  EXPECT_EQ(wall.json_path(), "/geometry/walls/0/material");
  EXPECT_EQ(wall.found(), R"("rocks" (did you mean "rock"?))");
}

TEST(SceneMaterials, ANameInAPlainSceneSaysThatNoneIsDeclared) {
  const SceneError e = load_error(scene("", R"("material": "rock",)"));
  EXPECT_EQ(e.json_path(), "/particles/list/0/material");
  EXPECT_EQ(e.expected(), "a material declared in /contact/materials (the scene declares none)");
  EXPECT_EQ(e.found(), R"("rock")");
}

TEST(SceneMaterials, APairNamingAnUndeclaredMaterialIsRefusedAtThatName) {
  const SceneError e = load_error(scene(kTwoMaterials + R"(, "pairs": [{"materials": ["rubber", "granit"],
      "kn": 2e6, "ks": 1e6, "mu": 0.8, "restitution": 0.9}])"));
  EXPECT_EQ(e.json_path(), "/contact/pairs/0/materials/1");
  EXPECT_EQ(e.found(), R"("granit")");  // nothing close enough to suggest
  const SceneError close = load_error(scene(kTwoMaterials + R"(, "pairs": [{"materials": ["rubbers", "rock"],
      "kn": 2e6, "ks": 1e6, "mu": 0.8, "restitution": 0.9}])"));
  EXPECT_EQ(close.json_path(), "/contact/pairs/0/materials/0");
  EXPECT_EQ(close.found(), R"("rubbers" (did you mean "rubber"?))");
}

TEST(SceneMaterials, TwoPairsJoiningTheSameMaterialsInEitherOrderAreRefused) {
  const SceneError e = load_error(scene(kTwoMaterials + R"(, "pairs": [
      {"materials": ["rubber", "rock"], "kn": 2e6, "ks": 1e6, "mu": 0.8, "restitution": 0.9},
      {"materials": ["rubber", "rubber"], "kn": 2e6, "ks": 1e6, "mu": 0.8, "restitution": 0.9},
      {"materials": ["rock", "rubber"], "kn": 3e6, "ks": 1e6, "mu": 0.8, "restitution": 0.5}])"));
  EXPECT_EQ(e.json_path(), "/contact/pairs/2/materials");
  EXPECT_EQ(e.expected(), "a pair of materials no other pair joins (the order of the two does not matter)");
  EXPECT_EQ(e.found(), R"(["rock", "rubber"] (already joined by /contact/pairs/0))");
}

TEST(SceneMaterials, APairWithBothDampingModelsIsRefusedLikeAClass) {
  const SceneError e = load_error(scene(kTwoMaterials + R"(, "pairs": [{"materials": ["rubber", "rock"],
      "kn": 2e6, "ks": 1e6, "mu": 0.8, "restitution": 0.9, "eta_n": 10, "eta_s": 5}])"));
  EXPECT_EQ(e.json_path(), "/contact/pairs/0");
  EXPECT_EQ(e.found(), "both \"eta_n\"/\"eta_s\" and \"restitution\"");
  EXPECT_NE(e.expected().find("exactly one damping model"), std::string::npos) << e.expected();
}

TEST(SceneMaterials, APairNeedsExactlyTwoNamesAndOnlyALawsKeys) {
  const SceneError three = load_error(scene(kTwoMaterials + R"(, "pairs": [{"materials": ["rubber", "rock", "rock"],
      "kn": 2e6, "ks": 1e6, "mu": 0.8, "restitution": 0.9}])"));
  EXPECT_EQ(three.json_path(), "/contact/pairs/0/materials");
  const SceneError typo = load_error(scene(kTwoMaterials + R"(, "pairs": [{"material": ["rubber", "rock"],
      "kn": 2e6, "ks": 1e6, "mu": 0.8, "restitution": 0.9}])"));
  EXPECT_EQ(typo.json_path(), "/contact/pairs/0/material");
  EXPECT_NE(typo.found().find(R"(did you mean "materials"?)"), std::string::npos) << typo.found();
}

TEST(SceneMaterials, DeclaredNamesAreDistinctAndNonEmpty) {
  const SceneError twice = load_error(scene(R"(, "materials": ["rock", "rubber", "rock"])"));
  EXPECT_EQ(twice.json_path(), "/contact/materials/2");
  EXPECT_EQ(twice.found(), R"("rock" (already /contact/materials/0))");
  EXPECT_EQ(load_error(scene(R"(, "materials": [])")).json_path(), "/contact/materials");
  EXPECT_EQ(load_error(scene(R"(, "materials": ["rock", ""])")).json_path(), "/contact/materials/1");
  EXPECT_EQ(load_error(scene(R"(, "materials": "rock")")).json_path(), "/contact/materials");
}

TEST(SceneMaterials, AtMostSixtyFourAreDeclared) {
  std::string names;
  for (int k = 0; k < 65; ++k) names += (k ? ", " : "") + std::string("\"m") + std::to_string(k) + "\"";
  const SceneError e = load_error(scene(R"(, "materials": [)" + names + "]"));
  EXPECT_EQ(e.json_path(), "/contact/materials");
  EXPECT_EQ(e.found(), "65 names");
}

}  // namespace
}  // namespace debrisbox
