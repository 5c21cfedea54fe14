// particles.overlaps (docs/scene-format.md): "refuse" (the default) refuses any overlap between listed disks;
// "accept" loads a heap whose overlaps stay within min(/watchdog/max_overlap_ratio, 1.9) of the smaller radius.
// The default never changes a scene's hash, given or not. list_overlaps() (src/scene/list_overlap.h) against a
// brute-force O(n^2) scan of a random heap.
#include "scene/list_overlap.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/chain/scene_plan.h"
#include "common/scene_error.h"
#include "scene/load_scene.h"

namespace debrisbox {
namespace {

namespace fs = std::filesystem;

::testing::AssertionResult contains(const std::string& text, const std::string& part) {
  if (text.find(part) != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "\"" << text << "\"\n    does not contain \"" << part << "\"";
}
#define EXPECT_CONTAINS(text, part) EXPECT_TRUE(contains((text), (part)))

// A scene around `list` (a JSON array) with `extra` members of "particles" and `watchdog` members.
std::string scene(const std::string& list, const std::string& extra = "", const std::string& watchdog = "") {
  return R"({"particles": {"list": )" + list + extra + R"(},
    "contact": {"particle_particle": {"kn": 1e6, "ks": 5e5, "mu": 0.5, "restitution": 0.5}},
    "watchdog": {)" + watchdog + R"(},
    "time": {"dt": 1e-4, "end": 1}})";
}

// #0 and #1 (r = 0.3 m) 0.5 m apart: overlap 0.1 m = 1/3 of the radius. #2 touches #1 exactly.
const char* const kPair =
    R"([{"position": [0, 1], "radius": 0.3}, {"position": [0.5, 1], "radius": 0.3},
        {"position": [0.5, 1.5], "radius": 0.2}])";

SceneError load_error(const std::string& text) {
  try {
    load_scene_text(text, "heap.json");
  } catch (const SceneError& e) {
    return e;
  }
  ADD_FAILURE() << "expected a SceneError, the scene loaded";
  return SceneError("", "<no error>", "", "");
}

// A small heap: a fixed bed of 8 overlapping disks (r 0.3 m, 0.5 m apart), a row of 7 sunk into it (by up to
// half a radius) and 6 above in the gaps; neighbours in the rows overlap by 5 % of a radius.
std::string heap_list() {
  std::string out = "[";
  char b[160];
  const auto add = [&](double x, double y, double r, bool fixed) {
    std::snprintf(b, sizeof b, R"(%s{"position": [%.17g, %.17g], "radius": %g%s})", out.size() > 1 ? ", " : "", x, y, r,
                  fixed ? R"(, "fixed": true)" : "");
    out += b;
  };
  for (int i = 0; i < 8; ++i) add(0.5 * i, 0.0, 0.3, true);
  const double d = 0.585;  // centre distance of touching-minus-5 % pairs: 0.6 - 0.015
  const double h = std::sqrt(d * d - 0.25 * d * d);
  for (int row = 1; row <= 2; ++row) {
    for (int i = 0; i < 8 - row; ++i) add(0.25 + 0.5 * d * (row - 1) + d * i, 0.45 + h * (row - 1), 0.3, false);
  }
  return out + "]";
}

// ---- the loader ----------------------------------------------------------------------------------

TEST(OverlapPolicy, DefaultRefusesAnOverlapNamingBothDisks) {
  const SceneError e = load_error(scene(kPair));
  EXPECT_EQ(e.json_path(), "/particles/list/1");
  EXPECT_EQ(e.expected(), "a disk that does not overlap any other listed disk");
  EXPECT_EQ(e.found(), "overlap with /particles/list/0 by 0.1 m (centre distance 0.5 m, radii 0.3 + 0.3 m)");
  // "refuse" written out is the same policy.
  const SceneError given = load_error(scene(kPair, R"(, "overlaps": "refuse")"));
  EXPECT_EQ(given.json_path(), e.json_path());
  EXPECT_EQ(given.found(), e.found());
}

TEST(OverlapPolicy, AcceptLoadsASmallOverlappingHeap) {
  const std::string list = heap_list();
  ASSERT_THROW(load_scene_text(scene(list), "heap.json"), SceneError) << "the heap does overlap";
  const Scene s = load_scene_text(scene(list, R"(, "overlaps": "accept")"), "heap.json");
  EXPECT_EQ(s.particles.overlaps, OverlapPolicy::accept);
  EXPECT_EQ(s.particles.list.size(), 8u + 7u + 6u);
  const ListOverlaps o = list_overlaps(s.particles.list);
  EXPECT_FALSE(o.beyond_limit);
  EXPECT_GT(o.pairs, 20u);
  EXPECT_LT(o.largest_ratio, 0.8);  // within the default watchdog limit
  EXPECT_EQ(nlohmann::json::parse(s.canonical_json).at("particles").at("overlaps"), "accept");
}

