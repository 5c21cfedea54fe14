// The spec of `debrisbox calibrate` (src/app/calibrate/calibrate_spec.h): a good spec read with its defaults, the
// parameters' values at unit coordinates (linear, log, a choice's options), and every malformed spec refused with
// its file, its JSON path and what was expected.
#include "app/calibrate/calibrate_spec.h"

#include <gtest/gtest.h>

#include <cmath>

#include "unit/support/expect.h"
#include "unit/support/temp_dir.h"

namespace debrisbox {
namespace {

using test_support::scene_error_of;
using test_support::TempDir;
using test_support::write_text;

const char* const kScene = R"({"name": "drop", "particles": {"list": [{"position": [0, 0.5], "radius": 0.1}]},
    "contact": {"particle_particle": {"kn": 1e6, "ks": 5e5, "mu": 0.5, "restitution": 0.5}},
    "time": {"dt": 1e-4, "end": 0.05, "output_interval": 0.01}})";

std::string spec_with(const std::string& parameters, const std::string& targets, const std::string& more = "") {
  return R"({"name": "s", "scenes": ["drop.json"], "parameters": [)" + parameters + R"(], "targets": [)" + targets +
         "]" + more + "}";
}

const std::string kRange = R"({"name": "e", "set": ["/contact/particle_particle/restitution"], "range": [0.2, 0.8]})";
const std::string kTarget = R"({"name": "v", "path": "final.mean_speed", "below": 0.5})";

TEST(CalibrateSpec, AGoodSpecIsReadWithItsDefaults) {
  TempDir dir("calibrate_spec");
  write_text(dir / "drop.json", kScene);
  const std::string log = R"({"name": "kn", "set": ["/contact/particle_particle/kn", "drop:/contact/particle_particle/ks"],
      "range": [1e5, 1e7], "scale": "log"})";
  const std::string choice = R"({"name": "law", "choice": {"eta": {"/contact/particle_particle/mu": 0.3},
      "e": {"/contact/particle_particle/mu": 0.6}}})";
  write_text(dir / "s.json", spec_with(kRange + "," + log + "," + choice,
                                       kTarget + R"(, {"name": "w", "path": "x.y", "value": 3, "tolerance": 0.5},
                                                 {"name": "n", "path": "x.z", "sign": "negative"},
                                                 {"name": "l", "path": "x.q", "less_than": "w"})",
                                       R"(, "fixed": {"drop:/damping/form": "mass_proportional"})"));
  const CalibrationSpec s = load_calibration_spec((dir / "s.json").string());
  EXPECT_EQ(s.scene_names, (std::vector<std::string>{"drop"}));
  ASSERT_EQ(s.parameters.size(), 3u);
  EXPECT_DOUBLE_EQ(s.parameters[0].number_at(0.5), 0.5);
  EXPECT_NEAR(s.parameters[1].number_at(0.5), 1e6, 1e-6);
  EXPECT_EQ(s.parameters[1].sets_at(1.0).size(), 2u);
  EXPECT_EQ(s.parameters[2].option_names, (std::vector<std::string>{"e", "eta"}));  // in key order
  EXPECT_EQ(s.parameters[2].text_at(0.2), "e");
  EXPECT_EQ(s.parameters[2].text_at(1.0), "eta");
  EXPECT_EQ(s.parameters[2].sets_at(1.0).front().second, "0.3");
  ASSERT_EQ(s.targets.size(), 4u);
  EXPECT_EQ(s.targets[0].scene, "drop");
  EXPECT_EQ(s.targets[0].kind, TargetKind::below);
  EXPECT_EQ(s.targets[0].scale, 0.5);  // the bound's size
  EXPECT_EQ(s.targets[1].scale, 0.5);  // the tolerance
  EXPECT_EQ(s.targets[2].kind, TargetKind::below);
  EXPECT_EQ(s.targets[2].scale, 1.0);
  EXPECT_EQ(s.targets[3].other, "w");
  ASSERT_EQ(s.fixed.size(), 1u);
  EXPECT_EQ(s.fixed[0].first, "drop:/damping/form");
  EXPECT_EQ(s.fixed[0].second, "\"mass_proportional\"");
  EXPECT_EQ(s.seeds, 1);
  EXPECT_EQ(s.start, 8);
  EXPECT_EQ(s.rounds, 3);
}

