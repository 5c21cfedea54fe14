// The variants of a scene's study in `debrisbox verify` (src/app/verify/verify_plan.h): the Δt factors up to the largest
// allowed step, Kn scaled with its dashpots and Δt.
#include "app/verify/verify_plan.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>

#include "scene/load_scene.h"

namespace debrisbox {
namespace {

TEST(VerifyPlan, DtFactorsRunFromAHalfToTheLargestAllowed) {
  EXPECT_EQ(dt_factors(3.77, false), (std::vector<double>{0.5, 2.0, 3.77}));
  EXPECT_EQ(dt_factors(8.5, false), (std::vector<double>{0.5, 2.0, 4.0, 8.0})) << "8.5 is within 10 % of 8";
  EXPECT_EQ(dt_factors(10.0, false), (std::vector<double>{0.5, 2.0, 4.0, 8.0, 10.0}));
  EXPECT_EQ(dt_factors(1.5, false), (std::vector<double>{0.5, 1.5}));
  EXPECT_EQ(dt_factors(1.0, false), (std::vector<double>{0.5})) << "a scene at its limit";
  EXPECT_EQ(dt_factors(std::numeric_limits<double>::infinity(), false), (std::vector<double>{0.5, 2, 4, 8, 16}));
  EXPECT_EQ(dt_factors(3.77, true), (std::vector<double>{0.5, 2.0}));
  EXPECT_EQ(dt_factors(1.5, true), (std::vector<double>{0.5, 1.5}));
}

TEST(VerifyPlan, KnIsScaledWithItsDashpotsSoThatTheDampingRatioStays) {
  InteractionClass c;
  c.kn = 9e6, c.ks = 3e6, c.mu = 0.1, c.eta_n = 2000, c.eta_s = 1000;
  const nlohmann::json j = nlohmann::json::parse(scaled_class_json(c, 0.25));
  EXPECT_DOUBLE_EQ(j["kn"].get<double>(), 2.25e6);
  EXPECT_DOUBLE_EQ(j["ks"].get<double>(), 0.75e6);
  EXPECT_DOUBLE_EQ(j["mu"].get<double>(), 0.1);
  EXPECT_DOUBLE_EQ(j["eta_n"].get<double>(), 1000.0) << "eta / (2 sqrt(m Kn)) unchanged: eta times sqrt(0.25)";
  EXPECT_DOUBLE_EQ(j["eta_s"].get<double>(), 500.0);
  c.damping = InteractionClass::Damping::restitution;
  c.restitution = 0.05;
  const nlohmann::json e = nlohmann::json::parse(scaled_class_json(c, 0.25));
  EXPECT_DOUBLE_EQ(e["restitution"].get<double>(), 0.05);
  EXPECT_FALSE(e.contains("eta_n"));
  EXPECT_FALSE(e.contains("rolling_resistance")) << "absent stays absent";
  c.rolling_resistance = 0.1;  // a torque per unit normal force: kept as it is
  EXPECT_DOUBLE_EQ(nlohmann::json::parse(scaled_class_json(c, 0.25))["rolling_resistance"].get<double>(), 0.1);
}

TEST(VerifyPlan, KnVariantsScaleEveryPairLawToo) {
  const Scene s = load_scene_text(R"({"particles": {"list": [{"position": [0, 1], "radius": 0.3, "material": "a"}]},
    "contact": {"particle_particle": {"kn": 9e6, "ks": 3e6, "mu": 0.1, "eta_n": 2e3, "eta_s": 1e3},
                "particle_wall": {"kn": 9e6, "ks": 3e6, "mu": 0.1, "restitution": 0.05},
                "materials": ["a", "b"],
                "pairs": [{"materials": ["b", "a"], "kn": 4e6, "ks": 1e6, "mu": 0.7, "restitution": 0.5}]},
    "time": {"dt": 2.5e-4, "end": 1}})", "v.json");
  const std::vector<VariantSpec> all = study_variants(s, 9.4e-4, true);
  ASSERT_GE(all.size(), 2u);
  const VariantSpec& kn = all[all.size() - 2];  // the last before the other scheme's
  ASSERT_EQ(kn.name, "kn_x0.3");
  ASSERT_EQ(kn.sets.size(), 4u);
  const std::string& set = kn.sets.back();
  ASSERT_EQ(set.rfind("/contact/pairs=", 0), 0u) << set;
  const nlohmann::json pairs = nlohmann::json::parse(set.substr(std::string("/contact/pairs=").size()));
  ASSERT_EQ(pairs.size(), 1u);
  EXPECT_EQ(pairs[0]["materials"], nlohmann::json::parse(R"(["b", "a"])"));
  EXPECT_DOUBLE_EQ(pairs[0]["kn"].get<double>(), 1.2e6);
  EXPECT_DOUBLE_EQ(pairs[0]["ks"].get<double>(), 0.3e6);
  EXPECT_DOUBLE_EQ(pairs[0]["restitution"].get<double>(), 0.5);
  // The variant loads: the scene with its --set values is a valid scene.
  std::vector<Override> overrides;
  for (const std::string& o : kn.sets) overrides.push_back(parse_override(o));
  EXPECT_EQ(load_scene_text(s.canonical_json, "v.json", overrides).pairs[0].law.kn, 1.2e6);
}

TEST(VerifyPlan, VariantsOfAScene) {
  const Scene s = load_scene_text(R"({"particles": {"list": [{"position": [0, 1], "radius": 0.3}]},
    "contact": {"particle_particle": {"kn": 9e6, "ks": 3e6, "mu": 0.1, "eta_n": 2e3, "eta_s": 1e3},
                "particle_wall": {"kn": 9e6, "ks": 3e6, "mu": 0.1, "restitution": 0.05}},
    "time": {"dt": 2.5e-4, "end": 1}})", "v.json");
  const std::vector<VariantSpec> v = study_variants(s, 9.4e-4, false);
  ASSERT_EQ(v.size(), 8u);
  EXPECT_EQ(v[0].name, "dt_x0.5");
  EXPECT_EQ(v[0].sets, (std::vector<std::string>{"/time/dt=0.000125"}));
  EXPECT_EQ(v[1].name, "dt_x2");
  EXPECT_EQ(v[2].name, "dt_x3.76");
  EXPECT_LT(v[2].dt, 9.4e-4) << "the largest allowed step, by a hair below it";
  EXPECT_GT(v[2].dt, 9.4e-4 * (1 - 1e-8));
  EXPECT_EQ(v[3].name, "kn_x0.3");
  EXPECT_DOUBLE_EQ(v[3].dt, 2.5e-4 / std::sqrt(0.3));
  EXPECT_EQ(v[3].kn_factor, 0.3);
  ASSERT_EQ(v[3].sets.size(), 3u);
  EXPECT_EQ(v[3].sets[0].rfind("/contact/particle_particle={", 0), 0u);
  EXPECT_EQ(v[3].sets[1].rfind("/contact/particle_wall={", 0), 0u);
  EXPECT_EQ(v[4].name, "kn_x0.1");
  // The other velocity scheme, at x1, x0.5 and x2 (allowed: 5e-4 <= 9.4e-4); not in the advice.
  EXPECT_EQ(v[5].name, "lagged");
  EXPECT_TRUE(v[5].other_scheme);
  EXPECT_EQ(v[5].sets, (std::vector<std::string>{"/integration/scheme=\"lagged\""}));
  EXPECT_EQ(v[5].dt, 2.5e-4);
  EXPECT_EQ(v[6].name, "lagged_dt_x0.5");
  EXPECT_EQ(v[6].sets, (std::vector<std::string>{"/integration/scheme=\"lagged\"", "/time/dt=0.000125"}));
  EXPECT_EQ(v[7].name, "lagged_dt_x2");
  EXPECT_EQ(v[7].dt, 5e-4);
  for (int k = 0; k < 5; ++k) EXPECT_FALSE(v[k].other_scheme) << v[k].name;
  // Each loads, under the scheme it names.
  std::vector<Override> overrides;
  for (const std::string& o : v[6].sets) overrides.push_back(parse_override(o));
  const Scene lagged = load_scene_text(s.canonical_json, "v.json", overrides);
  EXPECT_EQ(lagged.integration.scheme, VelocityScheme::lagged);
  EXPECT_EQ(lagged.time.dt, 1.25e-4);
  EXPECT_EQ(study_variants(s, 9.4e-4, true).size(), 4u) << "quick: x0.5, x2, Kn x0.3, lagged";
  EXPECT_EQ(study_variants(s, 4e-4, false).back().name, "lagged_dt_x0.5") << "x2 above the allowed step";
  EXPECT_EQ(std::stod(exact_number(0.1 + 0.2)), 0.1 + 0.2);
}

}  // namespace
}  // namespace debrisbox
