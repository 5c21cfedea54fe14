// Scene loader (src/scene/load_scene.h): valid scenes land in the struct, malformed scenes give SceneError with the
// exact JSON path and a message that says what to fix, overrides as the loader applies and validates them, canonical
// JSON. (The JSON reads themselves: json_reader_test.cpp; the override syntax and pointers: scene_json_test.cpp.)
#include "scene/load_scene.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <unistd.h>

#include "common/scene_error.h"

namespace debrisbox {
namespace {

namespace fs = std::filesystem;

// ---- helpers -----------------------------------------------------------------------------------

::testing::AssertionResult contains(const std::string& text, const std::string& part) {
  if (text.find(part) != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "\"" << text << "\"\n    does not contain \"" << part << "\"";
}
#define EXPECT_CONTAINS(text, part) EXPECT_TRUE(contains((text), (part)))

// A fresh directory for this test binary's files.
fs::path temp_dir() {
  static const fs::path dir = [] {
    fs::path d = fs::path(::testing::TempDir()) / ("debrisbox_scene_test_" + std::to_string(::getpid()));
    fs::remove_all(d);
    fs::create_directories(d);
    return d;
  }();
  return dir;
}

fs::path write_file(const fs::path& path, const std::string& text) {
  fs::create_directories(path.parent_path());
  std::ofstream(path) << text;
  return path;
}

// The SceneError thrown by loading `text` (file name "bad.json"), or a test failure.
SceneError load_error(const std::string& text, const std::vector<Override>& overrides = {},
                      const std::string& file = "bad.json") {
  try {
    load_scene_text(text, file, overrides);
  } catch (const SceneError& e) {
    return e;
  }
  ADD_FAILURE() << "expected a SceneError, the scene loaded";
  return SceneError("", "<no error>", "", "");
}

// A minimal valid scene (one disk, restitution damping), used where only overrides matter.
const char* const kMinimal = R"({
  "particles": {"list": [{"position": [0, 0], "radius": 0.3}]},
  "contact": {"particle_particle": {"kn": 1e6, "ks": 5e5, "mu": 0.5, "restitution": 0.5}},
  "time": {"dt": 1e-4, "end": 1}
})";

// ---- valid scenes ------------------------------------------------------------------------------

TEST(SceneLoader, FullSceneEveryFieldLands) {
  const fs::path dir = temp_dir() / "full";
  write_file(dir / "prev" / "prev.json", "{}");
  const fs::path file = write_file(dir / "scenes" / "full_scene.json", R"({
    "description": "all blocks",
    "gravity": [1.5, -9.0],
    "material": {"density": 2650},
    "particles": {
      "list": [
        {"position": [0, 0], "radius": 0.3, "velocity": [1, 2], "angular_velocity": 0.5, "fixed": true},
        {"position": [1, 0], "radius": 0.2}
      ],
      "generator": {
        "region": {"min": [-5, 1], "max": [5, 4]},
        "count": 300, "median_radius": 0.3, "sigma": 0.25, "min_radius": 0.15, "max_radius": 0.6,
        "seed": 7, "velocity": [0.5, -0.25], "boulders": {"count": 5, "radius": 1.0}
      }
    },
    "geometry": {"walls": [
      {"name": "bed", "points": [[-10, 0], [10, 0]], "record_forces": true, "element_length": 0.5},
      {"name": "box", "points": [[-10, 0], [-10, 5], [10, 5]], "closed": true}
    ]},
    "contact": {
      "particle_particle": {"kn": 1e7, "ks": 5e6, "mu": 0.5, "eta_n": 100, "eta_s": 50},
      "particle_wall": {"kn": 2e7, "ks": 1e7, "mu": 0.7, "restitution": 0.4}
    },
    "water": {"density": 1500, "gap": 0.01, "drag_coefficients": [
      {"below_radius": 0.5, "cd": 0.70}, {"below_radius": 0.75, "cd": 0.66}, {"cd": 0.80}]},
    "damping": {"translational": 2, "rotational": 0.5},
    "time": {"dt": 2.5e-4, "end": 5.0, "output_interval": 0.1, "allow_unstable_dt": true},
    "domain": {"min": [-20, -5], "max": [20, 30]},
    "watchdog": {"max_overlap_ratio": 0.2, "energy_tolerance": 0.1, "check_every": 10},
    "output": {"series": false, "checkpoints": [1.0, 2.5], "front_direction": [3, 4]}
  })");

  const Scene s = load_scene(file.string());
  EXPECT_EQ(s.file, file.string());
  EXPECT_EQ(s.name, "full_scene");  // file stem
  EXPECT_EQ(s.description, "all blocks");
  EXPECT_DOUBLE_EQ(s.gravity.x, 1.5);
  EXPECT_DOUBLE_EQ(s.gravity.y, -9.0);
  EXPECT_DOUBLE_EQ(s.density, 2650);

  ASSERT_EQ(s.particles.list.size(), 2u);
  const ParticleSpec& p0 = s.particles.list[0];
  EXPECT_DOUBLE_EQ(p0.position.x, 0);
  EXPECT_DOUBLE_EQ(p0.position.y, 0);
  EXPECT_DOUBLE_EQ(p0.radius, 0.3);
  EXPECT_DOUBLE_EQ(p0.velocity.x, 1);
  EXPECT_DOUBLE_EQ(p0.velocity.y, 2);
  EXPECT_DOUBLE_EQ(p0.angular_velocity, 0.5);
  EXPECT_TRUE(p0.fixed);
  const ParticleSpec& p1 = s.particles.list[1];  // defaults
  EXPECT_DOUBLE_EQ(p1.position.x, 1);
  EXPECT_DOUBLE_EQ(p1.radius, 0.2);
  EXPECT_DOUBLE_EQ(p1.velocity.x, 0);
  EXPECT_DOUBLE_EQ(p1.velocity.y, 0);
  EXPECT_DOUBLE_EQ(p1.angular_velocity, 0);
  EXPECT_FALSE(p1.fixed);

  ASSERT_TRUE(s.particles.generator.has_value());
  const LogNormalGenerator& g = *s.particles.generator;
  EXPECT_DOUBLE_EQ(g.region_min.x, -5);
  EXPECT_DOUBLE_EQ(g.region_min.y, 1);
  EXPECT_DOUBLE_EQ(g.region_max.x, 5);
  EXPECT_DOUBLE_EQ(g.region_max.y, 4);
  EXPECT_EQ(g.count, 300);
  EXPECT_DOUBLE_EQ(g.median_radius, 0.3);
  EXPECT_DOUBLE_EQ(g.sigma, 0.25);
  EXPECT_DOUBLE_EQ(g.min_radius, 0.15);
  EXPECT_DOUBLE_EQ(g.max_radius, 0.6);
  EXPECT_EQ(g.seed, 7u);
  EXPECT_DOUBLE_EQ(g.velocity.x, 0.5);
  EXPECT_DOUBLE_EQ(g.velocity.y, -0.25);
  EXPECT_EQ(g.boulder_count, 5);
  EXPECT_DOUBLE_EQ(g.boulder_radius, 1.0);

  ASSERT_EQ(s.walls.size(), 2u);
  EXPECT_EQ(s.walls[0].name, "bed");
  ASSERT_EQ(s.walls[0].points.size(), 2u);
  EXPECT_DOUBLE_EQ(s.walls[0].points[1].x, 10);
  EXPECT_FALSE(s.walls[0].closed);
  EXPECT_TRUE(s.walls[0].record_forces);
  EXPECT_DOUBLE_EQ(s.walls[0].element_length, 0.5);
  EXPECT_EQ(s.walls[1].name, "box");
  ASSERT_EQ(s.walls[1].points.size(), 3u);
  EXPECT_DOUBLE_EQ(s.walls[1].points[1].y, 5);
  EXPECT_TRUE(s.walls[1].closed);
  EXPECT_FALSE(s.walls[1].record_forces);
  EXPECT_DOUBLE_EQ(s.walls[1].element_length, 1.0);