TEST(CalibrateSpec, AMalformedSpecIsRefusedNamingItsPath) {
  TempDir dir("calibrate_spec");
  write_text(dir / "drop.json", kScene);
  const std::string choice_one = R"({"name": "c", "choice": {"a": {"/time/dt": 1e-4}}})";
  const std::string choice_other = R"({"name": "c", "choice": {"a": {"/time/dt": 1e-4}, "b": {"/time/end": 1}}})";
  const struct {
    std::string spec, path, expected;
  } cases[] = {
      {spec_with(kRange, kTarget, R"(, "sedes": 2)"), "/sedes", "did you mean \"seeds\""},
      {R"({"scenes": ["none.json"], "parameters": [)" + kRange + "], \"targets\": [" + kTarget + "]}", "/scenes/0", "a scene file"},
      {spec_with(R"({"name": "e", "set": ["/a"], "range": [0.5, 0.5]})", kTarget), "/parameters/0/range/1", "a number > lo"},
      {spec_with(R"({"name": "e", "set": ["/a"], "range": [0.8, 0.2]})", kTarget), "/parameters/0/range/1", "a number > lo"},
      {spec_with(R"({"name": "e", "set": ["/a"], "range": [0, 1], "scale": "log"})", kTarget), "/parameters/0/range/0", "> 0 for a log range"},
      {spec_with(R"({"name": "e", "set": ["a"], "range": [0, 1]})", kTarget), "/parameters/0/set/0", "[SCENE:]/json/pointer, found \"a\""},
      {spec_with(R"({"name": "e", "set": [], "range": [0, 1]})", kTarget), "/parameters/0/set", "the pointers this parameter sets, found [] (0 elements)"},
      {spec_with(R"({"name": "e", "range": [0, 1], "choice": {}})", kTarget), "/parameters/0", "either \"set\" with \"range\", or \"choice\""},
      {spec_with(choice_one, kTarget), "/parameters/0/choice", "at least two options"},
      {spec_with(choice_other, kTarget), "/parameters/0/choice/b", "the pointers every option of the choice sets"},
      {spec_with(kRange + "," + kRange, kTarget), "/parameters/1/name", "a name no other has"},
      {spec_with(kRange, R"({"name": "v", "path": "a", "value": 1, "below": 2})"), "/targets/0", "exactly one of"},
      {spec_with(kRange, R"({"name": "v", "path": "a"})"), "/targets/0", "exactly one of"},
      {spec_with(kRange, R"({"name": "v", "scene": "other", "path": "a", "value": 1})"), "/targets/0/scene", "one of the spec's scenes (drop)"},
      {spec_with(kRange, R"({"name": "v", "path": "a", "sign": "up"})"), "/targets/0/sign", "\"negative\" or \"positive\""},
      {spec_with(kRange, R"({"name": "v", "path": "a", "less_than": "v"})"), "/targets/0/less_than", "the name of another target"},
      {spec_with(kRange, R"({"name": "v", "path": "a", "value": 1, "scale": 0})"), "/targets/0/scale", "a number > 0"},
      {spec_with(kRange, kTarget, R"(, "search": {"start": 1})"), "/search/start", "an integer"},
      {spec_with(kRange, kTarget, R"(, "fixed": {"damping": 1})"), "/fixed/damping", "[SCENE:]/json/pointer"},
      {spec_with(kRange, kTarget, R"(, "fixed": [1])"), "/fixed", "an object"},
  };
  for (const auto& c : cases) {
    write_text(dir / "bad.json", c.spec);
    const SceneError e = scene_error_of([&] { load_calibration_spec((dir / "bad.json").string()); });
    EXPECT_EQ(e.json_path(), c.path) << c.spec << "\n" << e.what();
    EXPECT_CONTAINS(e.what(), c.expected);
    EXPECT_EQ(e.file(), (dir / "bad.json").string()) << c.spec;
  }
  write_text(dir / "broken.json", "{\"name\": ");
  EXPECT_CONTAINS(scene_error_of([&] { load_calibration_spec((dir / "broken.json").string()); }).what(), "malformed JSON");
}

}  // namespace
}  // namespace debrisbox
