// The loader's limits of physical sense (src/scene/load_scene.cpp, docs/scene-format.md "Input limits"):
// points within 1e7 m of the origin, speeds <= 1e4 m/s, radii in [1e-6, 1e3] m, at most 1e6 wall elements
// (counted before any wall is split) and 1e7 particles. Each value beyond a limit is refused with its exact
// JSON path and a message naming the limit and the value; each value at the limit loads. None of these loads
// builds anything large, so each refusal takes milliseconds (nothing here asserts a time: run the tests).
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "common/scene_error.h"
#include "scene/load_scene.h"

namespace debrisbox {
namespace {

::testing::AssertionResult contains(const std::string& text, const std::string& part) {
  if (text.find(part) != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "\"" << text << "\"\n    does not contain \"" << part << "\"";
}
#define EXPECT_CONTAINS(text, part) EXPECT_TRUE(contains((text), (part)))

// One listed disk above a 10 m floor.
const char* const kListed = R"({
  "particles": {"list": [{"position": [0, 1], "radius": 0.3}]},
  "geometry": {"walls": [{"name": "floor", "points": [[-5, 0], [5, 0]]}]},
  "contact": {"particle_particle": {"kn": 1e6, "ks": 5e5, "mu": 0.5, "restitution": 0.5},
              "particle_wall": {"kn": 1e6, "ks": 5e5, "mu": 0.5, "restitution": 0.5}},
  "time": {"dt": 1e-4, "end": 1}
})";

// Ten generated disks in a 10 m square.
const char* const kGenerated = R"({
  "particles": {"generator": {"region": {"min": [0, 0], "max": [10, 10]}, "count": 10,
                "median_radius": 0.3, "sigma": 0.2, "min_radius": 0.2, "max_radius": 0.4}},
  "contact": {"particle_particle": {"kn": 1e6, "ks": 5e5, "mu": 0.5, "restitution": 0.5}},
  "time": {"dt": 1e-4, "end": 1}
})";

std::vector<Override> sets(const std::vector<std::string>& texts) {
  std::vector<Override> out;
  for (const std::string& t : texts) out.push_back(parse_override(t));
  return out;
}

Scene load(const char* text, const std::vector<std::string>& overrides) {
  return load_scene_text(text, "limits.json", sets(overrides));
}

SceneError load_error(const char* text, const std::vector<std::string>& overrides) {
  try {
    load(text, overrides);
  } catch (const SceneError& e) {
    return e;
  }
  ADD_FAILURE() << "expected a SceneError, the scene loaded";
  return SceneError("", "<no error>", "", "");
}

// ---- speeds ------------------------------------------------------------------------------------

TEST(InputLimits, AbsurdListedSpeedIsRefusedAtItsVelocity) {
  const SceneError e = load_error(kListed, {"/particles/list/0/velocity=[1e200, 0]"});
  EXPECT_EQ(e.json_path(), "/particles/list/0/velocity");
  EXPECT_EQ(e.expected(), "a velocity [x, y] of at most 10000 m/s");
  EXPECT_EQ(e.found(), "[1e+200,0] (speed 1e+200 m/s)");
  EXPECT_CONTAINS(std::string(e.what()), "limits.json: /particles/list/0/velocity: expected a velocity");
}

TEST(InputLimits, SpeedIsTheLengthOfTheVelocityNotAComponent) {
  // Both components below 1e4 m/s, the speed above: refused. The speed of exactly 1e4 m/s loads.
  const SceneError e = load_error(kListed, {"/particles/list/0/velocity=[6000, 8001]"});
  EXPECT_EQ(e.json_path(), "/particles/list/0/velocity");
  EXPECT_CONTAINS(e.found(), "(speed 10000.8 m/s)");
  EXPECT_EQ(load(kListed, {"/particles/list/0/velocity=[6000, -8000]"}).particles.list[0].velocity.y, -8000.0);
  EXPECT_EQ(load(kListed, {"/particles/list/0/velocity=[0, 1e4]"}).particles.list[0].velocity.y, 1e4);
}

TEST(InputLimits, GeneratorVelocityIsLimitedLikeAListedOne) {
  const SceneError e = load_error(kGenerated, {"/particles/generator/velocity=[0, -2e4]"});
  EXPECT_EQ(e.json_path(), "/particles/generator/velocity");
  EXPECT_EQ(e.expected(), "a velocity [x, y] of at most 10000 m/s");
  EXPECT_CONTAINS(e.found(), "(speed 20000 m/s)");
  EXPECT_EQ(load(kGenerated, {"/particles/generator/velocity=[0, -1e4]"}).particles.generator->velocity.y, -1e4);
}

// ---- positions ---------------------------------------------------------------------------------

