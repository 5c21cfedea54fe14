// States in (docs/scene-format.md, "particles.from_file"; `debrisbox export csv`): a run's final state exported
// as CSV and loaded by another scene is that state bit for bit; a LAMMPS dump written as LAMMPS writes one
// loads; a bad file exits 2 naming its line and column.
#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <string>

#include "cli_fixture.h"
#include "io/states/checkpoint.h"
#include "model/scene_particles.h"
#include "scene/load_scene.h"

namespace debrisbox {
namespace {

using testing::run_cli;
using testing::ScratchDir;
using testing::slurp;
using testing::spit;
namespace fs = std::filesystem;

const char* const kContact =
    R"("contact": {"particle_particle": {"kn": 9e6, "ks": 3e6, "mu": 0.3, "eta_n": 2e3, "eta_s": 1e3},
                   "particle_wall": {"kn": 9e6, "ks": 3e6, "mu": 0.3, "restitution": 0.05}},
       "geometry": {"walls": [{"name": "box", "points": [[0, 8], [0, 0], [6, 0], [6, 8]]}]},)";

// 60 disks and one fixed disk falling into a box for 0.4 s: a heap still moving, its contacts compressed.
std::string heap_scene() {
  return std::string(R"({"name": "heap",
    "particles": {"list": [{"position": [3, 0.2], "radius": 0.2, "fixed": true}],
                  "generator": {"region": {"min": [0, 0.5], "max": [6, 5]}, "count": 60, "median_radius": 0.25,
                                "sigma": 0.2, "min_radius": 0.15, "max_radius": 0.4, "seed": 3}},)") +
         kContact + R"("time": {"dt": 2.5e-4, "end": 0.4, "output_interval": 0.05}})";
}

std::string pile_scene(const std::string& from_file) {
  return std::string(R"({"name": "pile", "particles": {"from_file": )") + from_file + R"(, "overlaps": "accept"},)" +
         kContact + R"("time": {"dt": 2.5e-4, "end": 0.05, "output_interval": 0.05}})";
}

std::uint64_t bits(double v) { return std::bit_cast<std::uint64_t>(v); }

TEST(StatesIn, AnExportedFinalStateLoadsBackBitForBit) {
  ScratchDir dir("states-in");
  spit(dir / "heap.json", heap_scene());
  const auto run = run_cli(dir, "heap.json -q --no-render");
  ASSERT_EQ(run.status, 0) << run.err;
  const auto exp = run_cli(dir, "export csv out/heap");
  ASSERT_EQ(exp.status, 0) << exp.err;
  EXPECT_NE(exp.out.find("exported 61 disks (time 0.4 s) to out/heap/state.csv"), std::string::npos) << exp.out;
  const std::string csv = slurp(dir / "out/heap/state.csv");
  EXPECT_EQ(csv.rfind("# debrisbox ", 0), 0u) << csv.substr(0, 200);
  EXPECT_NE(csv.find(", scene heap (hash "), std::string::npos);
  EXPECT_NE(csv.find("), time 0.40000000000000002 s, from out/heap/checkpoints/final.ckpt\nid,x,y,r,vx,vy,omega,fixed\n"),
            std::string::npos);

  spit(dir / "pile.json", pile_scene(R"({"file": "out/heap/state.csv", "format": "csv"})"));
  const Scene pile = load_scene((dir / "pile.json").string());
  const ParticleState start = initial_state(pile);
  const Checkpoint end = read_checkpoint(dir / "out/heap/checkpoints/final.ckpt");
  ASSERT_EQ(start.x.size(), end.x.size());
  std::size_t moving = 0;
  for (std::size_t i = 0; i < end.x.size(); ++i) {
    ASSERT_TRUE(end.alive[i]);
    EXPECT_EQ(bits(start.x[i]), bits(end.x[i])) << i;
    EXPECT_EQ(bits(start.y[i]), bits(end.y[i])) << i;
    EXPECT_EQ(bits(start.vx[i]), bits(end.vx[i])) << i;
    EXPECT_EQ(bits(start.vy[i]), bits(end.vy[i])) << i;
    EXPECT_EQ(bits(start.omega[i]), bits(end.omega[i])) << i;
    EXPECT_EQ(bits(start.radius[i]), bits(end.radius[i])) << i;
    EXPECT_EQ(start.fixed[i], end.fixed[i]) << i;
    moving += end.vx[i] != 0.0 ? 1 : 0;
  }
  EXPECT_GT(moving, 10u);  // a state in motion, not a trivial one
  const auto go = run_cli(dir, "pile.json -q --no-render");
  EXPECT_EQ(go.status, 0) << go.err;

  const auto from_ckpt = run_cli(dir, "export csv out/heap/checkpoints/final.ckpt -o again.csv");
  ASSERT_EQ(from_ckpt.status, 0) << from_ckpt.err;
  const std::string again = slurp(dir / "again.csv");
  EXPECT_EQ(again.substr(again.find('\n')), csv.substr(csv.find('\n')));  // the same rows, another provenance line
}

