// A scene as a LAMMPS deck (src/interop/lammps_export.h), written into a temporary folder: the atoms with their
// types and v(0) = v(-dt/2) + g dt/2, the box, the steps, the law of each pair of types (a placeholder where a
// type holds no disk), a wall across the box as an exact plane, a shorter wall as stated wall disks, and the
// refusals of what LAMMPS cannot express, each naming its JSON path, before anything is written.
#include "interop/lammps_export.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "common/format.h"
#include "common/scene_error.h"
#include "interop/lammps_law.h"
#include "model/scene_particles.h"
#include "scene/load_scene.h"
#include "unit/support/expect.h"
#include "unit/support/temp_dir.h"

namespace debrisbox {
namespace {

namespace fs = std::filesystem;
using test_support::read_text;
using test_support::scene_error_of;
using test_support::TempDir;

std::string g(double v) { return format_double(v, "%.17g"); }

const char* const kLaw = R"({"kn": 1e6, "ks": 4e5, "mu": 0.5, "eta_n": 20, "eta_s": 10})";

// A mobile disk moving along +x and a fixed one, above a floor from x = -10 to `floor_end` in a 20 m box.
Scene two_disks(const std::string& floor_end = "10", const std::string& extra = "") {
  return load_scene_text(std::string(R"({
    "particles": {"list": [{"position": [0, 1], "radius": 0.1, "velocity": [1, 0]},
                           {"position": [0.5, 0.2], "radius": 0.2, "fixed": true}]},
    "geometry": {"walls": [{"name": "floor", "points": [[-10, 0], [)") + floor_end + R"(, 0]]}]},
    "contact": {"particle_particle": )" + kLaw + R"(, "particle_wall": )" + kLaw + R"(},
    "domain": {"min": [-10, -1], "max": [10, 5]},
    "time": {"dt": 1e-4, "end": 0.1, "output_interval": 0.01})" + extra + "}",
                         "pair.json");
}

TEST(LammpsExport, TheDataFileHoldsEveryDiskWithItsTypeAndVelocityAtTimeZero) {
  TempDir dir("lammps_export");
  const Scene scene = two_disks();
  const LammpsDeck deck = export_lammps(scene, initial_state(scene), dir / "deck");
  EXPECT_EQ(deck.data, dir / "deck" / "data.debrisbox");
  EXPECT_EQ(deck.input, dir / "deck" / "in.debrisbox");
  const std::string data = read_text(deck.data);
  EXPECT_CONTAINS(data, "\n2 atoms\n3 atom types\n") << "mobile, fixed and wall types of the one material row";
  EXPECT_CONTAINS(data, "\n-10 10 xlo xhi\n-1 5 ylo yhi\n-0.5 0.5 zlo zhi\n") << "the scene's domain";
  EXPECT_CONTAINS(data, "\n1 1 " + g(0.2) + " 2500 0 1 0\n2 2 " + g(0.4) + " 2500 0.5 " + g(0.2) + " 0\n");
  EXPECT_CONTAINS(data, "\nVelocities\n\n1 1 " + g(0.5 * 1e-4 * -9.81) + " 0 0 0 0\n2 0 0 0 0 0 0\n")
      << "the mobile disk's v(-dt/2) + g dt/2; the fixed one at rest";
}

TEST(LammpsExport, TheDeckRunsTheScenesStepsWithTheLawOfEachPairOfTypes) {
  TempDir dir("lammps_export");
  const Scene scene = two_disks();
  const LammpsDeck deck = export_lammps(scene, initial_state(scene), dir.path());
  EXPECT_EQ(deck.steps, 1000.0);
  EXPECT_EQ(deck.fixed_types, (std::vector<int>{2, 3}));
  const std::string in = read_text(deck.input);
  const std::string law = lammps_law_words(lammps_law(scene.particle_particle, "pair.json", "/contact/particle_particle"));
  EXPECT_CONTAINS(in, "pair_coeff 1 1 " + law + "\npair_coeff 1 2 " + law + "\n");
  EXPECT_CONTAINS(in, "pair_coeff 1 3 hooke 0 0 tangential linear_nohistory 0 0 damping velocity\n")
      << "no wall disk: an inert placeholder";
  EXPECT_CONTAINS(in, "variable steps index 1000\n");
  EXPECT_CONTAINS(in, "timestep " + g(1e-4) + "\n");
  EXPECT_CONTAINS(in, "fix series all ave/time 1 1 100 ") << "a row per output interval";
  EXPECT_CONTAINS(in, "group frozen type 2 3\n");
  EXPECT_CONTAINS(in, "neighbor 0.050000000000000003 bin\n") << "half the smallest mobile radius";
  EXPECT_CONTAINS(in, "fix gravity mobile gravity 9.8100000000000005 vector 0 -1 0\n");
}

TEST(LammpsExport, AWallAcrossTheBoxIsAnExactPlaneAndOnlyTheLawsDifferencesAreStated) {
  TempDir dir("lammps_export");
  const Scene scene = two_disks();
  const LammpsDeck deck = export_lammps(scene, initial_state(scene), dir.path());
  const std::string in = read_text(deck.input);
  EXPECT_CONTAINS(in, "region wall1 plane -10 0 0 -0 1 0 side in\n") << "the normal (-0, 1): the sign of a zero kept";
  EXPECT_CONTAINS(in, "fix wall1_mobile mobile wall/gran/region granular " +
                          lammps_law_words(lammps_law(scene.particle_wall, "pair.json", "/contact/particle_wall")) +
                          " region wall1\n");
  ASSERT_EQ(deck.approximations.size(), 3u) << "the spin's lever, the Coulomb cap with a dashpot, the velocity scheme";
  EXPECT_CONTAINS(deck.approximations[0], "the tangential relative velocity");
  EXPECT_CONTAINS(deck.approximations[1], "the Coulomb cap with a tangential dashpot");
  EXPECT_CONTAINS(deck.approximations[2], "the velocity at the step: LAMMPS's granular styles take the half-step");
  EXPECT_CONTAINS(in, "# Approximations (each stated):\n#  - the tangential relative velocity");
  // Under the lagged scheme LAMMPS takes the same velocity: nothing to state.
  Scene lagged = scene;
  lagged.integration.scheme = VelocityScheme::lagged;
  TempDir other("lammps_export_lagged");
  EXPECT_EQ(export_lammps(lagged, initial_state(lagged), other.path()).approximations.size(), 2u);
}

TEST(LammpsExport, AShorterWallIsAStatedRowOfWallDisksAndTheBoxGrowsToHoldThem) {
  TempDir dir("lammps_export");
  const Scene scene = two_disks("4");
  const LammpsDeck deck = export_lammps(scene, initial_state(scene), dir.path());
  ASSERT_EQ(deck.approximations.size(), 5u);
  EXPECT_CONTAINS(deck.approximations[0], "wall \"floor\" (2 points, 14 m) has no exact LAMMPS counterpart");
  EXPECT_CONTAINS(deck.approximations[4], "the box is the domain grown to hold the wall disks");
  const std::string data = read_text(deck.data);
  // 14 m of disks of radius 0.05 (half the smallest mobile radius), at most 0.1 m apart, both ends: 141.
  EXPECT_CONTAINS(data, "\n143 atoms\n");
  EXPECT_CONTAINS(data, "\n3 3 " + g(0.1) + " 2500 -10 0 0\n") << "the first wall disk, centred on the thin wall";
  EXPECT_CONTAINS(data, "\n" + g(-10.05) + " 10 xlo xhi\n") << "grown by its radius past the domain's left edge";
  EXPECT_EQ(read_text(deck.input).find("region wall1"), std::string::npos) << "no plane";
}

TEST(LammpsExport, TheStepsCountFromTheClockTheSceneStartsAt) {
  TempDir dir("lammps_export");
  const Scene scene = two_disks();
  LammpsExportOptions options;
  options.time_origin = 0.04;
  const LammpsDeck deck = export_lammps(scene, initial_state(scene), dir.path(), options);
  EXPECT_EQ(deck.steps, 600.0);
  EXPECT_CONTAINS(read_text(deck.input), "variable time_s equal time+0.040000000000000001\n");
}

TEST(LammpsExport, WhatLammpsCannotExpressIsRefusedAtItsPathBeforeAnythingIsWritten) {
  TempDir dir("lammps_export");
  const auto refusal = [&](const Scene& scene) {
    const SceneError e = scene_error_of([&] { export_lammps(scene, initial_state(scene), dir / "deck"); });
    EXPECT_FALSE(fs::exists(dir / "deck")) << e.what();
    return e;
  };
  const SceneError water = refusal(two_disks("10", R"(, "water": {"density": 1000, "drag_coefficients": [{"cd": 1}]})"));
  EXPECT_EQ(water.file(), "pair.json");
  EXPECT_EQ(water.json_path(), "/water");
  EXPECT_CONTAINS(water.expected(), "remove the water block (--set /water=null)");
  EXPECT_EQ(refusal(two_disks("10", R"(, "damping": {"translational": 1})")).json_path(), "/damping");
  EXPECT_EQ(refusal(two_disks("10", R"(, "stop": {"kinetic_energy_per_particle": 1})")).json_path(), "/stop");
  Scene rolling = two_disks();
  rolling.particle_particle.rolling_resistance = 0.1;
  EXPECT_EQ(refusal(rolling).json_path(), "/contact/particle_particle/rolling_resistance");
}

TEST(LammpsExport, APairLawActsBetweenTheTypesOfItsMaterials) {
  TempDir dir("lammps_export");
  const Scene scene = load_scene_text(std::string(R"({
    "particles": {"list": [{"position": [0, 1], "radius": 0.1, "material": "rubber"},
                           {"position": [1, 1], "radius": 0.1, "material": "rock"}]},
    "contact": {"particle_particle": )") + kLaw + R"(, "materials": ["rubber", "rock"],
                "pairs": [{"materials": ["rock", "rubber"], "kn": 3e6, "ks": 1e6, "mu": 0.2, "eta_n": 5, "eta_s": 0}]},
    "domain": {"min": [-2, -2], "max": [3, 3]},
    "time": {"dt": 1e-4, "end": 0.1}})",
                                      "pairs.json");
  const LammpsDeck deck = export_lammps(scene, initial_state(scene), dir.path());
  const std::string in = read_text(deck.input);
  // Three rows (none, rubber, rock): mobile types 1..3, fixed 4..6, wall 7..9; rubber is type 2, rock type 3.
  EXPECT_EQ(deck.fixed_types, (std::vector<int>{4, 5, 6, 7, 8, 9}));
  EXPECT_CONTAINS(in, "pair_coeff 2 3 " + lammps_law_words(lammps_law(scene.pairs[0].law, "pairs.json", "/contact/pairs/0")));
  EXPECT_CONTAINS(in, "pair_coeff 2 2 " +
                          lammps_law_words(lammps_law(scene.particle_particle, "pairs.json", "/contact/particle_particle")));
  EXPECT_CONTAINS(in, "pair_coeff 1 1 hooke 0 0") << "no disk without a material";
}

}  // namespace
}  // namespace debrisbox