TEST(InputLimits, WallPointTypedWithAnExponentIsRefusedAtThePoint) {
  // The issue's typo: 1.08e8 for 108. Refused at the point, before any element is counted or split.
  const SceneError e = load_error(kListed, {"/geometry/walls/0/points/1=[1.08e8, 0]"});
  EXPECT_EQ(e.json_path(), "/geometry/walls/0/points/1");
  EXPECT_EQ(e.expected(), "a point [x, y] within 1e+07 m of the origin");
  EXPECT_EQ(e.found(), "[108000000.0,0] (1.08e+08 m from the origin)");
}

TEST(InputLimits, DomainCornerIsRefusedByItsDistanceFromTheOrigin) {
  // Each coordinate within 1e7 m, the corner (-8e6, -7e6) 1.063e7 m from the origin.
  const SceneError e = load_error(kListed, {R"(/domain={"min": [-8e6, -7e6], "max": [10, 10]})"});
  EXPECT_EQ(e.json_path(), "/domain/min");
  EXPECT_EQ(e.expected(), "a point [x, y] within 1e+07 m of the origin");
  EXPECT_CONTAINS(e.found(), "(1.06301e+07 m from the origin)");
  const SceneError m = load_error(kListed, {R"(/domain={"min": [-10, -10], "max": [1e7, 1]})"});
  EXPECT_EQ(m.json_path(), "/domain/max");
  // A corner exactly 1e7 m out loads.
  EXPECT_EQ(load(kListed, {R"(/domain={"min": [-1e7, 0], "max": [10, 10]})"}).domain->min.x, -1e7);
}

TEST(InputLimits, ListedPositionAndGeneratorRegionAreLimitedToo) {
  EXPECT_EQ(load_error(kListed, {"/particles/list/0/position=[0, 2e7]"}).json_path(), "/particles/list/0/position");
  EXPECT_EQ(load_error(kGenerated, {"/particles/generator/region/max=[2e7, 1]"}).json_path(),
            "/particles/generator/region/max");
}

// ---- radii -------------------------------------------------------------------------------------

TEST(InputLimits, RadiusBelowAMicrometreIsRefused) {
  const SceneError e = load_error(kListed, {"/particles/list/0/radius=1e-7"});
  EXPECT_EQ(e.json_path(), "/particles/list/0/radius");
  EXPECT_EQ(e.expected(), "a number in [1e-06, 1000] (m)");
  EXPECT_EQ(e.found(), "1e-07");
}

TEST(InputLimits, RadiusAboveAKilometreIsRefused) {
  const SceneError e = load_error(kListed, {"/particles/list/0/radius=2e3"});
  EXPECT_EQ(e.json_path(), "/particles/list/0/radius");
  EXPECT_EQ(e.expected(), "a number in [1e-06, 1000] (m)");
  EXPECT_EQ(e.found(), "2000.0");
  // Both ends of the range load (the step check that follows is the run's, not the loader's).
  EXPECT_EQ(load(kListed, {"/particles/list/0/radius=1e3"}).particles.list[0].radius, 1e3);
  EXPECT_EQ(load(kListed, {"/particles/list/0/radius=1e-6"}).particles.list[0].radius, 1e-6);
}

TEST(InputLimits, GeneratorAndBoulderRadiiAreLimited) {
  EXPECT_EQ(load_error(kGenerated, {"/particles/generator/min_radius=1e-7"}).json_path(),
            "/particles/generator/min_radius");
  const SceneError hi = load_error(kGenerated, {"/particles/generator/max_radius=2e3"});
  EXPECT_EQ(hi.json_path(), "/particles/generator/max_radius");
  EXPECT_EQ(hi.expected(), "a number >= min_radius = 0.2 and <= 1000 (m)");
  const SceneError b = load_error(kGenerated, {R"(/particles/generator/boulders={"count": 1, "radius": 2e3})"});
  EXPECT_EQ(b.json_path(), "/particles/generator/boulders/radius");
  EXPECT_EQ(b.expected(), "a number in [1e-06, 1000] (m)");
}

// ---- wall elements -----------------------------------------------------------------------------

TEST(InputLimits, WallOfTwoThousandKilometresInDefaultElementsIsRefusedAtElementLength) {
  // 2e6 m at the default 1 m: 2e6 elements, twice the limit. The error points at the field that sets the
  // count (absent here: "nothing", with the default named).
  const SceneError e = load_error(kListed, {"/geometry/walls/0/points=[[0, 0], [2e6, 0]]"});
  EXPECT_EQ(e.json_path(), "/geometry/walls/0/element_length");
  EXPECT_EQ(e.expected(),
            "an element length that splits the scene's walls into at most 1e+06 elements (each edge into "
            "ceil(length / element_length)): raise element_length or check the points");
  EXPECT_EQ(e.found(), "nothing (the default 1 m: this wall's 2e+06 m of edges make 2e+06 elements, 2e+06 in the "
                       "scene up to it)");
}