TEST(OverlapPolicy, AcceptRefusesAnOverlapAboveTheWatchdogLimitNamingBothDisks) {
  const SceneError e = load_error(scene(kPair, R"(, "overlaps": "accept")", R"("max_overlap_ratio": 0.3)"));
  EXPECT_EQ(e.json_path(), "/particles/list/1");
  EXPECT_EQ(e.expected(), "an overlap with any other listed disk of at most 0.3 of the smaller radius "
                          "(/watchdog/max_overlap_ratio: the watchdog would stop the run at its first check)");
  EXPECT_EQ(e.found(), "overlap with /particles/list/0 by 0.1 m = 0.333333 of the smaller radius (centre distance 0.5 m, "
                       "radii 0.3 + 0.3 m)");
  // At 0.34 the same pair loads.
  EXPECT_NO_THROW(load_scene_text(scene(kPair, R"(, "overlaps": "accept")", R"("max_overlap_ratio": 0.34)"), "heap.json"));
}

TEST(OverlapPolicy, AcceptNeverLetsInMoreThanOnePointNineOfTheSmallerRadius) {
  // max_overlap_ratio 2 (its largest value) would allow centres 0.01 m apart; 1.9 is the cap.
  const std::string close = R"([{"position": [0, 1], "radius": 0.3}, {"position": [0.01, 1], "radius": 0.3}])";
  const SceneError e = load_error(scene(close, R"(, "overlaps": "accept")", R"("max_overlap_ratio": 2)"));
  EXPECT_EQ(e.json_path(), "/particles/list/1");
  EXPECT_EQ(e.expected(), "an overlap with any other listed disk of at most 1.9 of the smaller radius "
                          "(closer centres leave the contact normal undefined)");
  EXPECT_CONTAINS(e.found(), "overlap with /particles/list/0 by 0.59 m = 1.96667 of the smaller radius");
}

TEST(OverlapPolicy, LargestOverlapOfTheFirstOffendingDiskIsNamed) {
  // #2 overlaps #0 by 0.35 of the radius and #1 by 0.5: both above 0.3, the larger one is reported.
  const std::string list = R"([{"position": [0, 0], "radius": 0.2}, {"position": [1, 0], "radius": 0.2},
                               {"position": [0.5, 0], "radius": 0.37}])";
  const SceneError e = load_error(scene(list, R"(, "overlaps": "accept")", R"("max_overlap_ratio": 0.3)"));
  EXPECT_EQ(e.json_path(), "/particles/list/2");
  EXPECT_CONTAINS(e.found(), "overlap with /particles/list/0 by 0.07 m = 0.35 of the smaller radius");
}

TEST(OverlapPolicy, AnythingElseIsRefusedAtTheField) {
  for (const char* bad : {R"("Accept")", R"("allow")", R"("")"}) {
    SCOPED_TRACE(bad);
    const SceneError e = load_error(scene(kPair, std::string(R"(, "overlaps": )") + bad));
    EXPECT_EQ(e.json_path(), "/particles/overlaps");
    EXPECT_EQ(e.expected(),
              "\"refuse\" (listed disks must not overlap) or \"accept\" (overlaps up to /watchdog/max_overlap_ratio)");
    EXPECT_EQ(e.found(), bad);
  }
  const SceneError n = load_error(scene(kPair, R"(, "overlaps": true)"));
  EXPECT_EQ(n.json_path(), "/particles/overlaps");
  EXPECT_EQ(n.expected(), "a string");
}

// ---- the hash ------------------------------------------------------------------------------------

fs::path temp_dir() {
  static const fs::path dir = [] {
    fs::path d = fs::path(::testing::TempDir()) / ("debrisbox_overlap_policy_" + std::to_string(::getpid()));
    fs::remove_all(d);
    fs::create_directories(d);
    return d;
  }();
  return dir;
}

std::string plan_hash(const std::string& text) {
  const fs::path file = temp_dir() / "same_name.json";  // the name is part of the scene, so keep it
  std::ofstream(file) << text;
  return plan_scene(file.string(), {}).hash();
}

