// The advice of `debrisbox verify` (src/app/verify/verify_study.h, src/app/verify/verify_advice.h): the largest Δt and softest
// Kn within the criterion (every smaller step and stiffer Kn passing too), verify.json read back to the same
// text, and a scene's family found by its name.
#include "app/verify/verify_advice.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

namespace debrisbox {
namespace {

VariantVerdict verdict(const char* name, double dt_factor, double kn_factor, bool within, bool strict, double speedup) {
  VariantVerdict v;
  v.name = name;
  v.dt_factor = dt_factor;
  v.kn_factor = kn_factor;
  v.dt = 2.5e-4 * dt_factor;
  v.within = within;
  v.strictly_within = strict;
  v.speedup = speedup;
  v.status = 0;
  return v;
}

TEST(VerifyAdvice, TheLargestStepCountsOnlyWhenEverySmallerOnePasses) {
  const std::vector<VariantVerdict> v = {
      verdict("reference", 1, 1, true, true, 1.0),     verdict("dt_x0.5", 0.5, 1, false, false, 0.5),
      verdict("dt_x2", 2, 1, true, false, 1.9),        verdict("dt_x4", 4, 1, false, false, 3.5),
      verdict("dt_x3.77", 3.77, 1, true, false, 3.4),  verdict("kn_x0.3", 1.826, 0.3, true, true, 1.7),
      verdict("kn_x0.1", 3.162, 0.1, true, false, 2.9)};
  const SceneAdvice a = advise(v, 2.5e-4);
  EXPECT_EQ(a.dt_factor, 3.77) << "x2 and x3.77 pass; x4 fails after them";
  EXPECT_DOUBLE_EQ(a.dt, 2.5e-4 * 3.77);
  EXPECT_EQ(a.dt_speedup, 3.4);
  EXPECT_EQ(a.kn_factor, 0.1);
  EXPECT_EQ(a.kn_speedup, 2.9);
  EXPECT_EQ(a.strict_dt_factor, 1.0);
  EXPECT_EQ(a.strict_kn_factor, 0.3);

  std::vector<VariantVerdict> w = v;
  w[2].within = false;  // x2 fails: x3.77 no longer counts
  w[5].within = false;  // Kn x0.3 fails: x0.1 no longer counts
  const SceneAdvice b = advise(w, 2.5e-4);
  EXPECT_EQ(b.dt_factor, 1.0);
  EXPECT_EQ(b.dt, 2.5e-4);
  EXPECT_EQ(b.kn_factor, 1.0);
}

VerifyResult sample_result() {
  VerifyResult r;
  r.version = "0.3.0";
  r.mode = "quick";
  r.displacement = 1e-9;
  r.criterion = criterion_text();
  FamilyAdvice f;
  f.name = "debris_flow";
  f.file = "scenes/debris_flow.json";
  f.dt = 2.5e-4;
  f.allowed_dt = 9.43e-4;
  f.seeds = 16;
  f.perturbations = 16;
  f.advice.dt_factor = 2;
  f.advice.dt = 5e-4;
  f.advice.dt_speedup = 1.93;
  f.advice.kn_factor = 0.3;
  f.advice.kn_dt = 4.56e-4;
  f.advice.kn_speedup = std::numeric_limits<double>::quiet_NaN();
  VariantSummary ref{"reference", 2.5e-4, 1, 1, 0, 5.6, 1, 0, "", 0.001, 0.41, true, true};
  VariantSummary kn{"kn_x0.1", 7.9e-4, 3.16, 0.1, 3, 2.0, 2.8, 0, "", 0, 0, false, false};
  kn.largest_seed_error = std::numeric_limits<double>::infinity();
  f.variants = {ref, kn};
  r.families.push_back(f);
  FamilyAdvice g = f;
  g.name = "debris";
  r.families.push_back(g);
  return r;
}

TEST(VerifyAdvice, VerifyJsonReadsBackToTheSameText) {
  const VerifyResult r = sample_result();
  const std::string text = verify_json(r);
  const VerifyResult back = parse_verify_json(text, "verify.json");
  EXPECT_EQ(verify_json(back), text);
  ASSERT_EQ(back.families.size(), 2u);
  const FamilyAdvice& f = back.families[0];
  EXPECT_EQ(f.name, "debris_flow");
  EXPECT_EQ(f.seeds, 16u);
  EXPECT_EQ(f.advice.dt_factor, 2.0);
  EXPECT_EQ(f.advice.kn_dt, 4.56e-4);
  EXPECT_TRUE(std::isnan(f.advice.kn_speedup)) << "NaN is written as null and read back as NaN";
  ASSERT_EQ(f.variants.size(), 2u);
  EXPECT_EQ(f.variants[1].status, 3);
  EXPECT_TRUE(std::isnan(f.variants[1].largest_seed_error)) << "an infinite error is not JSON: null";
  EXPECT_TRUE(f.variants[0].within);
  EXPECT_EQ(back.displacement, 1e-9);
  EXPECT_THROW(parse_verify_json("{\"families\": 3}", "x.json"), std::runtime_error);
  EXPECT_THROW(parse_verify_json("not json", "x.json"), std::runtime_error);
}

TEST(VerifyAdvice, AScenesFamilyIsItsNameOrTheLongestNameItStartsWith) {
  const VerifyResult r = sample_result();
  ASSERT_NE(find_family(r, "debris_flow"), nullptr);
  EXPECT_EQ(find_family(r, "debris_flow")->name, "debris_flow");
  EXPECT_EQ(find_family(r, "debris_flow_fine")->name, "debris_flow") << "the longest prefix";
  EXPECT_EQ(find_family(r, "debris_slide")->name, "debris");
  EXPECT_EQ(find_family(r, "deposition"), nullptr);
  const std::vector<std::string> lines = advice_lines(r, r.families[0]);
  ASSERT_GE(lines.size(), 3u);
  EXPECT_NE(lines[1].find("dt up to 2 x (0.0005 s)"), std::string::npos) << lines[1];
  EXPECT_NE(lines[1].find("1.9x faster"), std::string::npos) << lines[1];
  EXPECT_NE(lines[2].find("Kn down to 0.3 x"), std::string::npos) << lines[2];
}

}  // namespace
}  // namespace debrisbox