TEST(InputLimits, TheSameWallInTenMetreElementsLoads) {
  const Scene s = load(kListed, {"/geometry/walls/0/points=[[0, 0], [2e6, 0]]", "/geometry/walls/0/element_length=10"});
  ASSERT_EQ(s.walls.size(), 1u);
  EXPECT_EQ(s.walls[0].element_length, 10.0);
  // A given element length is named with its value.
  const SceneError e = load_error(kListed, {"/geometry/walls/0/points=[[0, 0], [2e6, 0]]", "/geometry/walls/0/element_length=1.5"});
  EXPECT_EQ(e.json_path(), "/geometry/walls/0/element_length");
  EXPECT_CONTAINS(e.found(), "1.5 (m: this wall's 2e+06 m of edges make 1.33333e+06 elements");
}

TEST(InputLimits, WallElementsAreCountedOverTheWholeScene) {
  // Two walls of 6e5 elements each: the first loads on its own, the second brings the scene to 1.2e6.
  const SceneError e = load_error(kListed, {R"(/geometry/walls=[{"name": "a", "points": [[0, 0], [6e5, 0]]},
                                                                 {"name": "b", "points": [[0, 1], [6e5, 1]]}])"});
  EXPECT_EQ(e.json_path(), "/geometry/walls/1/element_length");
  EXPECT_CONTAINS(e.found(), "this wall's 600000 m of edges make 600000 elements, 1.2e+06 in the scene up to it");
  // Exactly 1e6 elements in the scene load (4e5 + 6e5).
  const Scene s = load(kListed, {R"(/geometry/walls=[{"name": "a", "points": [[0, 0], [4e5, 0]]},
                                                      {"name": "b", "points": [[0, 1], [6e5, 1]]}])"});
  EXPECT_EQ(s.walls.size(), 2u);
}

// ---- particle count ----------------------------------------------------------------------------

TEST(InputLimits, GeneratorCountOfTwoToTheThirtyOneIsRefusedBeforeAnyDiskIsPlaced) {
  const SceneError e = load_error(kGenerated, {"/particles/generator/count=2147483647"});
  EXPECT_EQ(e.json_path(), "/particles/generator/count");
  EXPECT_EQ(e.expected(), "at most 10000000 particles in the scene (list entries + generator count + boulder count; "
                          "the paper's scenes have about 1000)");
  EXPECT_EQ(e.found(), "2147483647 (2147483647 particles in total: 0 listed + 2147483647 generated + 0 boulders)");
}

TEST(InputLimits, BouldersThatPushTheTotalOverTheLimitAreRefusedAtTheirCount) {
  // 1 listed + 9999998 generated = 9999999; 2 boulders make 10000001.
  const SceneError e = load_error(kGenerated, {"/particles/list=[{\"position\": [100, 100], \"radius\": 0.3}]",
                                               "/particles/generator/count=9999998",
                                               R"(/particles/generator/boulders={"count": 2, "radius": 1})"});
  EXPECT_EQ(e.json_path(), "/particles/generator/boulders/count");
  EXPECT_EQ(e.found(), "2 (10000001 particles in total: 1 listed + 9999998 generated + 2 boulders)");
  // Without a list: 9999999 generated are within the limit, the boulders are what is too many.
  const SceneError b = load_error(kGenerated, {"/particles/generator/count=9999999",
                                               R"(/particles/generator/boulders={"count": 2, "radius": 1})"});
  EXPECT_EQ(b.json_path(), "/particles/generator/boulders/count");
  // The list and the count over the limit: the count is reported, even at exactly 10^7 itself.
  const SceneError c = load_error(kGenerated, {"/particles/list=[{\"position\": [100, 100], \"radius\": 0.3}]",
                                               "/particles/generator/count=10000000",
                                               R"(/particles/generator/boulders={"count": 1, "radius": 1})"});
  EXPECT_EQ(c.json_path(), "/particles/generator/count");
  EXPECT_EQ(c.found(), "10000000 (10000002 particles in total: 1 listed + 10000000 generated + 1 boulders)");
  // One boulder makes exactly 10^7: the loader accepts it (placing them is the run's business).
  const Scene s = load(kGenerated, {"/particles/list=[{\"position\": [100, 100], \"radius\": 0.3}]",
                                    "/particles/generator/count=9999998",
                                    R"(/particles/generator/boulders={"count": 1, "radius": 1})"});
  EXPECT_EQ(s.particles.generator->count + s.particles.generator->boulder_count, 9999999);
}

}  // namespace
}  // namespace debrisbox
