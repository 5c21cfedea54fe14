// The JSON text of a scene and its `--set` overrides (src/scene/scene_json.h), on JSON trees alone: the strict
// parse (duplicate keys, depth, line and column of a syntax error), parse_override's syntax, and apply_override
// for every pointer form, the blocks it creates and each refusal with the pointer it names (SceneError: exit 2).
#include "scene/scene_json.h"

#include <gtest/gtest.h>

#include <string>

#include <nlohmann/json.hpp>

#include "common/scene_error.h"
#include "unit/support/expect.h"

namespace debrisbox {
namespace {

using nlohmann::json;
using test_support::scene_error_of;

json applied(json root, const std::string& text) {
  apply_override(root, parse_override(text), "s.json");
  return root;
}

SceneError override_refusal(const json& root, const std::string& text) {
  return scene_error_of([&] { applied(root, text); });
}

const json kScene = json::parse(R"({"time": {"dt": 0.001, "end": 2},
  "gravity": [0, -9.81],
  "particles": {"list": [{"position": [0, 1], "radius": 0.3}, {"position": [1, 1], "radius": 0.2}]},
  "name": "box"})");

// ---- parse_scene_json ----------------------------------------------------------------------------

TEST(ParseSceneJson, ReturnsTheTreeOfValidText) {
  const json j = parse_scene_json(R"({"a": [1, {"b": true}], "c": "x"})", "s.json");
  EXPECT_EQ(j.at("a").at(1).at("b"), true);
  EXPECT_EQ(j.at("c"), "x");
}

TEST(ParseSceneJson, ADuplicateKeyIsRefusedAtItsPathInsideArrays) {
  const SceneError e = scene_error_of([] { parse_scene_json(R"({"p": [{"r": 1}, {"r": 1, "r": 2}]})", "s.json"); });
  EXPECT_EQ(e.file(), "s.json");
  EXPECT_EQ(e.json_path(), "/p/1/r");
  EXPECT_EQ(e.expected(), "each key at most once in an object");
  EXPECT_EQ(e.found(), "a second \"r\"");
  EXPECT_EQ(scene_error_of([] { parse_scene_json(R"({"a/b": {"k": 1, "k": 1}})", "s.json"); }).json_path(), "/a~1b/k")
      << "the path's tokens are escaped";
}

TEST(ParseSceneJson, ASyntaxErrorNamesItsLineAndColumn) {
  const SceneError e = scene_error_of([] { parse_scene_json("{\n  \"a\": 1,\n  \"b\": 1e400\n}", "s.json"); });
  EXPECT_EQ(e.json_path(), "");
  EXPECT_EQ(e.expected(), "valid JSON");
  EXPECT_CONTAINS(e.found(), "number overflow");
  EXPECT_CONTAINS(e.found(), "at line 3, column 8") << "where the number starts";
  EXPECT_EQ(e.found().find("[json.exception"), std::string::npos) << "nlohmann's prefix is stripped";
}

TEST(ParseSceneJson, NestingDeeperThanAHundredLevelsIsRefused) {
  EXPECT_NO_THROW(parse_scene_json(std::string(100, '[') + std::string(100, ']'), "s.json"));
  const SceneError e = scene_error_of([] { parse_scene_json(std::string(101, '[') + std::string(101, ']'), "s.json"); });
  EXPECT_EQ(e.expected(), "at most 100 levels of nested arrays and objects");
  std::string hundred_levels;
  for (int i = 0; i < 100; ++i) hundred_levels += "/0";
  EXPECT_EQ(e.json_path(), hundred_levels) << "the array the 101st level opens in";
}

// ---- parse_override ------------------------------------------------------------------------------

TEST(ParseOverride, SplitsAtTheFirstEqualsSign) {
  const Override o = parse_override("/description=a=b");
  EXPECT_EQ(o.pointer, "/description");
  EXPECT_EQ(o.value, "a=b");
  EXPECT_EQ(o.scene, "");
  EXPECT_EQ(parse_override("/name=").value, "") << "an empty value is a value";
}

TEST(ParseOverride, RefusesTextThatIsNotPointerEqualsValue) {
  for (const char* bad : {"/contact/particle_particle/mu", "contact/mu=0.3", "=3", ""}) {
    const SceneError e = scene_error_of([&] { parse_override(bad); });
    EXPECT_EQ(e.file(), "") << bad;
    EXPECT_EQ(e.json_path(), "--set") << bad;
    EXPECT_EQ(e.expected(), "/json/pointer=value") << bad;
    EXPECT_EQ(e.found(), "\"" + std::string(bad) + "\"");
  }
  const SceneError tilde = scene_error_of([] { parse_override("/a~2b=1"); });
  EXPECT_EQ(tilde.expected(), "/json/pointer=value (in the pointer, \"~\" must be followed by 0 or 1)");
  EXPECT_THROW(parse_override("/a~=1"), SceneError) << "a tilde at the end";
}

// ---- apply_override: what it sets ---------------------------------------------------------------

TEST(ApplyOverride, AValueThatParsesAsJsonIsThatJsonElseAPlainString) {
  EXPECT_EQ(applied(kScene, "/time/dt=0.002").at("time").at("dt"), 0.002);
  EXPECT_EQ(applied(kScene, "/time/allow_unstable_dt=true").at("time").at("allow_unstable_dt"), true);
  EXPECT_EQ(applied(kScene, "/name=hello world").at("name"), "hello world");
  EXPECT_EQ(applied(kScene, "/name=\"3\"").at("name"), "3") << "a quoted number is a string";
  EXPECT_EQ(applied(kScene, "/name=3").at("name"), 3);
  EXPECT_EQ(applied(kScene, "/gravity=[1, -2]").at("gravity"), json::array({1, -2}));
  EXPECT_EQ(applied(kScene, R"(/time={"dt": 5})").at("time"), json::parse(R"({"dt": 5})")) << "the block replaced whole";
  EXPECT_EQ(applied(kScene, "/name={not json").at("name"), "{not json");
}

TEST(ApplyOverride, ArrayElementsAreReachedByIndex) {
  const json j = applied(applied(kScene, "/particles/list/1/radius=0.25"), "/gravity/0=1.5");
  EXPECT_EQ(j.at("particles").at("list").at(1).at("radius"), 0.25);
  EXPECT_EQ(j.at("particles").at("list").at(0).at("radius"), 0.3);
  EXPECT_EQ(j.at("gravity"), json::array({1.5, -9.81}));
  EXPECT_EQ(applied(kScene, "/particles/list/0=7").at("particles").at("list").at(0), 7) << "a whole element";
}

TEST(ApplyOverride, MissingBlocksAreCreatedOnTheWay) {
  const json j = applied(kScene, "/water/drag/gap=0.01");
  EXPECT_EQ(j.at("water"), json::parse(R"({"drag": {"gap": 0.01}})"));
  json partly = applied(kScene, "/time/watch/every=5");
  EXPECT_EQ(partly.at("time").at("dt"), 0.001) << "an existing block keeps its other keys";
  EXPECT_EQ(partly.at("time").at("watch").at("every"), 5);
}

TEST(ApplyOverride, NullRemovesAnObjectsKeyButSetsAnArrayElement) {
  const json j = applied(kScene, "/time/end=null");
  EXPECT_FALSE(j.at("time").contains("end"));
  EXPECT_EQ(j.at("time").at("dt"), 0.001);
  EXPECT_EQ(applied(kScene, "/water=null"), kScene) << "removing a key that is not there changes nothing";
  EXPECT_TRUE(applied(kScene, "/gravity/1=null").at("gravity").at(1).is_null());
}

TEST(ApplyOverride, EscapedTokensAndTheEmptyKey) {
  const json j = applied(json::object(), "/a~1b/c~0d=1");
  EXPECT_EQ(j, json::parse(R"({"a/b": {"c~d": 1}})"));
  EXPECT_EQ(applied(json::object(), "/=2"), json::parse(R"({"": 2})")) << "\"/\" is the key \"\" of the root";
}

TEST(ApplyOverride, OverridesApplyInOrder) {
  json j = kScene;
  for (const char* text : {"/time/end=3", "/time/end=4", "/time/end=null", "/time/end=5"}) {
    apply_override(j, parse_override(text), "s.json");
  }
  EXPECT_EQ(j.at("time").at("end"), 5);
}

// ---- apply_override: refusals --------------------------------------------------------------------

TEST(ApplyOverride, AMalformedPointerIsRefusedAsSyntax) {
  const SceneError e = scene_error_of([] {
    json j = kScene;
    apply_override(j, Override{"time/dt", "1"}, "s.json");
  });
  EXPECT_EQ(e.file(), "");
  EXPECT_EQ(e.json_path(), "--set");
  EXPECT_EQ(e.expected(), "/json/pointer=value");
  EXPECT_EQ(e.found(), "\"time/dt=1\"");
}

TEST(ApplyOverride, AnIndexOutOfRangeOrNotAnIndexIsRefusedNamingThePointer) {
  const SceneError e = override_refusal(kScene, "/particles/list/5/radius=0.2");
  EXPECT_EQ(e.file(), "s.json");
  EXPECT_EQ(e.json_path(), "/particles/list/5/radius");
  EXPECT_EQ(e.expected(), "an existing path");
  EXPECT_EQ(e.found(), "--set /particles/list/5/radius: /particles/list is an array of 2 elements, it has no element \"5\"");
  EXPECT_EQ(override_refusal(kScene, "/gravity/-=1").found(),
            "--set /gravity/-: /gravity is an array of 2 elements, it has no element \"-\"")
      << "no appending";
  EXPECT_EQ(override_refusal(kScene, "/gravity/01=1").json_path(), "/gravity/01") << "no leading zero";
  EXPECT_EQ(override_refusal(json::parse(R"({"a": [1]})"), "/a/x=1").found(),
            "--set /a/x: /a is an array of 1 element, it has no element \"x\"");
}

TEST(ApplyOverride, APathThroughAValueThatIsNotAContainerIsRefused) {
  const SceneError e = override_refusal(kScene, "/time/dt/x=1");
  EXPECT_EQ(e.json_path(), "/time/dt/x");
  EXPECT_EQ(e.found(), "--set /time/dt/x: /time/dt is a number (0.001), not an object or array");
  EXPECT_EQ(override_refusal(kScene, "/name/first=1").found(),
            "--set /name/first: /name is a string (\"box\"), not an object or array");
  EXPECT_EQ(override_refusal(json(true), "/a=1").found(), "--set /a: / is a boolean (true), not an object or array")
      << "the root itself";
}

TEST(ApplyOverride, AnOutOfRangeNumberOrADuplicateKeyInTheValueIsRefused) {
  const SceneError big = override_refusal(kScene, "/time/end=1e999");
  EXPECT_EQ(big.json_path(), "/time/end");
  EXPECT_EQ(big.expected(), "a finite number");
  EXPECT_EQ(big.found(), "\"1e999\" (out of range)");
  const SceneError dup = override_refusal(kScene, R"(/damping={"rotational": 1, "rotational": 2})");
  EXPECT_EQ(dup.json_path(), "/damping/rotational") << "the value's own path under the pointer";
  EXPECT_EQ(dup.found(), "a second \"rotational\"");
}

TEST(ApplyOverride, APointerOfMoreThanAHundredTokensIsRefused) {
  std::string pointer;
  for (int i = 0; i < 100; ++i) pointer += "/a";
  EXPECT_NO_THROW(applied(json::object(), pointer + "=1"));
  const SceneError e = override_refusal(json::object(), pointer + "/a=1");
  EXPECT_EQ(e.json_path(), "--set");
  EXPECT_EQ(e.expected(), "a JSON pointer of at most 100 tokens");
  EXPECT_EQ(e.found(), "101 tokens");
}

TEST(ApplyOverride, ARefusalLeavesTheMessageAUserSees) {
  const SceneError e = override_refusal(kScene, "/time/dt/x=1");
  EXPECT_EQ(std::string(e.what()),
            "s.json: /time/dt/x: expected an existing path, found --set /time/dt/x: /time/dt is a number (0.001), not an "
            "object or array");
}

}  // namespace
}  // namespace debrisbox