TEST(OverlapPolicy, RefuseGivenOrNotGivesTheSameSceneHash) {
  const std::string apart = R"([{"position": [0, 1], "radius": 0.3}, {"position": [0.7, 1], "radius": 0.3}])";
  const Scene absent = load_scene_text(scene(apart), "same_name.json");
  const Scene given = load_scene_text(scene(apart, R"(, "overlaps": "refuse")"), "same_name.json");
  EXPECT_EQ(absent.particles.overlaps, OverlapPolicy::refuse);
  EXPECT_EQ(given.particles.overlaps, OverlapPolicy::refuse);
  EXPECT_EQ(given.identity_json, absent.identity_json);
  EXPECT_EQ(given.canonical_json, absent.canonical_json);
  EXPECT_FALSE(nlohmann::json::parse(absent.canonical_json).at("particles").contains("overlaps"));
  // What the run, its checkpoints and its cache are keyed by (summary.json's scene.hash).
  const std::string h = plan_hash(scene(apart));
  EXPECT_EQ(h.size(), 16u);
  EXPECT_EQ(plan_hash(scene(apart, R"(, "overlaps": "refuse")")), h);
  // "accept" is a different scene (its hash differs), even where nothing overlaps.
  EXPECT_NE(plan_hash(scene(apart, R"(, "overlaps": "accept")")), h);
}

// ---- list_overlaps against brute force -----------------------------------------------------------

struct Brute {
  std::size_t pairs = 0;
  double sum2 = 0.0;
  double largest_ratio = 0.0;
  std::optional<ListOverlap> largest;
  bool beyond = false;
};

// Every pair k > j in list order, the same arithmetic as the loader; with `limit`, stops at the first disk K
// that has a pair above it (its largest such pair), counting only the disks before K.
Brute brute(const std::vector<ParticleSpec>& ps, double limit = std::numeric_limits<double>::infinity()) {
  Brute b;
  for (std::size_t k = 0; k < ps.size(); ++k) {
    Brute mine;
    std::optional<ListOverlap> above;
    double above_ratio = 0.0;
    for (std::size_t j = 0; j < k; ++j) {
      if (ps[k].fixed && ps[j].fixed) continue;
      const double dx = ps[k].position.x - ps[j].position.x, dy = ps[k].position.y - ps[j].position.y;
      const double d = std::sqrt(dx * dx + dy * dy);
      const double overlap = ps[k].radius + ps[j].radius - d;
      if (!(overlap > 0.0)) continue;
      const double ratio = overlap / std::min(ps[k].radius, ps[j].radius);
      if (ratio > limit) {
        if (!above || ratio > above_ratio) above = ListOverlap{k, j, overlap, d}, above_ratio = ratio;
        continue;
      }
      ++mine.pairs;
      mine.sum2 += overlap * overlap;
      if (!mine.largest || ratio > mine.largest_ratio) mine.largest = ListOverlap{k, j, overlap, d}, mine.largest_ratio = ratio;
    }
    if (above) {
      b.largest = above;
      b.largest_ratio = above_ratio;
      b.beyond = true;
      return b;
    }
    b.pairs += mine.pairs;
    b.sum2 += mine.sum2;
    if (mine.largest && (!b.largest || mine.largest_ratio > b.largest_ratio)) {
      b.largest = mine.largest;
      b.largest_ratio = mine.largest_ratio;
    }
  }
  return b;
}

// 600 disks of radii 0.05 .. 1 m (several grid levels) dropped at random into a 12 m square: many overlaps of
// every size pairing; a fifth of them fixed.
std::vector<ParticleSpec> random_heap(unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> pos(0.0, 12.0), lnr(std::log(0.05), std::log(1.0)), u(0.0, 1.0);
  std::vector<ParticleSpec> ps(600);
  for (ParticleSpec& p : ps) {
    p.position = {pos(rng), pos(rng)};
    p.radius = std::exp(lnr(rng));
    p.fixed = u(rng) < 0.2;
  }
  return ps;
}

void expect_same(const ListOverlaps& o, const Brute& b) {
  EXPECT_EQ(o.pairs, b.pairs);
  EXPECT_NEAR(o.overlap_squared_sum, b.sum2, 1e-12 * b.sum2);  // summed in another order
  EXPECT_EQ(o.beyond_limit, b.beyond);
  ASSERT_EQ(o.largest.has_value(), b.largest.has_value());
  if (!b.largest) return;
  EXPECT_EQ(o.largest_ratio, b.largest_ratio);
  EXPECT_EQ(o.largest->k, b.largest->k);
  EXPECT_EQ(o.largest->j, b.largest->j);
  EXPECT_EQ(o.largest->overlap, b.largest->overlap);
  EXPECT_EQ(o.largest->distance, b.largest->distance);
}