  EXPECT_DOUBLE_EQ(s.particle_particle.kn, 1e7);
  EXPECT_DOUBLE_EQ(s.particle_particle.ks, 5e6);
  EXPECT_DOUBLE_EQ(s.particle_particle.mu, 0.5);
  EXPECT_EQ(s.particle_particle.damping, InteractionClass::Damping::coefficients);
  EXPECT_DOUBLE_EQ(s.particle_particle.eta_n, 100);
  EXPECT_DOUBLE_EQ(s.particle_particle.eta_s, 50);
  EXPECT_DOUBLE_EQ(s.particle_wall.kn, 2e7);
  EXPECT_DOUBLE_EQ(s.particle_wall.ks, 1e7);
  EXPECT_DOUBLE_EQ(s.particle_wall.mu, 0.7);
  EXPECT_EQ(s.particle_wall.damping, InteractionClass::Damping::restitution);
  EXPECT_DOUBLE_EQ(s.particle_wall.restitution, 0.4);

  ASSERT_TRUE(s.water.has_value());
  EXPECT_DOUBLE_EQ(s.water->density, 1500);
  EXPECT_DOUBLE_EQ(s.water->gap, 0.01);
  ASSERT_EQ(s.water->drag.size(), 3u);
  EXPECT_DOUBLE_EQ(s.water->drag[0].below_radius, 0.5);
  EXPECT_DOUBLE_EQ(s.water->drag[0].cd, 0.70);
  EXPECT_DOUBLE_EQ(s.water->drag[1].below_radius, 0.75);
  EXPECT_DOUBLE_EQ(s.water->drag[1].cd, 0.66);
  EXPECT_EQ(s.water->drag[2].below_radius, std::numeric_limits<double>::infinity());
  EXPECT_DOUBLE_EQ(s.water->drag[2].cd, 0.80);

  ASSERT_TRUE(s.damping.has_value());
  EXPECT_DOUBLE_EQ(s.damping->translational, 2);
  EXPECT_DOUBLE_EQ(s.damping->rotational, 0.5);

  EXPECT_DOUBLE_EQ(s.time.dt, 2.5e-4);
  EXPECT_DOUBLE_EQ(s.time.end, 5.0);
  EXPECT_DOUBLE_EQ(s.time.output_interval, 0.1);
  EXPECT_TRUE(s.time.allow_unstable_dt);

  EXPECT_FALSE(s.start.has_value());

  ASSERT_TRUE(s.domain.has_value());
  EXPECT_DOUBLE_EQ(s.domain->min.x, -20);
  EXPECT_DOUBLE_EQ(s.domain->min.y, -5);
  EXPECT_DOUBLE_EQ(s.domain->max.x, 20);
  EXPECT_DOUBLE_EQ(s.domain->max.y, 30);

  EXPECT_DOUBLE_EQ(s.watchdog.max_overlap_ratio, 0.2);
  EXPECT_DOUBLE_EQ(s.watchdog.energy_tolerance, 0.1);
  EXPECT_EQ(s.watchdog.check_every, 10);

  EXPECT_FALSE(s.output.series);
  ASSERT_EQ(s.output.checkpoints.size(), 2u);
  EXPECT_DOUBLE_EQ(s.output.checkpoints[0], 1.0);
  EXPECT_DOUBLE_EQ(s.output.checkpoints[1], 2.5);
  EXPECT_DOUBLE_EQ(s.output.front_direction.x, 0.6);  // [3, 4] normalised
  EXPECT_DOUBLE_EQ(s.output.front_direction.y, 0.8);

  const nlohmann::json c = nlohmann::json::parse(s.canonical_json);
  EXPECT_EQ(c.at("name"), "full_scene");
}

TEST(SceneLoader, MinimalSceneGetsDefaults) {
  const Scene s = load_scene_text(kMinimal, "some/dir/settle_box.json");
  EXPECT_EQ(s.name, "settle_box");
  EXPECT_EQ(s.description, "");
  EXPECT_DOUBLE_EQ(s.gravity.x, 0.0);
  EXPECT_DOUBLE_EQ(s.gravity.y, -9.81);
  EXPECT_DOUBLE_EQ(s.density, 2500);
  ASSERT_EQ(s.particles.list.size(), 1u);
  EXPECT_FALSE(s.particles.generator.has_value());
  EXPECT_TRUE(s.walls.empty());
  // particle_wall defaults to a copy of particle_particle when there are no walls
  EXPECT_EQ(s.particle_wall.damping, InteractionClass::Damping::restitution);
  EXPECT_DOUBLE_EQ(s.particle_wall.kn, 1e6);
  EXPECT_DOUBLE_EQ(s.particle_wall.ks, 5e5);
  EXPECT_DOUBLE_EQ(s.particle_wall.mu, 0.5);
  EXPECT_DOUBLE_EQ(s.particle_wall.restitution, 0.5);
  EXPECT_FALSE(s.water.has_value());
  EXPECT_FALSE(s.damping.has_value());
  EXPECT_FALSE(s.start.has_value());
  EXPECT_FALSE(s.domain.has_value());
  EXPECT_DOUBLE_EQ(s.time.output_interval, 0.05);
  EXPECT_FALSE(s.time.allow_unstable_dt);
  EXPECT_DOUBLE_EQ(s.watchdog.max_overlap_ratio, WatchdogSettings{}.max_overlap_ratio);
  EXPECT_DOUBLE_EQ(s.watchdog.energy_tolerance, WatchdogSettings{}.energy_tolerance);
  EXPECT_EQ(s.watchdog.check_every, WatchdogSettings{}.check_every);
  EXPECT_TRUE(s.output.series);
  EXPECT_TRUE(s.output.checkpoints.empty());
  EXPECT_DOUBLE_EQ(s.output.front_direction.x, 1.0);
  EXPECT_DOUBLE_EQ(s.output.front_direction.y, 0.0);
}

TEST(SceneLoader, GeneratorDefaultsAndOptionalBlocksDefaults) {
  const Scene s = load_scene_text(R"({
    "name": "gen",
    "particles": {"generator": {"region": {"min": [0, 0], "max": [10, 10]}, "count": 10,
                                "median_radius": 0.3, "sigma": 0, "min_radius": 0.3, "max_radius": 0.3}},
    "contact": {"particle_particle": {"kn": 1e6, "ks": 0, "mu": 0, "eta_n": 0, "eta_s": 0}},
    "water": {"density": 1000, "drag_coefficients": [{"cd": 0.5}]},
    "damping": {},
    "time": {"dt": 1e-4, "end": 1}
  })", "x.json");
  EXPECT_EQ(s.name, "gen");
  ASSERT_TRUE(s.particles.generator.has_value());
  EXPECT_EQ(s.particles.generator->seed, 1u);
  EXPECT_EQ(s.particles.generator->boulder_count, 0);
  EXPECT_DOUBLE_EQ(s.particles.generator->velocity.x, 0);
  EXPECT_TRUE(s.particles.list.empty());
  ASSERT_TRUE(s.water.has_value());
  ASSERT_EQ(s.water->drag.size(), 1u);
  EXPECT_EQ(s.water->drag[0].below_radius, std::numeric_limits<double>::infinity());
  EXPECT_DOUBLE_EQ(s.water->gap, 0.0);
  ASSERT_TRUE(s.damping.has_value());
  EXPECT_DOUBLE_EQ(s.damping->translational, 0.0);
  EXPECT_DOUBLE_EQ(s.damping->rotational, 0.0);
  EXPECT_EQ(s.particle_particle.damping, InteractionClass::Damping::coefficients);
}

TEST(SceneLoader, TouchingListParticlesAreNotOverlapping) {
  // Centres 0.6 apart computed in floating point: exact contact must be accepted.
  std::ostringstream list;
  for (int i = 0; i < 20; ++i) {
    list << (i ? "," : "") << R"({"position": [)" << i * 0.6 << R"(, 0.1], "radius": 0.3})";
  }
  const Scene s = load_scene_text(R"({"particles": {"list": [)" + list.str() + R"(]},
    "contact": {"particle_particle": {"kn": 1e6, "ks": 5e5, "mu": 0.5, "restitution": 0.5}},
    "time": {"dt": 1e-4, "end": 1}})", "touch.json");
  EXPECT_EQ(s.particles.list.size(), 20u);
}

