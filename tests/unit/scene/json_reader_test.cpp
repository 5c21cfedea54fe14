// Typed, range-checked reads of a scene's JSON (src/scene/json_reader.h): the rules and how they are said, the
// unknown-key refusal with its suggestion, each read's refusal at its JSON pointer, and the effective JSON the
// reads write (defaults filled in).
#include "scene/json_reader.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/scene_error.h"
#include "unit/support/expect.h"

namespace debrisbox {
namespace {

using nlohmann::json;
using test_support::scene_error_of;

const std::string kFile = "r.json";

TEST(NumberRule, AcceptsItsIntervalAndSaysIt) {
  EXPECT_TRUE(NumberRule::positive().accepts(1e-300));
  EXPECT_FALSE(NumberRule::positive().accepts(0.0));
  EXPECT_TRUE(NumberRule::non_negative().accepts(0.0));
  EXPECT_FALSE(NumberRule::any().accepts(std::numeric_limits<double>::infinity())) << "never a non-finite number";
  const NumberRule half_open = NumberRule::interval(0.0, true, 1.0, false);
  EXPECT_FALSE(half_open.accepts(0.0));
  EXPECT_TRUE(half_open.accepts(1.0));
  EXPECT_EQ(half_open.describe(""), "a number in (0, 1]");
  EXPECT_EQ(NumberRule::positive().describe("N/m"), "a number > 0 (N/m)");
  EXPECT_EQ(NumberRule::at_least(2.5e-4, "time.dt").describe("s"), "a number >= time.dt = 0.00025 (s)");
  EXPECT_EQ(NumberRule::interval(0, false, 5, true, "", "time.end").describe(""), "a number >= 0 and < time.end = 5");
  EXPECT_EQ(NumberRule::any().describe(""), "a number");
}

TEST(IntRuleAndVectorRule, SayTheirBounds) {
  EXPECT_EQ(IntRule{}.describe(), "an integer");
  EXPECT_EQ(IntRule::int_at_least(1).describe(), "an integer in [1, 2147483647]");
  EXPECT_EQ((IntRule{0, std::numeric_limits<std::int64_t>::max()}).describe(), "an integer >= 0");
  const VectorRule speed = VectorRule::speed_at_most(10.0);
  EXPECT_TRUE(speed.accepts({6.0, 8.0})) << "the length, 10, not a component";
  EXPECT_FALSE(speed.accepts({6.0, 8.000001}));
  EXPECT_EQ(speed.describe(), "a velocity [x, y] of at most 10 m/s");
  EXPECT_EQ(speed.describe_found({3.0, 4.0}), "speed 5 m/s");
  EXPECT_EQ(VectorRule::point_within(1e7).describe(), "a point [x, y] within 1e+07 m of the origin");
  EXPECT_FALSE(VectorRule::point_within(1e308).accepts({1e308, 1e308})) << "the length 1.4e308, without overflow";
  EXPECT_EQ(VectorRule::any().describe(), "an array [x, y]");
}

TEST(JsonReader, AnUnknownKeyIsRefusedListingTheKeysSortedWithTheNearest) {
  const json in = json::parse(R"({"kn": 1, "mu": 0.5, "restitucion": 0.5})");
  JsonReader r(in, kFile, "/contact/particle_particle");
  const SceneError e = scene_error_of([&] { r.expect_object({"kn", "mu", "restitution", "eta_n"}); });
  EXPECT_EQ(e.file(), "r.json");
  EXPECT_EQ(e.json_path(), "/contact/particle_particle/restitucion");
  EXPECT_EQ(e.expected(), "one of the keys: eta_n, kn, mu, restitution");
  EXPECT_EQ(e.found(), "unknown key \"restitucion\" (did you mean \"restitution\"?)");
  const json slashed = json::parse(R"({"a/b": 1})");
  JsonReader s(slashed, kFile, "");
  EXPECT_EQ(scene_error_of([&] { s.expect_object({"ab"}); }).json_path(), "/a~1b") << "the token escaped";
  const json not_object = json::parse("[1]");
  JsonReader t(not_object, kFile, "/time");
  const SceneError typed = scene_error_of([&] { t.expect_object({"dt"}, "an object {\"dt\", ...}"); });
  EXPECT_EQ(typed.expected(), "an object {\"dt\", ...}");
  EXPECT_EQ(typed.found(), "[1]");
}

TEST(JsonReader, EachReadIsRefusedAtItsPathSayingWhatWasFound) {
  const json in = json::parse(R"({"n": "x", "i": 2.5, "big": 3000000000, "neg": -1, "b": 1, "s": "", "v": [1, 2, 3],
                                  "w": [1, "a"], "a": [], "fast": [30, 40]})");
  JsonReader r(in, kFile, "/o");
  r.expect_object({"n", "i", "big", "neg", "b", "s", "v", "w", "a", "fast", "missing"});
  const auto error = [&](auto&& read) { return scene_error_of(read); };
  SceneError e = error([&] { r.number("n", NumberRule::positive(), "m"); });
  EXPECT_EQ(e.json_path(), "/o/n");
  EXPECT_EQ(e.expected(), "a number > 0 (m)");
  EXPECT_EQ(e.found(), "\"x\"");
  EXPECT_EQ(error([&] { r.number("missing", NumberRule::any()); }).found(), "nothing");
  EXPECT_EQ(error([&] { r.integer("i", IntRule{}); }).found(), "2.5 (not an integer)");
  EXPECT_EQ(error([&] { r.integer("big", IntRule::int_at_least(0)); }).expected(), "an integer in [0, 2147483647]");
  EXPECT_EQ(error([&] { r.integer("neg", IntRule::int_at_least(0)); }).expected(), "an integer >= 0");
  EXPECT_EQ(error([&] { r.uint64_or("neg", 1); }).expected(), "an integer >= 0");
  EXPECT_EQ(error([&] { r.boolean_or("b", false); }).expected(), "true or false");
  EXPECT_EQ(error([&] { r.string("s", true); }).expected(), "a non-empty string");
  EXPECT_EQ(error([&] { r.vec2("v", "m"); }).found(), "[1,2,3] (3 elements)");
  EXPECT_EQ(error([&] { r.vec2("w"); }).json_path(), "/o/w/1") << "the element that is not a number";
  EXPECT_EQ(error([&] { r.array("a", 1); }).found(), "[] (0 elements)");
  EXPECT_EQ(error([&] { r.array("a", 2); }).expected(), "an array of at least 2 elements");
  const SceneError fast = error([&] { r.vec2("fast", VectorRule::speed_at_most(10.0), "m/s"); });
  EXPECT_EQ(fast.expected(), "a velocity [x, y] of at most 10 m/s");
  EXPECT_EQ(fast.found(), "[30,40] (speed 50 m/s)");
}

TEST(JsonReader, TheOutputHoldsWhatWasReadAndTheDefaultsUsed) {
  const json in = json::parse(R"({"time": {"dt": 0.001}, "list": [{"r": 1}, {"r": 2}]})");
  json out;
  JsonReader root(in, kFile, "", &out);
  root.expect_object({"time", "list", "damping", "name", "gravity"});
  const JsonReader time = root.object("time", {"dt", "end"});
  EXPECT_EQ(time.number("dt", NumberRule::positive()), 0.001);
  EXPECT_EQ(time.number_or("end", 3.0, NumberRule::positive()), 3.0);
  EXPECT_FALSE(time.has("end"));
  const JsonReader damping = root.object_or_empty("damping", {"translational"});
  EXPECT_EQ(damping.number_or("translational", 0.0, NumberRule::any()), 0.0);
  EXPECT_EQ(root.string_or("name", "box"), "box");
  EXPECT_EQ(root.vec2_or("gravity", {0.0, -9.81}).y, -9.81);
  for (JsonReader& e : root.array("list")) {
    e.expect_object({"r", "fixed"});
    e.number("r", NumberRule::positive());
    e.boolean_or("fixed", false);
  }
  EXPECT_EQ(out, json::parse(R"({"time": {"dt": 0.001, "end": 3.0}, "damping": {"translational": 0.0},
      "name": "box", "gravity": [0.0, -9.81], "list": [{"r": 1, "fixed": false}, {"r": 2, "fixed": false}]})"));
  root.set_output("name", "other");
  EXPECT_EQ(out.at("name"), "other");
}

TEST(JsonReader, ReadingAnUndeclaredKeyIsAProgrammingError) {
  const json in = json::parse(R"({"a": 1})");
  JsonReader r(in, kFile, "");
  r.expect_object({"a"});
  EXPECT_THROW(r.number("b", NumberRule::any()), std::logic_error);
}

TEST(JsonReader, ShowCutsLongValuesWithoutSplittingACharacter) {
  EXPECT_EQ(JsonReader::show(json::parse(R"({"a": [1, 2]})")), R"({"a":[1,2]})");
  const std::string shown = JsonReader::show(json(std::string(100, 'a')));
  EXPECT_EQ(shown.size(), 60u);
  EXPECT_EQ(shown.substr(57), "...");
  const std::string accented = JsonReader::show(json(std::string(55, 'a') + "\u00e9\u00e9\u00e9"));
  EXPECT_EQ(accented, "\"" + std::string(55, 'a') + "...") << "the cut moves back before the character it would split";
  EXPECT_EQ(json_quote("say \"hi\""), R"("say \"hi\"")");
}

TEST(JsonReader, EditDistanceCountsAnAdjacentSwapAsOneEdit) {
  EXPECT_EQ(JsonReader::edit_distance("kn_", "kn"), 1u);
  EXPECT_EQ(JsonReader::edit_distance("kitten", "sitting"), 3u);
  EXPECT_EQ(JsonReader::edit_distance("", "abc"), 3u);
  EXPECT_EQ(JsonReader::edit_distance("same", "same"), 0u);
  EXPECT_EQ(JsonReader::edit_distance("edn", "end"), 1u);
}

TEST(JsonReader, SuggestsOnlyWhenCloseIgnoringCase) {
  const std::vector<std::string_view> keys = {"kn", "ks", "mu", "eta_n", "eta_s", "restitution"};
  EXPECT_EQ(JsonReader::suggest("kn_", keys), "kn");
  EXPECT_EQ(JsonReader::suggest("KN", keys), "kn");
  EXPECT_EQ(JsonReader::suggest("restitucion", keys), "restitution");
  EXPECT_EQ(JsonReader::suggest("resitution", keys), "restitution");
  EXPECT_EQ(JsonReader::suggest("edn", {"dt", "end", "output_interval"}), "end");
  EXPECT_FALSE(JsonReader::suggest("friction", keys).has_value());
  EXPECT_FALSE(JsonReader::suggest("zz", keys).has_value());
}

TEST(JsonReader, EscapesPointerTokens) {
  EXPECT_EQ(JsonReader::escape_token("a/b~c"), "a~1b~0c");
  const json in = json::object();
  JsonReader r(in, kFile, "/p");
  EXPECT_EQ(r.key_path("x/y"), "/p/x~1y");
  EXPECT_EQ(r.index_path(3), "/p/3");
}

}  // namespace
}  // namespace debrisbox
