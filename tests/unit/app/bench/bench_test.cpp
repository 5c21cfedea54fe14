// `debrisbox bench` (src/app/bench/bench.h) on a pile of 20 disks for 100 steps: the table's row and the CSV
// (throughput is measured, never asserted; the counts are), the velocity scheme named, an unknown case or scheme
// refused with exit 2, and --vs-lammps
// handed to bench_lammps (its refusal here).
#include "app/bench/bench.h"

#include <gtest/gtest.h>

#include <string>

#include "unit/support/expect.h"
#include "unit/support/temp_dir.h"
#include "version.h"

namespace debrisbox {
namespace {

using test_support::stderr_of;
using test_support::stdout_of;
using test_support::TempDir;

TEST(Bench, APileIsTimedForTheStepsAskedAndWrittenToTheCsv) {
  TempDir dir("bench");
  BenchOptions o;
  o.sizes = {20};
  o.cases = {"pile"};
  o.steps = 100;
  o.csv = (dir / "bench.csv").string();
  int status = -1;
  const std::string out = stdout_of(status, [&] { return bench_command(o); });
  EXPECT_EQ(status, 0);
  EXPECT_EQ(out.rfind("debrisbox " + std::string(kVersion) + " bench: one core, Table 1 law", 0), 0u) << out;
  EXPECT_CONTAINS(out, "\npile                   20 ");
  EXPECT_CONTAINS(out, "     100\n") << "the steps asked for";
  const std::string csv = test_support::read_text(o.csv);
  EXPECT_EQ(csv.rfind("# debrisbox " + std::string(kVersion) + " bench, semi_implicit velocity scheme\ncase,n,particle_steps_per_s,contacts_per_particle,"
                      "proxy_moves_per_particle_step,steps\npile,20,",
                      0),
            0u)
      << csv;
  EXPECT_EQ(csv.substr(csv.size() - 5), ",100\n") << "one row, its steps last";
}

TEST(Bench, TheLaggedSchemeIsMeasuredWhenAskedAndNamedInTheHeader) {
  BenchOptions o;
  o.sizes = {20};
  o.cases = {"pile"};
  o.steps = 50;
  o.scheme = "lagged";
  int status = -1;
  const std::string out = stdout_of(status, [&] { return bench_command(o); });
  EXPECT_EQ(status, 0);
  EXPECT_CONTAINS(out, "Table 1 law, lagged velocity scheme") << out;
}

TEST(Bench, AnUnknownSchemeIsRefused) {
  BenchOptions o;
  o.scheme = "verlet";
  int status = -1;
  EXPECT_EQ(stderr_of(status, [&] { return bench_command(o); }),
            "error: --scheme: expected semi_implicit or lagged, found \"verlet\"\n");
  EXPECT_EQ(status, 2);
}

TEST(Bench, AnUnknownCaseIsRefused) {
  BenchOptions o;
  o.cases = {"pile", "avalanche"};
  int status = -1;
  EXPECT_EQ(stderr_of(status, [&] { return bench_command(o); }),
            "error: --case: expected collapse, pile or frames, found \"avalanche\"\n");
  EXPECT_EQ(status, 2);
}

TEST(Bench, VsLammpsIsHandedOnWithItsOptions) {
  BenchOptions o;
  o.vs_lammps = true;
  o.cases = {"collapse"};
  int status = -1;
  EXPECT_EQ(stderr_of(status, [&] { return bench_command(o); }),
            "error: --case: with --vs-lammps expected flow or pile, found \"collapse\"\n");
  EXPECT_EQ(status, 2);
}

}  // namespace
}  // namespace debrisbox