TEST(SceneLoader, LargeListOverlapIsFoundAfterNinetyThousandDisks) {
  // 300 x 300 = 90000 touching disks of two sizes, then one overlapping disk at the end.
  // Only correctness is asserted, no wall time: the overlap check (first_overlap in
  // src/scene/load_scene.cpp) has no hook to count its distance evaluations, which is what would
  // catch an O(n^2) check without a clock. (An O(n^2) check would take minutes here.)
  std::string text = R"({"particles": {"list": [)";
  text.reserve(6'000'000);
  char buf[128];
  for (int i = 0; i < 300; ++i) {
    for (int j = 0; j < 300; ++j) {
      const double r = (i + j) % 2 ? 0.5 : 0.25;
      std::snprintf(buf, sizeof buf, R"(%s{"position": [%.17g, %.17g], "radius": %g})", (i || j) ? "," : "",
                    i * 1.0, j * 1.0, r);
      text += buf;
    }
  }
  const std::string tail = R"(]},
    "contact": {"particle_particle": {"kn": 1e6, "ks": 5e5, "mu": 0.5, "restitution": 0.5}},
    "time": {"dt": 1e-4, "end": 1}})";
  // The overlap is only found after all 90000 earlier disks have been checked and inserted.
  const SceneError e = load_error(text + R"(, {"position": [150.2, 150], "radius": 0.25})" + tail);
  EXPECT_EQ(e.json_path(), "/particles/list/90000");
  EXPECT_CONTAINS(e.found(), "/particles/list/45150 by 0.3 m");  // disk (150, 150), r = 0.25
}

// ---- malformed scenes --------------------------------------------------------------------------

TEST(SceneErrors, UnknownKeySuggestsNearestKey) {
  const SceneError e = load_error(R"({
    "particles": {"list": [{"position": [0, 0], "radius": 0.3}]},
    "contact": {"particle_particle": {"kn_": 1e6, "ks": 5e5, "mu": 0.5, "restitution": 0.5}},
    "time": {"dt": 1e-4, "end": 1}})");
  EXPECT_EQ(e.file(), "bad.json");
  EXPECT_EQ(e.json_path(), "/contact/particle_particle/kn_");
  EXPECT_EQ(e.expected(), "one of the keys: eta_n, eta_s, kn, ks, mu, restitution, rolling_resistance");
  EXPECT_EQ(e.found(), R"(unknown key "kn_" (did you mean "kn"?))");
  EXPECT_CONTAINS(std::string(e.what()), "bad.json: /contact/particle_particle/kn_: expected one of");
}

TEST(SceneErrors, UnknownKeyFarFromEveryKeyHasNoSuggestion) {
  const SceneError e = load_error(R"({"zebra": 1,
    "particles": {"list": [{"position": [0, 0], "radius": 0.3}]},
    "contact": {"particle_particle": {"kn": 1e6, "ks": 5e5, "mu": 0.5, "restitution": 0.5}},
    "time": {"dt": 1e-4, "end": 1}})");
  EXPECT_EQ(e.json_path(), "/zebra");
  EXPECT_EQ(e.found(), R"(unknown key "zebra")");
  EXPECT_EQ(e.expected(),
            "one of the keys: analysis, contact, damping, description, domain, geometry, gravity, integration, lesson, "
            "material, name, "
            "output, particles, start, stop, time, watchdog, water");
}

TEST(SceneErrors, UnknownKeyInListParticle) {
  const SceneError e = load_error(R"({
    "particles": {"list": [{"position": [0, 0], "radius": 0.3}, {"position": [5, 0], "radious": 0.3}]},
    "contact": {"particle_particle": {"kn": 1e6, "ks": 5e5, "mu": 0.5, "restitution": 0.5}},
    "time": {"dt": 1e-4, "end": 1}})");
  EXPECT_EQ(e.json_path(), "/particles/list/1/radious");
  EXPECT_CONTAINS(e.found(), R"(did you mean "radius"?)");
}

TEST(SceneErrors, NegativeKn) {
  const SceneError e = load_error(R"({
    "particles": {"list": [{"position": [0, 0], "radius": 0.3}]},
    "contact": {"particle_particle": {"kn": -1, "ks": 5e5, "mu": 0.5, "restitution": 0.5}},
    "time": {"dt": 1e-4, "end": 1}})");
  EXPECT_EQ(e.json_path(), "/contact/particle_particle/kn");
  EXPECT_EQ(e.expected(), "a number > 0 (N/m)");
  EXPECT_EQ(e.found(), "-1");
}

TEST(SceneErrors, StringInsteadOfNumber) {
  const SceneError e = load_error(R"({
    "particles": {"list": [{"position": [0, 0], "radius": 0.3}]},
    "contact": {"particle_particle": {"kn": 1e6, "ks": 5e5, "mu": 0.5, "restitution": 0.5}},
    "time": {"dt": "0.001", "end": 1}})");
  EXPECT_EQ(e.json_path(), "/time/dt");
  EXPECT_EQ(e.expected(), "a number > 0 (s)");
  EXPECT_EQ(e.found(), "\"0.001\"");
}

TEST(SceneErrors, MissingTimeDt) {
  const SceneError e = load_error(R"({
    "particles": {"list": [{"position": [0, 0], "radius": 0.3}]},
    "contact": {"particle_particle": {"kn": 1e6, "ks": 5e5, "mu": 0.5, "restitution": 0.5}},
    "time": {"end": 1}})");
  EXPECT_EQ(e.json_path(), "/time/dt");
  EXPECT_EQ(e.expected(), "a number > 0 (s)");
  EXPECT_EQ(e.found(), "nothing");
}

TEST(SceneErrors, MissingTimeBlock) {
  const SceneError e = load_error(R"({
    "particles": {"list": [{"position": [0, 0], "radius": 0.3}]},
    "contact": {"particle_particle": {"kn": 1e6, "ks": 5e5, "mu": 0.5, "restitution": 0.5}}})");
  EXPECT_EQ(e.json_path(), "/time");
  EXPECT_CONTAINS(e.expected(), "\"dt\"");
  EXPECT_EQ(e.found(), "nothing");
}

TEST(SceneErrors, BothEtaAndRestitution) {
  const SceneError e = load_error(R"({
    "particles": {"list": [{"position": [0, 0], "radius": 0.3}]},
    "contact": {"particle_particle": {"kn": 1e6, "ks": 5e5, "mu": 0.5, "eta_n": 1, "eta_s": 1,
                                      "restitution": 0.5}},
    "time": {"dt": 1e-4, "end": 1}})");
  EXPECT_EQ(e.json_path(), "/contact/particle_particle");
  EXPECT_CONTAINS(e.expected(), "either \"eta_n\" and \"eta_s\"");
  EXPECT_CONTAINS(e.expected(), "or \"restitution\"");
  EXPECT_CONTAINS(e.expected(), "remove one of them");
  EXPECT_CONTAINS(e.found(), "both");
}

TEST(SceneErrors, NeitherEtaNorRestitution) {
  const SceneError e = load_error(R"({
    "particles": {"list": [{"position": [0, 0], "radius": 0.3}]},
    "contact": {"particle_particle": {"kn": 1e6, "ks": 5e5, "mu": 0.5}},
    "time": {"dt": 1e-4, "end": 1}})");
  EXPECT_EQ(e.json_path(), "/contact/particle_particle");
  EXPECT_CONTAINS(e.expected(), "exactly one damping model");
  EXPECT_EQ(e.found(), "neither");
}

