// `debrisbox bench --vs-lammps` (src/app/bench/bench_lammps.h) with stand-ins for LAMMPS and mpirun (shell scripts
// that write the log LAMMPS would, with a loop time of 1 µs for the case's 50 steps): the options and a missing
// LAMMPS refused (exit 2), and a pile of 10 disks set up, exported and timed, its LAMMPS columns the stand-in's
// known 10 x 50 / 1e-6 = 500 M particle-steps/s, the table and the CSV.
#include "app/bench/bench_lammps.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "unit/support/expect.h"
#include "unit/support/scoped_env.h"
#include "unit/support/temp_dir.h"

namespace debrisbox {
namespace {

namespace fs = std::filesystem;
using test_support::ScopedEnv;
using test_support::ScopedWorkingDirectory;
using test_support::stderr_of;
using test_support::stdout_of;
using test_support::TempDir;
using test_support::write_text;

void write_program(const fs::path& file, const std::string& script) {
  write_text(file, script);
  fs::permissions(file, fs::perms::owner_all);
}

VsLammpsOptions pile_of_ten() {
  VsLammpsOptions o;
  o.sizes = {10};
  o.cases = {"pile"};
  o.steps = 50;
  o.repetitions = 1;
  return o;
}

TEST(BenchLammps, BadOptionsAndAMissingLammpsAreRefused) {
  TempDir dir("bench_lammps");
  VsLammpsOptions o = pile_of_ten();
  o.repetitions = 0;
  int status = -1;
  EXPECT_EQ(stderr_of(status, [&] { return bench_vs_lammps(o); }),
            "error: --repetitions: expected at least 1 (3 by default), found 0\n");
  EXPECT_EQ(status, 2);
  const ScopedEnv path("PATH", dir.path().string());
  EXPECT_EQ(stderr_of(status, [&] { return bench_vs_lammps(pile_of_ten()); }),
            "error: bench --vs-lammps: lmp (LAMMPS) is not on PATH: install Debian's lammps package (README, command 2)\n");
  EXPECT_EQ(status, 2);
}

TEST(BenchLammps, APileIsExportedAndTimedInBothPrograms) {
  TempDir dir("bench_lammps");
  write_program(dir / "bin" / "lmp", "#!/bin/sh\nprintf 'LAMMPS (stand-in)\\nLoop time of 1e-06 on 1 procs for 50 steps "
                                     "with 10 atoms\\n' > log.bench\n");
  write_program(dir / "bin" / "mpirun", "#!/bin/sh\nwhile [ \"${1##*/}\" != lmp ]; do shift; done\nexec \"$@\"\n");
  const ScopedEnv path("PATH", (dir / "bin").string() + ":" + std::string(std::getenv("PATH")));
  const ScopedWorkingDirectory here(dir.path());  // the decks go to out/bench-lammps/
  VsLammpsOptions o = pile_of_ten();
  o.csv = (dir / "vs.csv").string();
  int status = -1;
  const std::string out = stdout_of(status, [&] { return bench_vs_lammps(o); });
  EXPECT_EQ(status, 0);
  EXPECT_TRUE(fs::exists(dir / "out" / "bench-lammps" / "pile-10" / "in.debrisbox"));
  // case, N mobile, fixed, steps, debrisbox, LAMMPS 1 (500.00), ratio, LAMMPS 2 MPI (500.00), ratio.
  const std::size_t row = out.find("\npile ");
  ASSERT_NE(row, std::string::npos) << out;
  std::istringstream line(out.substr(row + 1, out.find('\n', row + 1) - row - 1));
  std::vector<std::string> cells;
  for (std::string cell; line >> cell;) cells.push_back(cell);
  ASSERT_EQ(cells.size(), 9u) << out;
  EXPECT_EQ(cells[0] + " " + cells[1] + " " + cells[2] + " " + cells[3], "pile 10 0 50");
  EXPECT_GT(std::stod(cells[4]), 0.0) << "debrisbox's rate, measured";
  EXPECT_EQ(cells[5], "500.00");
  EXPECT_EQ(cells[7], "500.00");
  EXPECT_NEAR(std::stod(cells[6]), std::stod(cells[4]) / 500.0, 0.01) << "the ratio debrisbox / LAMMPS";
  EXPECT_CONTAINS(out, "\n(LAMMPS stand-in)\n");
  EXPECT_CONTAINS(out, "LAMMPS's decks differ from the scenes thus: the tangential relative velocity");
  EXPECT_CONTAINS(test_support::read_text(o.csv), "stand-in");
}

}  // namespace
}  // namespace debrisbox
