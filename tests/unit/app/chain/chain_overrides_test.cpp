// `--set` for a scene of a chain (src/app/chain/chain_overrides.h, routed by load_chain in src/app/chain/scene_plan.h):
// the prefix syntax, which overrides each scene gets, and the cache key that follows a prerequisite's.
#include "app/chain/chain_overrides.h"

#include <gtest/gtest.h>

#include <fstream>

#include "app/chain/scene_plan.h"
#include "common/scene_error.h"
#include "unit/support/temp_dir.h"

namespace debrisbox {
namespace {

using test_support::TempDir;

void write(const std::filesystem::path& p, const std::string& text) { std::ofstream(p) << text; }

std::string body(const char* end) {
  return std::string(R"("geometry": {"walls": [{"name": "floor", "points": [[0, 0], [6, 0]]}]},
    "contact": {"particle_particle": {"kn": 9e6, "ks": 3e6, "mu": 0.3, "eta_n": 2e3, "eta_s": 1e3},
                "particle_wall": {"kn": 9e6, "ks": 3e6, "mu": 0.3, "restitution": 0.05}},
    "time": {"dt": 2.5e-4, "end": )") + end + R"(, "output_interval": 0.05})";
}

// root.json (a generator, seed 3) <- middle.json <- top.json (without names: their stems).
void write_chain(const TempDir& dir) {
  write(dir / "root.json", std::string(R"({"particles": {"generator": {"region": {"min": [0, 0], "max": [6, 5]},
    "count": 20, "median_radius": 0.25, "sigma": 0.2, "min_radius": 0.15, "max_radius": 0.4, "seed": 3}}, )") + body("1") + "}");
  write(dir / "middle.json", std::string(R"({"start": {"from": "root.json", "at": 0.5}, )") + body("1") + "}");
  write(dir / "top.json", std::string(R"({"name": "summit", "start": {"from": "middle.json", "at": "end"}, )") + body("3") + "}");
}

TEST(ChainOverrides, APrefixNamesTheSceneAndRoundTrips) {
  const Override plain = parse_chain_override("/time/end=3");
  EXPECT_EQ(plain.scene, "");
  EXPECT_EQ(plain.pointer, "/time/end");
  EXPECT_EQ(plain.value, "3");
  const Override named = parse_chain_override("compaction:/particles/generator/seed=7");
  EXPECT_EQ(named.scene, "compaction");
  EXPECT_EQ(named.pointer, "/particles/generator/seed");
  EXPECT_EQ(named.value, "7");
  EXPECT_EQ(override_text(named), "compaction:/particles/generator/seed=7");
  EXPECT_EQ(override_text(plain), "/time/end=3");
  EXPECT_EQ(parse_chain_override("/description=see a:/b=c").value, "see a:/b=c") << "a plain pointer has no prefix";
  for (const char* bad : {"time/end=3", ":/time/end=3", "a:time/end=3", "a=b:/c=1", "a:", "a"}) {
    EXPECT_THROW(parse_chain_override(bad), SceneError) << bad;
  }
}

TEST(ChainOverrides, EachSceneGetsThoseNamingItThePlainOnesGoToTheSceneAskedFor) {
  const std::vector<Override> all = {parse_chain_override("/a=1"), parse_chain_override("root:/b=2"),
                                     parse_chain_override("summit:/c=3"), parse_chain_override("/d=4")};
  const auto top = overrides_for(all, "summit", true);
  ASSERT_EQ(top.size(), 3u);
  EXPECT_EQ(top[0].pointer + top[1].pointer + top[2].pointer, "/a/c/d") << "in the order given";
  const auto root = overrides_for(all, "root", false);
  ASSERT_EQ(root.size(), 1u);
  EXPECT_EQ(root[0].pointer, "/b");
}

TEST(ChainOverrides, AnOverrideReachesItsPrerequisiteAndChangesTheHashesFromThereOn) {
  TempDir dir("chain_overrides");
  write_chain(dir);
  const std::string top = (dir / "top.json").string();
  EXPECT_EQ(scene_file_name(top), "summit");
  EXPECT_EQ(scene_file_name((dir / "root.json").string()), "root") << "the stem without a name";
  const std::vector<Scene> plain = load_chain(top, {});
  const std::vector<Scene> seeded = load_chain(top, {parse_chain_override("root:/particles/generator/seed=4")});
  ASSERT_EQ(seeded.size(), 3u);
  EXPECT_EQ(plain.front().particles.generator->seed, 3u);
  EXPECT_EQ(seeded.front().particles.generator->seed, 4u);
  const auto a = chain_hashes(plain), b = chain_hashes(seeded);
  for (std::size_t k = 0; k < 3; ++k) EXPECT_NE(a[k], b[k]) << "scene " << k << " of the chain";
  const std::vector<Scene> middle = load_chain(top, {parse_chain_override("middle:/time/end=1.5")});
  const auto c = chain_hashes(middle);
  EXPECT_EQ(c[0], a[0]) << "the root is untouched";
  EXPECT_NE(c[1], a[1]);
  EXPECT_NE(c[2], a[2]);
  EXPECT_EQ(middle[1].time.end, 1.5);
}

TEST(ChainOverrides, AnUnknownNameIsRefusedListingTheChain) {
  TempDir dir("chain_overrides");
  write_chain(dir);
  try {
    load_chain((dir / "top.json").string(), {parse_chain_override("compaction:/time/end=2")});
    ADD_FAILURE() << "accepted";
  } catch (const SceneError& e) {
    EXPECT_EQ(e.file(), (dir / "top.json").string()) << "the scene asked for";
    EXPECT_EQ(e.json_path(), "--set");
    EXPECT_EQ(e.expected(), "the name of a scene of the chain (summit, middle, root) before ':'");
    EXPECT_NE(e.found().find("\"compaction\""), std::string::npos) << e.what();
  }
  try {
    load_chain((dir / "top.json").string(), {parse_chain_override("root:/time/dt=x")});
    ADD_FAILURE() << "accepted";
  } catch (const SceneError& e) {
    EXPECT_NE(e.file().find("root.json"), std::string::npos) << "the error names the prerequisite: " << e.what();
    EXPECT_EQ(e.json_path(), "/time/dt");
  }
}

}  // namespace
}  // namespace debrisbox