TEST(SceneErrors, EtaNWithoutEtaS) {
  const SceneError e = load_error(R"({
    "particles": {"list": [{"position": [0, 0], "radius": 0.3}]},
    "contact": {"particle_particle": {"kn": 1e6, "ks": 5e5, "mu": 0.5, "eta_n": 10}},
    "time": {"dt": 1e-4, "end": 1}})");
  EXPECT_EQ(e.json_path(), "/contact/particle_particle/eta_s");
  EXPECT_EQ(e.found(), "nothing");
}

TEST(SceneErrors, RestitutionZero) {
  const SceneError e = load_error(R"({
    "particles": {"list": [{"position": [0, 0], "radius": 0.3}]},
    "contact": {"particle_particle": {"kn": 1e6, "ks": 5e5, "mu": 0.5, "restitution": 0}},
    "time": {"dt": 1e-4, "end": 1}})");
  EXPECT_EQ(e.json_path(), "/contact/particle_particle/restitution");
  EXPECT_EQ(e.expected(), "a number in (0, 1]");
  EXPECT_EQ(e.found(), "0");
}

TEST(SceneErrors, RestitutionAboveOne) {
  const SceneError e = load_error(R"({
    "particles": {"list": [{"position": [0, 0], "radius": 0.3}]},
    "contact": {"particle_particle": {"kn": 1e6, "ks": 5e5, "mu": 0.5, "restitution": 1.5}},
    "time": {"dt": 1e-4, "end": 1}})");
  EXPECT_EQ(e.json_path(), "/contact/particle_particle/restitution");
  EXPECT_EQ(e.expected(), "a number in (0, 1]");
  EXPECT_EQ(e.found(), "1.5");
}

TEST(SceneErrors, WallWithOnePoint) {
  const SceneError e = load_error(R"({
    "particles": {"list": [{"position": [0, 1], "radius": 0.3}]},
    "geometry": {"walls": [{"name": "bed", "points": [[0, 0]]}]},
    "contact": {"particle_particle": {"kn": 1e6, "ks": 5e5, "mu": 0.5, "restitution": 0.5},
                "particle_wall": {"kn": 1e6, "ks": 5e5, "mu": 0.5, "restitution": 0.5}},
    "time": {"dt": 1e-4, "end": 1}})");
  EXPECT_EQ(e.json_path(), "/geometry/walls/0/points");
  EXPECT_CONTAINS(e.expected(), "at least 2 points");
  EXPECT_CONTAINS(e.found(), "(1 element)");
}

TEST(SceneErrors, ClosedWallWithTwoPoints) {
  const SceneError e = load_error(R"({
    "particles": {"list": [{"position": [0, 1], "radius": 0.3}]},
    "geometry": {"walls": [{"name": "ring", "closed": true, "points": [[0, 0], [1, 0]]}]},
    "contact": {"particle_particle": {"kn": 1e6, "ks": 5e5, "mu": 0.5, "restitution": 0.5},
                "particle_wall": {"kn": 1e6, "ks": 5e5, "mu": 0.5, "restitution": 0.5}},
    "time": {"dt": 1e-4, "end": 1}})");
  EXPECT_EQ(e.json_path(), "/geometry/walls/0/points");
  EXPECT_CONTAINS(e.expected(), "at least 3 points");
}

TEST(SceneErrors, DuplicateWallNames) {
  const SceneError e = load_error(R"({
    "particles": {"list": [{"position": [0, 1], "radius": 0.3}]},
    "geometry": {"walls": [{"name": "bed", "points": [[0, 0], [1, 0]]},
                           {"name": "bed", "points": [[2, 0], [3, 0]]}]},
    "contact": {"particle_particle": {"kn": 1e6, "ks": 5e5, "mu": 0.5, "restitution": 0.5},
                "particle_wall": {"kn": 1e6, "ks": 5e5, "mu": 0.5, "restitution": 0.5}},
    "time": {"dt": 1e-4, "end": 1}})");
  EXPECT_EQ(e.json_path(), "/geometry/walls/1/name");
  EXPECT_EQ(e.expected(), "a wall name not used by another wall");
  EXPECT_EQ(e.found(), "\"bed\" (already the name of /geometry/walls/0)");
}

TEST(SceneErrors, ZeroLengthWallEdge) {
  const SceneError e = load_error(R"({
    "particles": {"list": [{"position": [0, 1], "radius": 0.3}]},
    "geometry": {"walls": [{"name": "bed", "points": [[0, 0], [1, 0], [1, 0], [2, 1]]}]},
    "contact": {"particle_particle": {"kn": 1e6, "ks": 5e5, "mu": 0.5, "restitution": 0.5},
                "particle_wall": {"kn": 1e6, "ks": 5e5, "mu": 0.5, "restitution": 0.5}},
    "time": {"dt": 1e-4, "end": 1}})");
  EXPECT_EQ(e.json_path(), "/geometry/walls/0/points/2");
  EXPECT_CONTAINS(e.expected(), "non-zero length");
  EXPECT_EQ(e.found(), "[1,0] (same as point 1)");
}

TEST(SceneErrors, ClosedWallRepeatingFirstPoint) {
  const SceneError e = load_error(R"({
    "particles": {"list": [{"position": [0.5, 0.3], "radius": 0.1}]},
    "geometry": {"walls": [{"name": "tri", "closed": true, "points": [[0, 0], [1, 0], [0, 1], [0, 0]]}]},
    "contact": {"particle_particle": {"kn": 1e6, "ks": 5e5, "mu": 0.5, "restitution": 0.5},
                "particle_wall": {"kn": 1e6, "ks": 5e5, "mu": 0.5, "restitution": 0.5}},
    "time": {"dt": 1e-4, "end": 1}})");
  EXPECT_EQ(e.json_path(), "/geometry/walls/0/points/3");
  EXPECT_CONTAINS(e.expected(), "different from the first one");
}

TEST(SceneErrors, ParticleWallRequiredWhenThereAreWalls) {
  const SceneError e = load_error(R"({
    "particles": {"list": [{"position": [0, 1], "radius": 0.3}]},
    "geometry": {"walls": [{"name": "bed", "points": [[0, 0], [1, 0]]}]},
    "contact": {"particle_particle": {"kn": 1e6, "ks": 5e5, "mu": 0.5, "restitution": 0.5}},
    "time": {"dt": 1e-4, "end": 1}})");
  EXPECT_EQ(e.json_path(), "/contact/particle_wall");
  EXPECT_CONTAINS(e.expected(), "required because the scene has walls");
  EXPECT_EQ(e.found(), "nothing");
}

TEST(SceneErrors, DragClassesNotIncreasing) {
  const SceneError e = load_error(R"({
    "particles": {"list": [{"position": [0, 0], "radius": 0.3}]},
    "contact": {"particle_particle": {"kn": 1e6, "ks": 5e5, "mu": 0.5, "restitution": 0.5}},
    "water": {"density": 1500, "drag_coefficients": [{"below_radius": 0.5, "cd": 0.7},
                                                     {"below_radius": 0.5, "cd": 0.66}, {"cd": 0.8}]},
    "time": {"dt": 1e-4, "end": 1}})");
  EXPECT_EQ(e.json_path(), "/water/drag_coefficients/1/below_radius");
  EXPECT_EQ(e.expected(), "a number > the previous below_radius = 0.5 (m)");
  EXPECT_EQ(e.found(), "0.5");
}

TEST(SceneErrors, LastDragClassWithBelowRadius) {
  const SceneError e = load_error(R"({
    "particles": {"list": [{"position": [0, 0], "radius": 0.3}]},
    "contact": {"particle_particle": {"kn": 1e6, "ks": 5e5, "mu": 0.5, "restitution": 0.5}},
    "water": {"density": 1500, "drag_coefficients": [{"below_radius": 0.5, "cd": 0.7},
                                                     {"below_radius": 0.9, "cd": 0.8}]},
    "time": {"dt": 1e-4, "end": 1}})");
  EXPECT_EQ(e.json_path(), "/water/drag_coefficients/1/below_radius");
  EXPECT_CONTAINS(e.expected(), "no \"below_radius\" in the last drag class");
  EXPECT_EQ(e.found(), "0.9");
}

