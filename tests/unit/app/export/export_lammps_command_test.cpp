// `debrisbox export lammps` (src/app/export/export_lammps_command.h): the deck of a scene written where asked, with
// what it prints (the files, the steps, the frozen types, the approximations, how to run it), and exit 2 for a
// scene that would be refused or that LAMMPS cannot express.
#include "app/export/export_lammps_command.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "app/exit_status.h"
#include "unit/support/expect.h"
#include "unit/support/temp_dir.h"

namespace debrisbox {
namespace {

namespace fs = std::filesystem;
using test_support::stderr_of;
using test_support::stdout_of;
using test_support::TempDir;
using test_support::write_text;

ExportLammpsOptions options(const TempDir& dir, const std::string& extra = "") {
  write_text(dir / "pile.json", R"({"particles": {"list": [{"position": [0, 0.5], "radius": 0.1}]},
    "geometry": {"walls": [{"name": "floor", "points": [[-20, 0], [20, 0]]}]},
    "contact": {"particle_particle": {"kn": 1e6, "ks": 5e5, "mu": 0.5, "eta_n": 20, "eta_s": 0},
                "particle_wall": {"kn": 1e6, "ks": 5e5, "mu": 0.5, "eta_n": 20, "eta_s": 0}},
    "domain": {"min": [-10, -1], "max": [10, 5]},
    "time": {"dt": 1e-4, "end": 0.2})" + extra + "}");
  ExportLammpsOptions o;
  o.scene = (dir / "pile.json").string();
  o.output = (dir / "deck").string();
  o.cache_dir = (dir / "cache").string();
  return o;
}

TEST(ExportLammpsCommand, TheDeckIsWrittenAndWhatItIsPrinted) {
  TempDir dir("export_lammps_command");
  const ExportLammpsOptions o = options(dir);
  int status = -1;
  const std::string out = stdout_of(status, [&] { return export_lammps_command(o); });
  EXPECT_EQ(status, kExitDone);
  EXPECT_TRUE(fs::exists(dir / "deck" / "in.debrisbox"));
  EXPECT_TRUE(fs::exists(dir / "deck" / "data.debrisbox"));
  EXPECT_EQ(out.rfind("wrote " + (dir / "deck" / "in.debrisbox").string() + "\nwrote " +
                          (dir / "deck" / "data.debrisbox").string() + "\nsteps: 2000 of 0.0001 s\n"
                          "fixed (frozen) atom types: 2,3\napproximations:\n  - the tangential relative velocity",
                      0),
            0u)
      << out;
  EXPECT_EQ(out.find("Coulomb cap"), std::string::npos) << "no tangential dashpot, no such difference";
  EXPECT_CONTAINS(out, "run it: cd " + o.output + " && lmp -in in.debrisbox\n   or: cd " + o.output +
                           " && mpirun -np N lmp -in in.debrisbox\n");
}

TEST(ExportLammpsCommand, WhatLammpsCannotExpressOrABadSceneExitsTwo) {
  TempDir dir("export_lammps_command");
  int status = -1;
  std::string err = stderr_of(status, [&] {
    return export_lammps_command(options(dir, R"(, "damping": {"translational": 1})"));
  });
  EXPECT_EQ(status, kExitBadInput);
  EXPECT_CONTAINS(err, "error: " + (dir / "pile.json").string() + ": /damping: expected no global damping for LAMMPS");
  EXPECT_FALSE(fs::exists(dir / "deck"));
  err = stderr_of(status, [&] { return export_lammps_command(options(dir, R"(, "time": {"dt": 1})")); });
  EXPECT_EQ(status, kExitBadInput);
  EXPECT_CONTAINS(err, "error: " + (dir / "pile.json").string() + ": /time: expected each key at most once in an object");
}

}  // namespace
}  // namespace debrisbox
