// LAMMPS as `debrisbox bench --vs-lammps` runs it: found on PATH, started on an exported deck (one process on
// the CPUs this one is bound to, or two MPI ranks through mpirun), and timed by the "Loop time" line of its
// own log, which covers its run loop only (not reading the data file or the set-up before the first step).
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

namespace debrisbox {

// "Loop time of T on P procs for N steps with A atoms": the last such line of a LAMMPS log.
struct LoopTime {
  double seconds = 0.0;
  int procs = 0;
  std::int64_t steps = 0;
  std::int64_t atoms = 0;
};
std::optional<LoopTime> parse_loop_time(const std::string& log);

// "29 Sep 2021 - Update 2" from the log's first line "LAMMPS (29 Sep 2021 - Update 2)"; "unknown" without it.
std::string parse_lammps_version(const std::string& log);

struct LammpsPrograms {
  std::filesystem::path env;     // env(1): runs LAMMPS in the deck's folder with OMP_NUM_THREADS=1
  std::filesystem::path lmp;
  std::filesystem::path mpirun;  // Open MPI's
};

// The programs from PATH (process/program_path.h), or a message naming the one missing.
std::optional<std::string> find_lammps_programs(LammpsPrograms& programs);

struct LammpsRun {
  LoopTime loop;
  std::string log;  // the whole log, for the version line
};

// Runs the deck in.debrisbox of `deck_dir` (`lmp -in in.debrisbox -log log.bench -screen none`, under mpirun
// with `ranks` > 1) and waits for it. std::runtime_error with the tail of its output when it fails.
LammpsRun run_lammps(const LammpsPrograms& programs, const std::filesystem::path& deck_dir, int ranks);

}  // namespace debrisbox
