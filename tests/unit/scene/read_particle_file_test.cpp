// particles.from_file (src/scene/read_particle_file.h, docs/scene-format.md), through the loader: the disks of a
// state CSV or a LAMMPS dump after the listed ones and before the generated ones, moved by the offset, under the
// scene's limits and overlaps policy, with the file's content in the scene's hash.
#include "scene/read_particle_file.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "common/scene_error.h"
#include "scene/load_scene.h"
#include "unit/support/temp_dir.h"

namespace debrisbox {
namespace {

namespace fs = std::filesystem;
using test_support::TempDir;

void write(const fs::path& p, const std::string& text) { std::ofstream(p, std::ios::binary) << text; }

// A scene with `particles` (the members of the block) in `dir`/scene.json; returns its path.
std::string scene_file(const TempDir& dir, const std::string& particles, const std::string& extra = "") {
  const fs::path p = dir / "scene.json";
  write(p, R"({"particles": {)" + particles + R"(},
    "contact": {"particle_particle": {"kn": 1e6, "ks": 5e5, "mu": 0.5, "restitution": 0.5}},
    "time": {"dt": 1e-4, "end": 1})" + extra + "}");
  return p.string();
}

std::string error_of(const std::string& file) {
  try {
    load_scene(file);
  } catch (const SceneError& e) {
    return e.what();
  }
  return "";
}

const char* const kCsv = "# from a test\nid,x,y,r,vx,vy,omega,fixed\n5,3,1,0.5,0.5,0,1,0\n2,1,1,0.5,0,0,0,1\n";

TEST(FromFile, FileDisksFollowTheListInIdOrderMovedByTheOffset) {
  TempDir dir("from_file");
  fs::create_directories(dir / "states");
  write(dir / "states/heap.csv", kCsv);
  const Scene s = load_scene(scene_file(dir, R"("list": [{"position": [-5, 1], "radius": 0.5}],
      "from_file": {"file": "states/heap.csv", "format": "csv", "offset": [10, 0.5]})"));
  ASSERT_EQ(s.particles.list.size(), 3u);
  EXPECT_EQ(s.particles.list[0].position.x, -5.0);
  EXPECT_EQ(s.particles.list[1].position.x, 11.0);  // id 2
  EXPECT_EQ(s.particles.list[1].position.y, 1.5);
  EXPECT_TRUE(s.particles.list[1].fixed);
  EXPECT_EQ(s.particles.list[2].position.x, 13.0);  // id 5
  EXPECT_EQ(s.particles.list[2].velocity.x, 0.5);
  EXPECT_EQ(s.particles.list[2].angular_velocity, 1.0);
  ASSERT_TRUE(s.particles.file);
  EXPECT_EQ(s.particles.file->first, 1u);
  EXPECT_EQ(s.particles.listed_disk(0), "/particles/list/0");
  EXPECT_EQ(s.particles.listed_disk(1), "states/heap.csv line 4");
  EXPECT_EQ(s.particles.listed_disk(2), "states/heap.csv line 3");
}

TEST(FromFile, LammpsDumpWithFixedTypes) {
  TempDir dir("from_file");
  write(dir / "heap.dump",
        "ITEM: TIMESTEP\n100\nITEM: NUMBER OF ATOMS\n2\nITEM: BOX BOUNDS pp pp pp\n0 10\n0 10\n-0.5 0.5\n"
        "ITEM: ATOMS id type x y z radius vx vy omegaz\n2 3 4 1 0 0.5 1 2 3\n1 1 1 1 0 0.5 0 0 0\n");
  const Scene s = load_scene(scene_file(dir, R"("from_file": {"file": "heap.dump", "format": "lammps_dump", "fixed_types": [3]})"));
  ASSERT_EQ(s.particles.list.size(), 2u);
  EXPECT_FALSE(s.particles.list[0].fixed);
  EXPECT_TRUE(s.particles.list[1].fixed);
  EXPECT_EQ(s.particles.list[1].velocity.y, 2.0);
}

TEST(FromFile, TheFilesContentIsPartOfTheSceneHash) {
  TempDir dir("from_file");
  write(dir / "heap.csv", kCsv);
  const std::string f = scene_file(dir, R"("from_file": {"file": "heap.csv", "format": "csv"})");
  const Scene a = load_scene(f);
  EXPECT_NE(a.identity_json.find("content_fnv1a64"), std::string::npos) << a.identity_json;
  write(dir / "heap.csv", std::string(kCsv) + "9,7,1,0.5,0,0,0,0\n");
  const Scene b = load_scene(f);
  EXPECT_NE(a.identity_json, b.identity_json);
  write(dir / "heap.csv", kCsv);
  EXPECT_EQ(load_scene(f).identity_json, a.identity_json);
}

TEST(FromFile, OverlapsFollowThePolicyAndTheRefusalCountsThemAndSuggestsAccept) {
  TempDir dir("from_file");
  write(dir / "heap.csv", "id,x,y,r,vx,vy,omega,fixed\n0,0,1,0.5,0,0,0,0\n1,0.9,1,0.5,0,0,0,0\n2,1.8,1,0.5,0,0,0,0\n");
  const std::string refused = error_of(scene_file(dir, R"("from_file": {"file": "heap.csv", "format": "csv"})"));
  EXPECT_EQ(refused,
            (dir / "scene.json").string() +
                ": /particles/from_file: expected disks that do not overlap (particles.overlaps \"refuse\", the default); "
                "a heap settled by another code overlaps a little everywhere: set \"particles.overlaps\": \"accept\" to "
                "load its overlaps, found 2 overlapping pairs, the first heap.csv line 3: overlap with heap.csv line 2 by "
                "0.1 m (centre distance 0.9 m, radii 0.5 + 0.5 m)");
  const Scene s = load_scene(scene_file(dir, R"("from_file": {"file": "heap.csv", "format": "csv"}, "overlaps": "accept")"));
  EXPECT_EQ(s.particles.list.size(), 3u);
  write(dir / "heap.csv", "id,x,y,r,vx,vy,omega,fixed\n0,0,1,0.5,0,0,0,0\n1,0.1,1,0.5,0,0,0,0\n");
  EXPECT_NE(error_of(scene_file(dir, R"("from_file": {"file": "heap.csv", "format": "csv"}, "overlaps": "accept")"))
                .find("/particles/from_file: expected for heap.csv line 3, an overlap with any other listed disk of at most 0.8"),
            std::string::npos);
}

TEST(FromFile, TheScenesLimitsAtTheFilesLineAndColumn) {
  TempDir dir("from_file");
  const std::string f = scene_file(dir, R"("from_file": {"file": "heap.csv", "format": "csv", "offset": [0, 0]})");
  const std::string csv = (dir / "heap.csv").string();
  write(dir / "heap.csv", "id,x,y,r,vx,vy,omega,fixed\n0,0,1,1e-7,0,0,0,0\n");
  EXPECT_EQ(error_of(f), csv + ": line 2, column \"r\": expected a number in [1e-06, 1000] (m), found 1e-07");
  write(dir / "heap.csv", "id,x,y,r,vx,vy,omega,fixed\n0,2e7,1,0.5,0,0,0,0\n");
  EXPECT_EQ(error_of(f).rfind(csv + ": line 2, columns \"x\", \"y\": expected a point [x, y] within 1e+07 m of the origin", 0), 0u)
      << error_of(f);
  write(dir / "heap.csv", "id,x,y,r,vx,vy,omega,fixed\n0,0,1,0.5,0,2e4,0,0\n");
  EXPECT_EQ(error_of(f).rfind(csv + ": line 2, columns \"vx\", \"vy\": expected a velocity [x, y] of at most 10000 m/s", 0), 0u)
      << error_of(f);
  write(dir / "heap.csv", "id,x,y,r,vx,vy,omega,fixed\n0,0,1,0.5,0,0,0,0\n");
  const std::string many = error_of(scene_file(dir, R"("from_file": {"file": "heap.csv", "format": "csv"},
      "generator": {"region": {"min": [0, 0], "max": [1, 1]}, "count": 10000000, "median_radius": 0.01,
                    "sigma": 0, "min_radius": 0.01, "max_radius": 0.01})"));
  EXPECT_NE(many.find("/particles/generator/count: expected at most 10000000 particles"), std::string::npos) << many;
  EXPECT_NE(many.find("(10000001 particles in total: 0 listed + 1 from heap.csv + 10000000 generated + 0 boulders)"),
            std::string::npos) << many;
}

TEST(FromFile, BadFieldsAtTheirJsonPath) {
  TempDir dir("from_file");
  write(dir / "heap.csv", kCsv);
  const std::string scene = (dir / "scene.json").string();
  EXPECT_EQ(error_of(scene_file(dir, R"("from_file": {"file": "none.csv", "format": "csv"})")),
            scene + ": /particles/from_file/file: expected an existing state file (resolved against the directory of "
                    "this scene file), found \"none.csv\" -> \"" + (dir / "none.csv").string() + "\" does not exist");
  EXPECT_EQ(error_of(scene_file(dir, R"("from_file": {"file": "heap.csv", "format": "xyz"})")),
            scene + ": /particles/from_file/format: expected \"csv\" (debrisbox export csv) or \"lammps_dump\" (LAMMPS "
                    "dump custom), found \"xyz\"");
  EXPECT_EQ(error_of(scene_file(dir, R"("from_file": {"file": "heap.csv", "format": "csv", "fixed_types": [2]})")),
            scene + ": /particles/from_file/fixed_types: expected no \"fixed_types\" with \"format\": \"csv\" (its "
                    "\"fixed\" column says which disks are fixed), found [2]");
  EXPECT_NE(error_of(scene_file(dir, R"("from_file": {"file": "heap.csv", "format": "csv", "ofset": [1, 0]})"))
                .find("/particles/from_file"),
            std::string::npos);
  write(dir / "first.json", "{}");
  EXPECT_NE(error_of(scene_file(dir, R"("from_file": {"file": "heap.csv", "format": "csv"})",
                                R"(, "start": {"from": "first.json", "at": "end"})"))
                .find("found a particles block with \"from_file\""),
            std::string::npos);
}

}  // namespace
}  // namespace debrisbox
