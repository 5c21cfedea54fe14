// LAMMPS as `bench --vs-lammps` runs it (src/app/bench/lammps_process.h): the loop time and version read from a log,
// the programs refused when missing from PATH, and a run of a stand-in `lmp` (a shell script that writes the log
// LAMMPS would) on one core and, through a stand-in `mpirun`, on two ranks.
#include "app/bench/lammps_process.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <stdexcept>
#include <string>

#include "unit/support/expect.h"
#include "unit/support/scoped_env.h"
#include "unit/support/temp_dir.h"

namespace debrisbox {
namespace {

namespace fs = std::filesystem;
using test_support::ScopedEnv;
using test_support::TempDir;
using test_support::write_text;

void write_program(const fs::path& file, const std::string& script) {
  write_text(file, script);
  fs::permissions(file, fs::perms::owner_all);
}

TEST(LammpsProcess, TheLastLoopTimeAndTheVersionAreReadFromTheLog) {
  const std::string log = "LAMMPS (29 Sep 2021 - Update 2)\nLoop time of 0.5 on 1 procs for 10 steps with 4 atoms\n"
                          "...\nLoop time of 2.25 on 2 procs for 1000 steps with 1200 atoms\n\nTotal wall time: 0:00:03\n";
  const std::optional<LoopTime> t = parse_loop_time(log);
  ASSERT_TRUE(t);
  EXPECT_EQ(t->seconds, 2.25);
  EXPECT_EQ(t->procs, 2);
  EXPECT_EQ(t->steps, 1000);
  EXPECT_EQ(t->atoms, 1200);
  EXPECT_FALSE(parse_loop_time("ERROR: Lost atoms\n"));
  EXPECT_EQ(parse_lammps_version(log), "29 Sep 2021 - Update 2");
  EXPECT_EQ(parse_lammps_version("no banner"), "unknown");
}

TEST(LammpsProcess, MissingProgramsAreNamed) {
  TempDir dir("lammps_process");
  LammpsPrograms programs;
  {
    const ScopedEnv path("PATH", dir.path().string());
    EXPECT_EQ(find_lammps_programs(programs), "lmp (LAMMPS) is not on PATH: install Debian's lammps package (README, command 2)");
  }
  write_program(dir / "lmp", "#!/bin/sh\n");
  const ScopedEnv path("PATH", dir.path().string());
  EXPECT_EQ(find_lammps_programs(programs), "mpirun is not on PATH: install Open MPI (Debian's lammps package brings it)");
}

// Stand-ins: `lmp` writes the log LAMMPS would (-log log.bench in its working directory) with its ranks from
// OMPI_RANKS, which the `mpirun` stand-in sets before running what follows its own options.
void write_stand_ins(const fs::path& bin) {
  write_program(bin / "lmp", "#!/bin/sh\nprintf 'LAMMPS (test stand-in)\\nLoop time of 0.125 on %s procs for 50 steps "
                             "with 7 atoms\\n' \"${OMPI_RANKS:-1}\" > log.bench\necho \"$@\" > args.bench\n");
  write_program(bin / "mpirun", "#!/bin/sh\nexport OMPI_RANKS=$2\nwhile [ \"${1##*/}\" != lmp ]; do shift; done\nexec \"$@\"\n");
}

TEST(LammpsProcess, ARunIsTimedByItsLogsLoopTime) {
  TempDir dir("lammps_process");
  write_stand_ins(dir / "bin");
  const ScopedEnv path("PATH", (dir / "bin").string() + ":" + std::string(std::getenv("PATH")));
  LammpsPrograms programs;
  ASSERT_EQ(find_lammps_programs(programs), std::nullopt);
  EXPECT_EQ(programs.lmp, dir / "bin" / "lmp");
  fs::create_directories(dir / "deck");
  const LammpsRun one = run_lammps(programs, dir / "deck", 1);
  EXPECT_EQ(one.loop.seconds, 0.125);
  EXPECT_EQ(one.loop.procs, 1);
  EXPECT_EQ(one.loop.steps, 50);
  EXPECT_EQ(test_support::read_text(dir / "deck" / "args.bench"), "-in in.debrisbox -log log.bench -screen none\n")
      << "run in the deck's folder";
  const LammpsRun two = run_lammps(programs, dir / "deck", 2);
  EXPECT_EQ(two.loop.procs, 2) << "through mpirun -np 2";
  EXPECT_EQ(parse_lammps_version(two.log), "test stand-in");
}

TEST(LammpsProcess, ARunWithoutALoopTimeFailsWithTheTailOfItsOutput) {
  TempDir dir("lammps_process");
  write_program(dir / "bin" / "lmp", "#!/bin/sh\necho 'ERROR: Lost atoms: original 7 current 6'\nexit 1\n");
  write_program(dir / "bin" / "mpirun", "#!/bin/sh\n");
  const ScopedEnv path("PATH", (dir / "bin").string() + ":" + std::string(std::getenv("PATH")));
  LammpsPrograms programs;
  ASSERT_EQ(find_lammps_programs(programs), std::nullopt);
  fs::create_directories(dir / "deck");
  try {
    run_lammps(programs, dir / "deck", 1);
    ADD_FAILURE() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_CONTAINS(std::string(e.what()), "(1 rank(s)) ended with status 1 and no loop time: ERROR: Lost atoms");
  }
}

}  // namespace
}  // namespace debrisbox