TEST(ListOverlaps, MatchesABruteForceScanOfARandomHeap) {
  for (unsigned seed : {1u, 2u, 3u}) {
    SCOPED_TRACE(seed);
    const std::vector<ParticleSpec> ps = random_heap(seed);
    const Brute b = brute(ps);
    ASSERT_GT(b.pairs, 200u) << "a heap with many overlaps";
    expect_same(list_overlaps(ps), b);
  }
}

TEST(ListOverlaps, IgnoresPairsOfFixedDisks) {
  const std::vector<ParticleSpec> ps = random_heap(4);
  // The heap has overlapping fixed-fixed pairs, so leaving them out is visible in the count.
  std::vector<ParticleSpec> mobile = ps;
  for (ParticleSpec& p : mobile) p.fixed = false;
  ASSERT_GT(brute(mobile).pairs, brute(ps).pairs);
  EXPECT_EQ(list_overlaps(ps).pairs, brute(ps).pairs);
  EXPECT_EQ(list_overlaps(mobile).pairs, brute(mobile).pairs);
  // Two fixed disks on one spot are no overlap; a mobile one there is.
  std::vector<ParticleSpec> two(2);
  two[0].radius = two[1].radius = 0.3;
  two[0].fixed = two[1].fixed = true;
  EXPECT_EQ(list_overlaps(two).pairs, 0u);
  EXPECT_FALSE(list_overlaps(two).largest.has_value());
  two[1].fixed = false;
  two[1].position = {0.3, 0.0};
  const ListOverlaps o = list_overlaps(two);
  EXPECT_EQ(o.pairs, 1u);
  EXPECT_DOUBLE_EQ(o.overlap_squared_sum, 0.09);
  EXPECT_DOUBLE_EQ(o.largest_ratio, 1.0);
}

TEST(ListOverlaps, StopsAtTheFirstDiskAboveTheLimit) {
  for (unsigned seed : {5u, 6u}) {
    SCOPED_TRACE(seed);
    const std::vector<ParticleSpec> ps = random_heap(seed);
    for (double limit : {0.5, 1.0, 1.9}) {
      SCOPED_TRACE(limit);
      const Brute b = brute(ps, limit);
      ASSERT_TRUE(b.beyond) << "the random heap has a pair above every limit tried";
      expect_same(list_overlaps(ps, limit), b);
    }
  }
}

TEST(ListOverlaps, TouchingIsNoOverlapAndTiesKeepTheEarliestPair) {
  // A row of equal disks (r 0.25 m), each overlapping its neighbour by the same 0.125 m (spacing 0.375 m, exact
  // in binary): three pairs of ratio 0.5; the first, (1, 0), is the largest.
  std::vector<ParticleSpec> row(4);
  for (std::size_t i = 0; i < row.size(); ++i) {
    row[i].position = {0.375 * static_cast<double>(i), 0.0};
    row[i].radius = 0.25;
  }
  ListOverlaps o = list_overlaps(row);
  EXPECT_EQ(o.pairs, 3u);
  EXPECT_EQ(o.overlap_squared_sum, 3 * 0.125 * 0.125);
  EXPECT_EQ(o.largest_ratio, 0.5);
  ASSERT_TRUE(o.largest.has_value());
  EXPECT_EQ(o.largest->k, 1u);
  EXPECT_EQ(o.largest->j, 0u);
  // A disk overlapping two earlier ones equally: the earlier of the two is named.
  std::vector<ParticleSpec> fork(3);
  fork[0].position = {-0.375, 0.0};
  fork[1].position = {0.375, 0.0};
  for (ParticleSpec& p : fork) p.radius = 0.25;
  o = list_overlaps(fork);
  EXPECT_EQ(o.pairs, 2u);
  ASSERT_TRUE(o.largest.has_value());
  EXPECT_EQ(o.largest->k, 2u);
  EXPECT_EQ(o.largest->j, 0u);
  // 0.5 m apart: touching, no pair.
  for (std::size_t i = 0; i < row.size(); ++i) row[i].position.x = 0.5 * static_cast<double>(i);
  o = list_overlaps(row);
  EXPECT_EQ(o.pairs, 0u);
  EXPECT_EQ(o.overlap_squared_sum, 0.0);
  EXPECT_FALSE(o.largest.has_value());
}

}  // namespace
}  // namespace debrisbox
