#include "app/bench/lammps_process.h"

#include <unistd.h>

#include <cstdio>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "io/atomic_file.h"
#include "process/child_process.h"
#include "process/program_path.h"

namespace debrisbox {

namespace fs = std::filesystem;

namespace {

std::string tail(const std::string& text, std::size_t chars) {
  return text.size() <= chars ? text : "..." + text.substr(text.size() - chars);
}

// env -C DIR OMP_NUM_THREADS=1 [mpirun -np N --oversubscribe [--allow-run-as-root]] lmp -in in.debrisbox ...
std::vector<std::string> lammps_arguments(const LammpsPrograms& p, const fs::path& dir, int ranks) {
  std::vector<std::string> args{"-C", dir.string(), "OMP_NUM_THREADS=1"};
  if (ranks > 1) {
    args.insert(args.end(), {p.mpirun.string(), "-np", std::to_string(ranks), "--oversubscribe"});
    if (::geteuid() == 0) args.push_back("--allow-run-as-root");
  }
  args.insert(args.end(), {p.lmp.string(), "-in", "in.debrisbox", "-log", "log.bench", "-screen", "none"});
  return args;
}

}  // namespace

std::optional<LoopTime> parse_loop_time(const std::string& log) {
  std::optional<LoopTime> found;
  std::stringstream lines(log);
  std::string line;
  while (std::getline(lines, line)) {
    LoopTime t;
    long long steps = 0, atoms = 0;
    if (std::sscanf(line.c_str(), "Loop time of %lf on %d procs for %lld steps with %lld atoms", &t.seconds,
                    &t.procs, &steps, &atoms) == 4) {
      t.steps = steps;
      t.atoms = atoms;
      found = t;
    }
  }
  return found;
}

std::string parse_lammps_version(const std::string& log) {
  const std::string prefix = "LAMMPS (";
  const std::size_t at = log.find(prefix);
  const std::size_t end = at == std::string::npos ? at : log.find(')', at);
  if (end == std::string::npos) return "unknown";
  return log.substr(at + prefix.size(), end - at - prefix.size());
}

std::optional<std::string> find_lammps_programs(LammpsPrograms& programs) {
  const auto env = find_on_path("env");
  const auto lmp = find_on_path("lmp");
  const auto mpirun = find_on_path("mpirun");
  if (!lmp) return "lmp (LAMMPS) is not on PATH: install Debian's lammps package (README, command 2)";
  if (!mpirun) return "mpirun is not on PATH: install Open MPI (Debian's lammps package brings it)";
  if (!env) return "env is not on PATH";
  programs = {*env, *lmp, *mpirun};
  return std::nullopt;
}

LammpsRun run_lammps(const LammpsPrograms& programs, const fs::path& deck_dir, int ranks) {
  const fs::path output = deck_dir / "output.bench";
  const fs::path log_file = deck_dir / "log.bench";
  fs::remove(log_file);
  const int status =
      spawn(programs.env, lammps_arguments(programs, fs::absolute(deck_dir), ranks), background_job(output))
          .wait()
          .shell_code();
  LammpsRun run;
  if (fs::exists(log_file)) run.log = read_file(log_file);
  const auto loop = parse_loop_time(run.log);
  if (status != 0 || !loop) {
    throw std::runtime_error("LAMMPS on " + deck_dir.string() + " (" + std::to_string(ranks) + " rank(s)) ended with status " +
                             std::to_string(status) + " and no loop time: " + tail(run.log + read_file(output), 600));
  }
  run.loop = *loop;
  return run;
}

}  // namespace debrisbox
