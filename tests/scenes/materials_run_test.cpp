// Materials as a user meets them in runs: the particles of a chain keep the materials their root gave them
// through the prerequisite's checkpoint (which holds none), a resumed run of a scene with pair laws writes every
// file as the uninterrupted run does, `check` prints the pair table, and a chained scene declaring a material
// that nothing carries is refused with the root's name suggested.
#include <gtest/gtest.h>

#include <filesystem>
#include <set>
#include <sstream>
#include <string>

#include "cli_fixture.h"

namespace debrisbox {
namespace {

using testing::run_cli;
using testing::ScratchDir;
using testing::slurp;
using testing::spit;
namespace fs = std::filesystem;

const std::string kStiff = R"("kn": 9e6, "ks": 3e6, "mu": 0.3, "restitution": 0.2)";
const std::string kRubber = R"("kn": 2e6, "ks": 7e5, "mu": 0.9, "restitution": 0.9, "rolling_resistance": 0.02)";

// 60 rubber disks and a granite boulder dropped in a box whose floor is rock (the root of the chains below).
std::string drop() {
  return R"({
    "name": "drop",
    "particles": {"generator": {"region": {"min": [0.3, 0.3], "max": [5.7, 4]}, "count": 60, "median_radius": 0.2,
                  "sigma": 0.2, "min_radius": 0.12, "max_radius": 0.3, "seed": 3, "material": "rubber",
                  "boulders": {"count": 1, "radius": 0.45, "material": "granite"}}},
    "geometry": {"walls": [{"name": "box", "points": [[0, 8], [0, 0], [6, 0], [6, 8]], "element_length": 0.5,
                            "solid_side": "right", "material": "rock"}]},
    "contact": {"particle_particle": {)" + kStiff + R"(}, "particle_wall": {)" + kStiff + R"(},
                "materials": ["rubber", "granite", "rock"],
                "pairs": [{"materials": ["rubber", "rubber"], )" + kRubber + R"(},
                          {"materials": ["rock", "granite"], "kn": 9e6, "ks": 3e6, "mu": 0.6, "eta_n": 4e3, "eta_s": 1e3}]},
    "time": {"dt": 1e-4, "end": 0.6, "output_interval": 0.02},
    "output": {"checkpoints": [0.3], "checkpoint_every": 0}})";
}

// Continues drop at its end on a floor of its own; `contact` is its contact block.
std::string bounce(const std::string& name, const std::string& floor_material, const std::string& contact) {
  return R"({
    "name": ")" + name + R"(",
    "start": {"from": "drop.json", "at": "end"},
    "geometry": {"walls": [{"name": "floor", "points": [[-4, 0], [10, 0]], "element_length": 0.5,
                            "solid_side": "right" )" + floor_material + R"(}]},
    "contact": )" + contact + R"(,
    "time": {"dt": 1e-4, "end": 1.2, "output_interval": 0.02}})";
}

// series.csv without its provenance line (which names the scene and its hash).
std::string series_rows(const fs::path& run) {
  std::istringstream in(slurp(run / "series.csv"));
  std::string line, rows;
  while (std::getline(in, line)) {
    if (line.rfind("#", 0) != 0) rows += line + "\n";
  }
  return rows;
}

TEST(MaterialsRun, AChainsParticlesKeepTheirRootsMaterialsThroughItsCheckpoint) {
  ScratchDir dir("materials-chain");
  spit(dir / "drop.json", drop());
  // `paired` has stiff defaults and gives the rubber law to every pair of the root's materials that meet, on its
  // own rock floor too; `plain` gives it to every contact by default. The runs agree bit for bit only if the
  // particles of `paired` still carry rubber and granite, which the prerequisite's checkpoint does not hold.
  const std::string pair_laws = R"("pairs": [{"materials": ["rubber", "rubber"], )" + kRubber + R"(},
                                             {"materials": ["rubber", "granite"], )" + kRubber + R"(},
                                             {"materials": ["rubber", "rock"], )" + kRubber + R"(},
                                             {"materials": ["granite", "rock"], )" + kRubber + "}]";
  spit(dir / "paired.json",
       bounce("paired", R"(, "material": "rock")",
              R"({"particle_particle": {)" + kStiff + R"(}, "particle_wall": {)" + kStiff + R"(},
                  "materials": ["rubber", "granite", "rock"], )" + pair_laws + "}"));
  spit(dir / "plain.json", bounce("plain", "",
                                  R"({"particle_particle": {)" + kRubber + R"(}, "particle_wall": {)" + kRubber + "}}"));
  spit(dir / "stiff.json", bounce("stiff", "",
                                  R"({"particle_particle": {)" + kStiff + R"(}, "particle_wall": {)" + kStiff + "}}"));
  for (const char* name : {"paired", "plain", "stiff"}) {
    const auto r = run_cli(dir, std::string(name) + ".json -o " + name + " -q --no-render");
    ASSERT_EQ(r.status, 0) << name << ": " << r.err;
  }
  EXPECT_EQ(series_rows(dir / "paired"), series_rows(dir / "plain"));
  // Had they lost their materials, they would have taken the stiff defaults, which make another run.
  EXPECT_NE(series_rows(dir / "stiff"), series_rows(dir / "plain"));
}