TEST(SceneErrors, InnerDragClassWithoutBelowRadius) {
  const SceneError e = load_error(R"({
    "particles": {"list": [{"position": [0, 0], "radius": 0.3}]},
    "contact": {"particle_particle": {"kn": 1e6, "ks": 5e5, "mu": 0.5, "restitution": 0.5}},
    "water": {"density": 1500, "drag_coefficients": [{"cd": 0.7}, {"cd": 0.8}]},
    "time": {"dt": 1e-4, "end": 1}})");
  EXPECT_EQ(e.json_path(), "/water/drag_coefficients/0/below_radius");
  EXPECT_CONTAINS(e.expected(), "every drag class except the last");
  EXPECT_EQ(e.found(), "nothing");
}

TEST(SceneErrors, EmptyDragClasses) {
  const SceneError e = load_error(R"({
    "particles": {"list": [{"position": [0, 0], "radius": 0.3}]},
    "contact": {"particle_particle": {"kn": 1e6, "ks": 5e5, "mu": 0.5, "restitution": 0.5}},
    "water": {"density": 1500, "drag_coefficients": []},
    "time": {"dt": 1e-4, "end": 1}})");
  EXPECT_EQ(e.json_path(), "/water/drag_coefficients");
  EXPECT_CONTAINS(e.expected(), "a non-empty array of drag classes");
}

TEST(SceneErrors, GeneratorMinRadiusAboveMaxRadius) {
  const SceneError e = load_error(R"({
    "particles": {"generator": {"region": {"min": [0, 0], "max": [10, 10]}, "count": 10,
                                "median_radius": 0.3, "sigma": 0.2, "min_radius": 0.6, "max_radius": 0.15}},
    "contact": {"particle_particle": {"kn": 1e6, "ks": 5e5, "mu": 0.5, "restitution": 0.5}},
    "time": {"dt": 1e-4, "end": 1}})");
  EXPECT_EQ(e.json_path(), "/particles/generator/max_radius");
  EXPECT_EQ(e.expected(), "a number >= min_radius = 0.6 and <= 1000 (m)");
  EXPECT_EQ(e.found(), "0.15");
}

TEST(SceneErrors, GeneratorMedianOutsideClipRange) {
  const SceneError e = load_error(R"({
    "particles": {"generator": {"region": {"min": [0, 0], "max": [10, 10]}, "count": 10,
                                "median_radius": 0.1, "sigma": 0.2, "min_radius": 0.15, "max_radius": 0.6}},
    "contact": {"particle_particle": {"kn": 1e6, "ks": 5e5, "mu": 0.5, "restitution": 0.5}},
    "time": {"dt": 1e-4, "end": 1}})");
  EXPECT_EQ(e.json_path(), "/particles/generator/median_radius");
  EXPECT_EQ(e.expected(), "a number >= min_radius = 0.15 and <= max_radius = 0.6 (m)");
}

TEST(SceneErrors, NonIntegerCount) {
  const SceneError e = load_error(R"({
    "particles": {"generator": {"region": {"min": [0, 0], "max": [10, 10]}, "count": 2.5,
                                "median_radius": 0.3, "sigma": 0.2, "min_radius": 0.15, "max_radius": 0.6}},
    "contact": {"particle_particle": {"kn": 1e6, "ks": 5e5, "mu": 0.5, "restitution": 0.5}},
    "time": {"dt": 1e-4, "end": 1}})");
  EXPECT_EQ(e.json_path(), "/particles/generator/count");
  EXPECT_EQ(e.expected(), "an integer >= 0");
  EXPECT_EQ(e.found(), "2.5 (not an integer)");
}

TEST(SceneErrors, NegativeBoulderCount) {
  const SceneError e = load_error(R"({
    "particles": {"generator": {"region": {"min": [0, 0], "max": [10, 10]}, "count": 10,
                                "median_radius": 0.3, "sigma": 0.2, "min_radius": 0.15, "max_radius": 0.6,
                                "boulders": {"count": -2, "radius": 1}}},
    "contact": {"particle_particle": {"kn": 1e6, "ks": 5e5, "mu": 0.5, "restitution": 0.5}},
    "time": {"dt": 1e-4, "end": 1}})");
  EXPECT_EQ(e.json_path(), "/particles/generator/boulders/count");
  EXPECT_EQ(e.expected(), "an integer >= 0");
  EXPECT_EQ(e.found(), "-2");
}

TEST(SceneErrors, GeneratorRegionEmpty) {
  const SceneError e = load_error(R"({
    "particles": {"generator": {"region": {"min": [0, 0], "max": [10, 0]}, "count": 10,
                                "median_radius": 0.3, "sigma": 0.2, "min_radius": 0.15, "max_radius": 0.6}},
    "contact": {"particle_particle": {"kn": 1e6, "ks": 5e5, "mu": 0.5, "restitution": 0.5}},
    "time": {"dt": 1e-4, "end": 1}})");
  EXPECT_EQ(e.json_path(), "/particles/generator/region/max");
  EXPECT_CONTAINS(e.expected(), "greater than region.min = [0, 0] in both components");
  EXPECT_EQ(e.found(), "[10,0]");
}

TEST(SceneErrors, OverlappingListParticles) {
  const SceneError e = load_error(R"({
    "particles": {"list": [{"position": [0, 0], "radius": 0.3}, {"position": [5, 0], "radius": 0.3},
                           {"position": [0.5, 0], "radius": 0.3}]},
    "contact": {"particle_particle": {"kn": 1e6, "ks": 5e5, "mu": 0.5, "restitution": 0.5}},
    "time": {"dt": 1e-4, "end": 1}})");
  EXPECT_EQ(e.json_path(), "/particles/list/2");
  EXPECT_CONTAINS(e.expected(), "does not overlap");
  EXPECT_EQ(e.found(), "overlap with /particles/list/0 by 0.1 m (centre distance 0.5 m, radii 0.3 + 0.3 m)");
}

TEST(SceneErrors, OverlapOfSmallAndLargeDisk) {
  // Very different radii end up on different grid levels; the overlap must still be found.
  const SceneError e = load_error(R"({
    "particles": {"list": [{"position": [0, 0], "radius": 0.01}, {"position": [30, 0], "radius": 0.01},
                           {"position": [10, 0], "radius": 20}]},
    "contact": {"particle_particle": {"kn": 1e6, "ks": 5e5, "mu": 0.5, "restitution": 0.5}},
    "time": {"dt": 1e-4, "end": 1}})");
  EXPECT_EQ(e.json_path(), "/particles/list/2");
  EXPECT_CONTAINS(e.found(), "overlap with /particles/list/0 by");
}

TEST(SceneErrors, CheckpointBeyondEnd) {
  const SceneError e = load_error(R"({
    "particles": {"list": [{"position": [0, 0], "radius": 0.3}]},
    "contact": {"particle_particle": {"kn": 1e6, "ks": 5e5, "mu": 0.5, "restitution": 0.5}},
    "time": {"dt": 1e-4, "end": 1},
    "output": {"checkpoints": [0.5, 1.5]}})");
  EXPECT_EQ(e.json_path(), "/output/checkpoints/1");
  EXPECT_EQ(e.expected(), "a number > 0 and <= time.end = 1 (s)");
  EXPECT_EQ(e.found(), "1.5");
}

TEST(SceneErrors, CheckpointsNotIncreasing) {
  const SceneError e = load_error(R"({
    "particles": {"list": [{"position": [0, 0], "radius": 0.3}]},
    "contact": {"particle_particle": {"kn": 1e6, "ks": 5e5, "mu": 0.5, "restitution": 0.5}},
    "time": {"dt": 1e-4, "end": 1},
    "output": {"checkpoints": [0.5, 0.25]}})");
  EXPECT_EQ(e.json_path(), "/output/checkpoints/1");
  EXPECT_EQ(e.expected(), "a number > the previous checkpoint = 0.5 (s)");
}