TEST(StatesIn, ExportRefusesWhatIsNotAFinishedRun) {
  ScratchDir dir("states-in-refuse");
  fs::create_directories(dir / "empty");
  const auto r = run_cli(dir, "export csv empty");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("empty has no checkpoints/final.ckpt"), std::string::npos) << r.err;
  EXPECT_EQ(run_cli(dir, "export json empty").status, 2);
}

// A dump as LAMMPS (units si, dimension 2, atom_style sphere) writes it with
// `write_dump all custom heap.dump id type x y z radius vx vy vz omegax omegay omegaz`: atoms not sorted by id,
// type 2 the bed.
const char* const kDump =
    "ITEM: TIMESTEP\n"
    "250000\n"
    "ITEM: NUMBER OF ATOMS\n"
    "4\n"
    "ITEM: BOX BOUNDS pp fm pp\n"
    "0.0000000000000000e+00 6.0000000000000000e+00\n"
    "0.0000000000000000e+00 8.0000000000000000e+00\n"
    "-5.0000000000000000e-01 5.0000000000000000e-01\n"
    "ITEM: ATOMS id type x y z radius vx vy vz omegax omegay omegaz\n"
    "3 1 1.4 0.69 0 0.3 0.01 -0.02 0 0 0 0.1\n"
    "1 2 1 0.2 0 0.2 0 0 0 0 0 0\n"
    "2 2 1.4 0.2 0 0.2 0 0 0 0 0 0\n"
    "4 1 2.0 0.69 0 0.3 0 0 0 0 0 0\n";

TEST(StatesIn, ALammpsDumpLoadsAndABadFileExitsTwoNamingItsLineAndColumn) {
  ScratchDir dir("states-in-lammps");
  spit(dir / "heap.dump", kDump);
  spit(dir / "pile.json", pile_scene(R"({"file": "heap.dump", "format": "lammps_dump", "fixed_types": [2]})"));
  const auto check = run_cli(dir, "check pile.json");
  EXPECT_EQ(check.status, 0) << check.err;
  const Scene pile = load_scene((dir / "pile.json").string());
  ASSERT_EQ(pile.particles.list.size(), 4u);
  EXPECT_TRUE(pile.particles.list[0].fixed);
  EXPECT_TRUE(pile.particles.list[1].fixed);
  EXPECT_FALSE(pile.particles.list[2].fixed);
  EXPECT_EQ(pile.particles.list[2].angular_velocity, 0.1);

  spit(dir / "bad.csv", "id,x,y,r,vx,vy,omega,fixed\n0,1,1,0.3,0,0,0,0\n1,2,1,abc,0,0,0,0\n");
  spit(dir / "bad.json", pile_scene(R"({"file": "bad.csv", "format": "csv"})"));
  const auto bad = run_cli(dir, "check bad.json");
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("bad.csv: line 3, column \"r\": expected a number > 0 (m), found \"abc\""), std::string::npos)
      << bad.err;
}

}  // namespace
}  // namespace debrisbox