std::set<std::string> files_of(const fs::path& dir) {
  std::set<std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (e.is_regular_file() && e.path().filename() != ".debrisbox.lock") out.insert(fs::relative(e.path(), dir).string());
  }
  return out;
}

TEST(MaterialsRun, AResumedRunWithPairLawsWritesTheSameFiles) {
  ScratchDir dir("materials-resume");
  spit(dir / "drop.json", drop());
  ASSERT_EQ(run_cli(dir, "drop.json -o ref -q --no-render").status, 0);
  ASSERT_EQ(run_cli(dir, "drop.json -o first -q --no-render").status, 0);
  const auto resumed = run_cli(dir, "drop.json -o second -q --no-render --resume first/checkpoints/t0.3.ckpt");
  ASSERT_EQ(resumed.status, 0) << resumed.err;
  const std::set<std::string> files = files_of(dir / "ref");
  EXPECT_EQ(files, files_of(dir / "second"));
  for (const std::string& f : files) {
    if (f == "summary.json") continue;  // its process block differs (docs/usage.md, "What a resume guarantees")
    EXPECT_TRUE(slurp(dir / "ref" / f) == slurp(dir / "second" / f)) << f << " differs";
  }
}

TEST(MaterialsRun, CheckPrintsTheMaterialsAndTheLawOfEachPair) {
  ScratchDir dir("materials-check");
  spit(dir / "drop.json", drop());
  const auto c = run_cli(dir, "check drop.json");
  ASSERT_EQ(c.status, 0) << c.err;
  EXPECT_NE(c.out.find("interaction classes (the defaults):"), std::string::npos) << c.out;
  EXPECT_NE(c.out.find("materials: rubber (60 disks), granite (1 disk), rock (0 disks, wall \"box\")"), std::string::npos)
      << c.out;
  EXPECT_NE(c.out.find("  rubber - rubber    Kn 2e+06 N/m, Ks 7e+05 N/m, mu 0.9, rolling resistance mu_r 0.02, "
                       "restitution 0.9"),
            std::string::npos)
      << c.out;
  EXPECT_NE(c.out.find("  rock - granite     Kn 9e+06 N/m, Ks 3e+06 N/m, mu 0.6, eta_n 4000 N s/m, eta_s 1000 N s/m (given)"),
            std::string::npos)
      << c.out;
}

TEST(MaterialsRun, AChainedSceneDeclaringAMaterialNothingCarriesIsRefusedWithTheRootsName) {
  ScratchDir dir("materials-typo");
  spit(dir / "drop.json", drop());
  spit(dir / "typo.json", bounce("typo", R"(, "material": "rock")",
                                 R"({"particle_particle": {)" + kStiff + R"(}, "particle_wall": {)" + kStiff + R"(},
                                     "materials": ["rubbr", "rock"],
                                     "pairs": [{"materials": ["rubbr", "rock"], )" + kRubber + "}]}"));
  const auto c = run_cli(dir, "check typo.json");
  EXPECT_EQ(c.status, 2);
  EXPECT_NE(c.err.find("typo.json: /contact/materials/0: expected a material that a particle or a wall carries"),
            std::string::npos)
      << c.err;
  EXPECT_NE(c.err.find(R"(found "rubbr", which no particle (they come from )"), std::string::npos) << c.err;
  EXPECT_NE(c.err.find(R"((did you mean "rubber"?))"), std::string::npos) << c.err;
}

}  // namespace
}  // namespace debrisbox