TEST(SceneErrors, StartAtNotBeforeEnd) {
  const fs::path dir = temp_dir() / "start_at";
  write_file(dir / "prev.json", "{}");
  const SceneError e = load_error(R"({
    "contact": {"particle_particle": {"kn": 1e6, "ks": 5e5, "mu": 0.5, "restitution": 0.5}},
    "time": {"dt": 1e-4, "end": 1},
    "start": {"from": "prev.json", "at": 1}})", {}, (dir / "next.json").string());
  EXPECT_EQ(e.json_path(), "/start/at");
  EXPECT_EQ(e.expected(), "a number >= 0 and < time.end = 1 (s)");
  EXPECT_EQ(e.found(), "1");
}

TEST(SceneLoader, ContinuedSceneNeedsNoParticles) {
  const fs::path dir = temp_dir() / "start_no_particles";
  write_file(dir / "prev" / "first.json", "{}");
  const Scene s = load_scene_text(R"({
    "start": {"from": "../prev/first.json", "at": 1.5},
    "contact": {"particle_particle": {"kn": 1e6, "ks": 5e5, "mu": 0.5, "restitution": 0.5}},
    "time": {"dt": 1e-4, "end": 2}})", (dir / "scenes" / "second.json").string());
  EXPECT_TRUE(s.particles.list.empty());
  EXPECT_FALSE(s.particles.generator.has_value());
  ASSERT_TRUE(s.start.has_value());
  EXPECT_EQ(s.start->from, "../prev/first.json");
  EXPECT_EQ(s.start->path, (dir / "prev" / "first.json").lexically_normal().string());
  EXPECT_TRUE(fs::equivalent(s.start->path, dir / "prev" / "first.json"));
  EXPECT_DOUBLE_EQ(s.start->at, 1.5);
  const auto c = nlohmann::json::parse(s.canonical_json);
  EXPECT_FALSE(c.contains("particles"));
  EXPECT_EQ(c.at("start").at("from"), "../prev/first.json");  // as written, not machine-dependent
}

TEST(SceneErrors, ParticlesInAContinuedSceneAreRefused) {
  const fs::path dir = temp_dir() / "start_with_particles";
  write_file(dir / "first.json", "{}");
  const SceneError e = load_error(R"({
    "start": {"from": "first.json", "at": 1.0},
    "particles": {"list": [{"position": [0, 0], "radius": 0.3}]},
    "contact": {"particle_particle": {"kn": 1e6, "ks": 5e5, "mu": 0.5, "restitution": 0.5}},
    "time": {"dt": 1e-4, "end": 2}})", {}, (dir / "second.json").string());
  EXPECT_EQ(e.json_path(), "/particles");
  EXPECT_CONTAINS(e.expected(), "its disks come from the scene it starts from");
}

TEST(SceneLoader, OverlappingFixedDisksAreAllowed) {
  const Scene s = load_scene_text(R"({
    "particles": {"list": [{"position": [0, 0], "radius": 0.3, "fixed": true},
                           {"position": [0.4, 0], "radius": 0.3, "fixed": true}]},
    "contact": {"particle_particle": {"kn": 1e6, "ks": 5e5, "mu": 0.5, "restitution": 0.5}},
    "time": {"dt": 1e-4, "end": 2}})", "bed.json");
  EXPECT_EQ(s.particles.list.size(), 2u);
}

TEST(SceneErrors, MissingParticlesBlock) {
  const SceneError e = load_error(R"({
    "contact": {"particle_particle": {"kn": 1e6, "ks": 5e5, "mu": 0.5, "restitution": 0.5}},
    "time": {"dt": 1e-4, "end": 1}})");
  EXPECT_EQ(e.json_path(), "/particles");
  EXPECT_EQ(e.found(), "nothing");
}

TEST(SceneErrors, StartFromMissingFile) {
  const fs::path dir = temp_dir() / "start_from";
  fs::create_directories(dir);
  const SceneError e = load_error(R"({
    "contact": {"particle_particle": {"kn": 1e6, "ks": 5e5, "mu": 0.5, "restitution": 0.5}},
    "time": {"dt": 1e-4, "end": 1},
    "start": {"from": "nope.json", "at": 0.5}})", {}, (dir / "next.json").string());
  EXPECT_EQ(e.json_path(), "/start/from");
  EXPECT_CONTAINS(e.expected(), "an existing scene file");
  EXPECT_CONTAINS(e.found(), (dir / "nope.json").string());
  EXPECT_CONTAINS(e.found(), "does not exist");
}

TEST(SceneErrors, OutputIntervalBelowDt) {
  const SceneError e = load_error(R"({
    "particles": {"list": [{"position": [0, 0], "radius": 0.3}]},
    "contact": {"particle_particle": {"kn": 1e6, "ks": 5e5, "mu": 0.5, "restitution": 0.5}},
    "time": {"dt": 0.01, "end": 1, "output_interval": 0.001}})");
  EXPECT_EQ(e.json_path(), "/time/output_interval");
  EXPECT_EQ(e.expected(), "a number >= time.dt = 0.01 (s)");
  EXPECT_EQ(e.found(), "0.001");
}

TEST(SceneErrors, GravityWithThreeComponents) {
  const SceneError e = load_error(R"({"gravity": [0, -9.81, 0],
    "particles": {"list": [{"position": [0, 0], "radius": 0.3}]},
    "contact": {"particle_particle": {"kn": 1e6, "ks": 5e5, "mu": 0.5, "restitution": 0.5}},
    "time": {"dt": 1e-4, "end": 1}})");
  EXPECT_EQ(e.json_path(), "/gravity");
  EXPECT_EQ(e.expected(), "an array [x, y] of 2 numbers (m/s^2)");
  EXPECT_EQ(e.found(), "[0,-9.81,0] (3 elements)");
}

TEST(SceneErrors, VectorComponentNotANumber) {
  const SceneError e = load_error(R"({
    "particles": {"list": [{"position": [0, 0], "radius": 0.3, "velocity": [0, "1"]}]},
    "contact": {"particle_particle": {"kn": 1e6, "ks": 5e5, "mu": 0.5, "restitution": 0.5}},
    "time": {"dt": 1e-4, "end": 1}})");
  EXPECT_EQ(e.json_path(), "/particles/list/0/velocity/1");
  EXPECT_EQ(e.expected(), "a number (m/s)");
  EXPECT_EQ(e.found(), "\"1\"");
}

TEST(SceneErrors, NumberOutOfDoubleRange) {
  // nlohmann refuses 1e400 while parsing (it would be infinite), so it is a JSON error.
  const SceneError e = load_error(R"({
    "gravity": [0, 1e400],
    "particles": {"list": [{"position": [0, 0], "radius": 0.3}]}})");
  EXPECT_EQ(e.json_path(), "");
  EXPECT_CONTAINS(e.expected(), "valid JSON");
  EXPECT_CONTAINS(e.found(), "number overflow parsing '1e400' at line 2, column 20");
}

TEST(SceneErrors, BooleanGivenAsNumber) {
  const SceneError e = load_error(R"({
    "particles": {"list": [{"position": [0, 0], "radius": 0.3, "fixed": 1}]},
    "contact": {"particle_particle": {"kn": 1e6, "ks": 5e5, "mu": 0.5, "restitution": 0.5}},
    "time": {"dt": 1e-4, "end": 1}})");
  EXPECT_EQ(e.json_path(), "/particles/list/0/fixed");
  EXPECT_EQ(e.expected(), "true or false");
  EXPECT_EQ(e.found(), "1");
}

TEST(SceneErrors, EmptyParticlesBlock) {
  const SceneError e = load_error(R"({
    "particles": {},
    "contact": {"particle_particle": {"kn": 1e6, "ks": 5e5, "mu": 0.5, "restitution": 0.5}},
    "time": {"dt": 1e-4, "end": 1}})");
  EXPECT_EQ(e.json_path(), "/particles");
  EXPECT_CONTAINS(e.expected(), "at least one of \"list\"");
  EXPECT_EQ(e.found(), "{}");
}

