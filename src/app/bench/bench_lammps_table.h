// What `debrisbox bench --vs-lammps` concludes from its timings, as plain data and text: the cases it plans
// from its options (and the options it refuses), the medians of each case's repetitions, particle-steps per
// second of each program and their ratio, the printed table and the CSV. Pure: no clock, no process here.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace debrisbox {

// The options of `bench --vs-lammps` (filled from `debrisbox bench`'s own).
struct VsLammpsOptions {
  std::vector<int> sizes{1000, 10000, 100000};  // disks of the settled piles
  std::vector<std::string> cases{"flow", "pile"};
  std::int64_t steps = 0;  // > 0: every case runs exactly this many steps; 0: default_steps
  int repetitions = 3;     // runs of each program per case, interleaved
  std::string csv;
};

// Why the options cannot run (a message for `error: ...`), or nothing when they can.
std::optional<std::string> vs_lammps_option_error(const VsLammpsOptions& options);

// One case to time: `name` is "flow" (the bed flow, 1 000 mobile disks) or "pile" (`disks` settled disks).
struct VsLammpsCase {
  std::string name;
  int disks = 0;
  std::int64_t steps = 0;
};

// Steps a case runs by default: 10⁷ particle-steps (a few seconds of LAMMPS on one core), at least 100.
std::int64_t default_steps(int disks);

// The cases in the order they run: the flow first, then a pile per size.
std::vector<VsLammpsCase> plan_vs_lammps(const VsLammpsOptions& options);

// Loop times (s) of one case's repetitions: debrisbox, LAMMPS on one core, LAMMPS on two MPI ranks.
struct CaseTimes {
  std::string name;
  std::int64_t mobile = 0;  // mobile disks: the particles of "particle-steps" (fixed bed disks are not counted)
  std::int64_t fixed = 0;
  std::int64_t steps = 0;
  std::vector<double> debrisbox, lammps1, lammps2;
};

// The table's row: medians as particle-steps per second, ratios debrisbox / LAMMPS (> 1: debrisbox faster).
struct CaseRow {
  std::string name;
  std::int64_t mobile = 0, fixed = 0, steps = 0;
  int repetitions = 0;
  double debrisbox_rate = 0.0, lammps1_rate = 0.0, lammps2_rate = 0.0;  // particle-steps/s
  double ratio1 = 0.0, ratio2 = 0.0;
};

double median(std::vector<double> values);  // NaN for none
CaseRow summarise(const CaseTimes& times);

// The table as printed: a header line, then one line per row (rates in M particle-steps/s).
std::string vs_lammps_header();
std::string vs_lammps_row(const CaseRow& row);
std::string vs_lammps_table(const std::vector<CaseRow>& rows);

// The CSV: a provenance comment (both programs' versions, how the time was measured), a header, the rows.
std::string vs_lammps_csv(const std::vector<CaseRow>& rows, const std::string& debrisbox_version,
                          const std::string& lammps_version);

}  // namespace debrisbox
