// What the lammps tests share: export a scene, run LAMMPS's `lmp` on the deck, run debrisbox on the same
// scene, and read both codes' outputs. `lmp` is part of the install command (README), so a test FAILS when it
// is not on PATH, never skips.
#pragma once

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "io/csv_table.h"
#include "io/states/lammps_dump.h"
#include "io/states/state_disk.h"
#include "scenes/cli_fixture.h"

namespace debrisbox::testing {

// The lmp executable on PATH, or "" (the caller fails).
inline std::string find_lmp() {
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path ? path : "");
  std::string d;
  while (std::getline(dirs, d, ':')) {
    const fs::path p = fs::path(d.empty() ? "." : d) / "lmp";
    if (access(p.c_str(), X_OK) == 0) return p.string();
  }
  return "";
}

// Runs `lmp -in in.debrisbox ARGS` in `deck_dir`; its exit status (log in deck_dir/lmp.out).
inline int run_lmp(const fs::path& deck_dir, const std::string& args = "") {
  const std::string lmp = find_lmp();
  if (lmp.empty()) {
    ADD_FAILURE() << "lmp (Debian's lammps) is not on PATH: it is in the install command (README)";
    return -1;
  }
  const std::string cmd = "cd '" + deck_dir.string() + "' && OMP_NUM_THREADS=1 '" + lmp +
                          "' -in in.debrisbox -log none -echo none " + args + " > lmp.out 2>&1 < /dev/null";
  const int raw = std::system(cmd.c_str());
  return WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
}

inline std::vector<StateDisk> read_dump(const fs::path& file, const std::set<std::int64_t>& fixed = {}) {
  return parse_lammps_dump(slurp(file), file.string(), fixed);
}

// fix ave/time's file: '#' lines, then step, time, ke, mean speed, max speed, mean vx, mean vy, mobile count.
struct LammpsSeries {
  std::vector<double> time, ke, mean_speed, max_speed, vx, vy, count;
};

inline LammpsSeries read_lammps_series(const fs::path& file) {
  LammpsSeries s;
  std::stringstream in(slurp(file));
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::stringstream row(line);
    double step = 0, t = 0, ke = 0, sp = 0, mx = 0, vx = 0, vy = 0, n = 0;
    row >> step >> t >> ke >> sp >> mx >> vx >> vy >> n;
    s.time.push_back(t);
    s.ke.push_back(ke);
    s.mean_speed.push_back(sp);
    s.max_speed.push_back(mx);
    s.vx.push_back(vx);
    s.vy.push_back(vy);
    s.count.push_back(n);
  }
  return s;
}

// debrisbox's final state of a run folder, as `export csv` writes it (id,x,y,r,vx,vy,omega,fixed).
inline CsvTable debrisbox_final_state(const ScratchDir& dir, const std::string& run) {
  const CliResult r = run_cli(dir, "export csv " + run);
  EXPECT_EQ(r.status, 0) << r.err;
  return read_csv_table(dir / (run + "/state.csv"));
}

// Exports `scene` (a file in dir) to dir/DECK and runs lmp on it; expects both to succeed.
inline void export_and_run_lmp(const ScratchDir& dir, const std::string& scene, const std::string& deck,
                               const std::string& lmp_args = "") {
  const CliResult e = run_cli(dir, "export lammps " + scene + " -o " + deck);
  ASSERT_EQ(e.status, 0) << e.err << e.out;
  ASSERT_EQ(run_lmp(dir / deck, lmp_args), 0) << slurp(dir / deck / "lmp.out");
}

}  // namespace debrisbox::testing