TEST(SceneErrors, NoParticleInTotal) {
  const SceneError e = load_error(R"({
    "particles": {"list": []},
    "contact": {"particle_particle": {"kn": 1e6, "ks": 5e5, "mu": 0.5, "restitution": 0.5}},
    "time": {"dt": 1e-4, "end": 1}})");
  EXPECT_EQ(e.json_path(), "/particles");
  EXPECT_CONTAINS(e.expected(), "at least 1 particle in total");
  EXPECT_EQ(e.found(), "0 particles");
}

TEST(SceneErrors, DomainMaxBelowMin) {
  const SceneError e = load_error(R"({
    "particles": {"list": [{"position": [0, 0], "radius": 0.3}]},
    "contact": {"particle_particle": {"kn": 1e6, "ks": 5e5, "mu": 0.5, "restitution": 0.5}},
    "time": {"dt": 1e-4, "end": 1},
    "domain": {"min": [-10, -10], "max": [10, -20]}})");
  EXPECT_EQ(e.json_path(), "/domain/max");
  EXPECT_CONTAINS(e.expected(), "greater than domain.min = [-10, -10]");
  EXPECT_EQ(e.found(), "[10,-20]");
}

TEST(SceneErrors, WatchdogCheckEveryZero) {
  const SceneError e = load_error(R"({
    "particles": {"list": [{"position": [0, 0], "radius": 0.3}]},
    "contact": {"particle_particle": {"kn": 1e6, "ks": 5e5, "mu": 0.5, "restitution": 0.5}},
    "time": {"dt": 1e-4, "end": 1},
    "watchdog": {"check_every": 0}})");
  EXPECT_EQ(e.json_path(), "/watchdog/check_every");
  EXPECT_EQ(e.expected(), "an integer >= 1");
  EXPECT_EQ(e.found(), "0");
}

TEST(SceneErrors, FrontDirectionZero) {
  const SceneError e = load_error(R"({
    "particles": {"list": [{"position": [0, 0], "radius": 0.3}]},
    "contact": {"particle_particle": {"kn": 1e6, "ks": 5e5, "mu": 0.5, "restitution": 0.5}},
    "time": {"dt": 1e-4, "end": 1},
    "output": {"front_direction": [0, 0]}})");
  EXPECT_EQ(e.json_path(), "/output/front_direction");
  EXPECT_EQ(e.expected(), "a non-zero vector [x, y]");
}

TEST(SceneErrors, EmptyWallName) {
  const SceneError e = load_error(R"({
    "particles": {"list": [{"position": [0, 1], "radius": 0.3}]},
    "geometry": {"walls": [{"name": "", "points": [[0, 0], [1, 0]]}]},
    "contact": {"particle_particle": {"kn": 1e6, "ks": 5e5, "mu": 0.5, "restitution": 0.5},
                "particle_wall": {"kn": 1e6, "ks": 5e5, "mu": 0.5, "restitution": 0.5}},
    "time": {"dt": 1e-4, "end": 1}})");
  EXPECT_EQ(e.json_path(), "/geometry/walls/0/name");
  EXPECT_EQ(e.expected(), "a non-empty string");
}

TEST(SceneErrors, DuplicateKeyInObject) {
  const SceneError e = load_error(R"({
    "particles": {"list": [{"position": [0, 0], "radius": 0.3}]},
    "contact": {"particle_particle": {"kn": 1e6, "ks": 5e5, "mu": 0.5, "restitution": 0.5}},
    "time": {"dt": 1e-4, "end": 1, "dt": 2e-4}})");
  EXPECT_EQ(e.json_path(), "/time/dt");
  EXPECT_EQ(e.expected(), "each key at most once in an object");
  EXPECT_EQ(e.found(), "a second \"dt\"");
}

TEST(SceneErrors, DuplicateKeyInsideArrayElement) {
  const SceneError e = load_error(R"({"particles": {"list": [{"radius": 1}, {"radius": 1, "radius": 2}]}})");
  EXPECT_EQ(e.json_path(), "/particles/list/1/radius");
}

TEST(SceneErrors, JsonSyntaxErrorNamesLine) {
  const SceneError e = load_error("{\n  \"name\": \"x\",\n  \"time\": {\"dt\": 1e-4,}\n}");
  EXPECT_EQ(e.file(), "bad.json");
  EXPECT_EQ(e.json_path(), "");
  EXPECT_EQ(e.expected(), "valid JSON");
  EXPECT_CONTAINS(e.found(), "line 3");
  EXPECT_CONTAINS(e.found(), "column");
}

TEST(SceneErrors, TopLevelNotAnObject) {
  const SceneError e = load_error("[1, 2]");
  EXPECT_EQ(e.json_path(), "");
  EXPECT_CONTAINS(e.expected(), "a JSON object");
  EXPECT_EQ(e.found(), "[1,2]");
}

TEST(SceneErrors, MissingFile) {
  const std::string file = (temp_dir() / "does_not_exist.json").string();
  try {
    load_scene(file);
    FAIL() << "expected a SceneError";
  } catch (const SceneError& e) {
    EXPECT_EQ(e.file(), file);
    EXPECT_EQ(e.json_path(), "");
    EXPECT_EQ(e.expected(), "a readable JSON scene file");
    EXPECT_EQ(e.found(), "no such file");
  }
}

TEST(SceneErrors, LongFoundValueIsTruncated) {
  const SceneError e = load_error(R"({"name": ")" + std::string(200, 'a') + R"(", "particles": 5})");
  EXPECT_EQ(e.json_path(), "/particles");
  EXPECT_EQ(e.found(), "5");
  const SceneError d = load_error(R"({"description": [")" + std::string(200, 'a') + R"("]})");
  EXPECT_EQ(d.json_path(), "/description");
  EXPECT_LE(d.found().size(), 60u);
  EXPECT_CONTAINS(d.found(), "...");
}

// ---- overrides ---------------------------------------------------------------------------------

TEST(SceneOverrides, SetNumber) {
  const Scene s = load_scene_text(kMinimal, "o.json", {parse_override("/contact/particle_particle/mu=0.3")});
  EXPECT_DOUBLE_EQ(s.particle_particle.mu, 0.3);
}

TEST(SceneOverrides, SetBool) {
  const Scene s = load_scene_text(kMinimal, "o.json", {parse_override("/time/allow_unstable_dt=true")});
  EXPECT_TRUE(s.time.allow_unstable_dt);
}

// null removes a key (JSON merge patch): the dry case of a wet scene, a field back to its default.
TEST(SceneOverrides, NullRemovesTheKey) {
  const Scene wet = load_scene_text(kMinimal, "o.json",
                                    {parse_override(R"(/water={"density": 1000, "drag_coefficients": [{"cd": 0.7}]})")});
  EXPECT_TRUE(wet.water.has_value());
  const Scene dry = load_scene_text(kMinimal, "o.json",
                                    {parse_override(R"(/water={"density": 1000, "drag_coefficients": [{"cd": 0.7}]})"),
                                     parse_override("/water=null"), parse_override("/time/output_interval=null"),
                                     parse_override("/damping=null")});
  EXPECT_FALSE(dry.water.has_value());
  EXPECT_EQ(dry.canonical_json, load_scene_text(kMinimal, "o.json").canonical_json);
  const SceneError e = load_error(kMinimal, {parse_override("/particles/list/0=null")});
  EXPECT_EQ(e.json_path(), "/particles/list/0");
}

TEST(SceneOverrides, SetArrayElementAndVector) {
  const Scene s = load_scene_text(kMinimal, "o.json",
                                  {parse_override("/particles/list/0/radius=0.2"), parse_override("/gravity=[0,-1]")});
  EXPECT_DOUBLE_EQ(s.particles.list[0].radius, 0.2);
  EXPECT_DOUBLE_EQ(s.gravity.y, -1.0);
}

TEST(SceneOverrides, AppliedInOrderLastWins) {
  const Scene s = load_scene_text(kMinimal, "o.json", {parse_override("/time/end=2"), parse_override("/time/end=3")});
  EXPECT_DOUBLE_EQ(s.time.end, 3.0);
}

TEST(SceneOverrides, CreatesMissingBlock) {
  const Scene s = load_scene_text(kMinimal, "o.json", {parse_override("/damping/translational=5")});
  ASSERT_TRUE(s.damping.has_value());
  EXPECT_DOUBLE_EQ(s.damping->translational, 5.0);
  EXPECT_DOUBLE_EQ(s.damping->rotational, 0.0);
}

TEST(SceneOverrides, NonJsonValueBecomesString) {
  const Scene s = load_scene_text(kMinimal, "o.json", {parse_override("/description=hello world")});
  EXPECT_EQ(s.description, "hello world");
}

TEST(SceneOverrides, NonJsonValueIntoNumericFieldFails) {
  const SceneError e = load_error(kMinimal, {parse_override("/time/dt=abc")}, "o.json");
  EXPECT_EQ(e.file(), "o.json");
  EXPECT_EQ(e.json_path(), "/time/dt");
  EXPECT_EQ(e.expected(), "a number > 0 (s)");
  EXPECT_CONTAINS(std::string(e.what()), "found \"abc\"");
}

TEST(SceneOverrides, ValidatedLikeTheFile) {
  const SceneError e = load_error(kMinimal, {parse_override("/contact/particle_particle/kn=-5")}, "o.json");
  EXPECT_EQ(e.json_path(), "/contact/particle_particle/kn");
  EXPECT_EQ(e.found(), "-5");
}

TEST(SceneOverrides, ArrayIndexOutOfRange) {
  const SceneError e = load_error(kMinimal, {parse_override("/particles/list/5/radius=0.2")}, "o.json");
  EXPECT_EQ(e.file(), "o.json");
  EXPECT_EQ(e.json_path(), "/particles/list/5/radius");
  EXPECT_EQ(e.expected(), "an existing path");
  EXPECT_CONTAINS(e.found(), "/particles/list is an array of 1 element, it has no element \"5\"");
}

TEST(SceneOverrides, ThroughANonObject) {
  const SceneError e = load_error(kMinimal, {parse_override("/time/dt/x=1")}, "o.json");
  EXPECT_EQ(e.json_path(), "/time/dt/x");
  EXPECT_EQ(e.expected(), "an existing path");
  EXPECT_CONTAINS(e.found(), "/time/dt is a number");
}

TEST(SceneOverrides, CreatingAnUnknownKeyIsAnError) {
  const SceneError e = load_error(kMinimal, {parse_override("/damping/translationl=5")}, "o.json");
  EXPECT_EQ(e.json_path(), "/damping/translationl");
  EXPECT_CONTAINS(e.expected(), "one of the keys: form, rotational, translational");
  EXPECT_CONTAINS(e.found(), "did you mean \"translational\"?");
}

TEST(SceneOverrides, DuplicateKeyInObjectValue) {
  const SceneError e =
      load_error(kMinimal, {parse_override(R"(/damping={"rotational": 1, "rotational": 2})")}, "o.json");
  EXPECT_EQ(e.json_path(), "/damping/rotational");
  EXPECT_EQ(e.found(), "a second \"rotational\"");
}

TEST(SceneOverrides, OutOfRangeNumber) {
  const SceneError e = load_error(kMinimal, {parse_override("/time/end=1e999")}, "o.json");
  EXPECT_EQ(e.json_path(), "/time/end");
  EXPECT_CONTAINS(e.found(), "out of range");
}

TEST(SceneOverrides, AppearInCanonicalJson) {
  const Scene s = load_scene_text(kMinimal, "o.json", {parse_override("/damping/rotational=2")});
  const nlohmann::json c = nlohmann::json::parse(s.canonical_json);
  EXPECT_EQ(c.at("damping").at("rotational"), 2.0);
  EXPECT_EQ(c.at("damping").at("translational"), 0.0);
}

// ---- canonical JSON ----------------------------------------------------------------------------

TEST(SceneCanonical, StableUnderKeyOrderAndWhitespace) {
  const std::string a = R"({"time": {"dt": 1e-4, "end": 1},
    "contact": {"particle_particle": {"restitution": 0.5, "mu": 0.5, "ks": 5e5, "kn": 1e6}},
    "material": {"density": 2500.0},
    "particles": {"list": [{"radius": 0.3, "position": [0, 0]}]}})";
  const std::string b =
      R"({"particles":{"list":[{"position":[0.0,0],"radius":0.3}]},"contact":{"particle_particle":)"
      R"({"kn":1000000,"ks":500000,"mu":0.5,"restitution":0.5}},"time":{"end":1.0,"dt":0.0001}})";
  const Scene sa = load_scene_text(a, "scene.json");
  const Scene sb = load_scene_text(b, "scene.json");
  const Scene sc = load_scene_text(kMinimal, "scene.json");
  EXPECT_EQ(sa.canonical_json, sb.canonical_json);
  EXPECT_EQ(sa.canonical_json, sc.canonical_json);  // material.density 2500 is the default
  EXPECT_NE(sa.canonical_json, load_scene_text(a, "other.json").canonical_json);  // name differs
}

TEST(SceneCanonical, ContainsDefaultsAndReloadsToItself) {
  const Scene s = load_scene_text(kMinimal, "dir/settle.json");
  const nlohmann::json c = nlohmann::json::parse(s.canonical_json);
  EXPECT_EQ(c.at("name"), "settle");
  EXPECT_EQ(c.at("description"), "");
  EXPECT_EQ(c.at("gravity"), nlohmann::json::array({0.0, -9.81}));
  EXPECT_EQ(c.at("material").at("density"), 2500.0);
  EXPECT_EQ(c.at("particles").at("list").at(0).at("velocity"), nlohmann::json::array({0.0, 0.0}));
  EXPECT_EQ(c.at("particles").at("list").at(0).at("fixed"), false);
  EXPECT_EQ(c.at("contact").at("particle_wall"), c.at("contact").at("particle_particle"));
  EXPECT_EQ(c.at("geometry").at("walls"), nlohmann::json::array());
  EXPECT_EQ(c.at("time").at("output_interval"), 0.05);
  EXPECT_EQ(c.at("watchdog").at("check_every"), 50);
  EXPECT_EQ(c.at("output").at("front_direction"), nlohmann::json::array({1.0, 0.0}));
  EXPECT_FALSE(c.contains("water"));   // absent optional blocks stay absent
  EXPECT_FALSE(c.contains("damping"));
  EXPECT_FALSE(c.contains("start"));
  EXPECT_FALSE(c.contains("domain"));
  const Scene again = load_scene_text(s.canonical_json, "elsewhere.json");
  EXPECT_EQ(again.canonical_json, s.canonical_json);
}

}  // namespace
}  // namespace debrisbox

namespace debrisbox {
namespace {

// Found by fuzzing (tests/fuzz/regressions/fuzz_scene_loader/): 100 000 nested arrays overflowed the stack
// when the error message printed the value (nlohmann's dump() recurses per level), and so did a deeply
// nested override value or a --set pointer of 80 000 tokens. Deep nesting is now refused, quickly.
TEST(SceneErrors, DeepNestingIsRefusedInsteadOfOverflowingTheStack) {
  const std::string deep = std::string(100000, '[') + std::string(100000, ']');
  const SceneError e = load_error(R"({"name": )" + deep + "}");
  EXPECT_EQ(e.json_path().rfind("/name/0/0/0", 0), 0u) << e.json_path();
  EXPECT_CONTAINS(e.expected(), "at most 100 levels");
  const std::string nested_value = std::string(20000, '[') + std::string(20000, ']');
  const SceneError o = load_error(kMinimal, {Override{"/description", nested_value}});
  EXPECT_CONTAINS(o.expected(), "at most 100 levels");
  std::string pointer;
  for (int i = 0; i < 80000; ++i) pointer += "/a";
  const SceneError p = load_error(kMinimal, {Override{pointer, "1"}});
  EXPECT_EQ(p.json_path(), "--set");
  EXPECT_CONTAINS(p.expected(), "at most 100 tokens");
}

}  // namespace
}  // namespace debrisbox
