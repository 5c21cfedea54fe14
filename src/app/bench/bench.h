// `debrisbox bench`: particle-steps per second on standard cases, one core. Not a test: it never fails,
// it reports throughput (and contacts per particle, so cases can be compared) and writes CSV on request.
#pragma once

#include <string>
#include <vector>

namespace debrisbox {

struct BenchOptions {
  std::vector<int> sizes{1000, 10000, 100000};
  std::vector<std::string> cases;  // empty: collapse and pile (with vs_lammps: flow and pile)
  double min_seconds = 2.0;  // measured wall time per case at least
  int steps = 0;             // > 0: measure exactly this many steps (for instruction counts under callgrind)
  std::string csv;
  bool vs_lammps = false;    // the same scenes in debrisbox and LAMMPS (app/bench/bench_lammps.h)
  int repetitions = 3;       // with vs_lammps: interleaved runs of each program per case
  std::string scheme = "semi_implicit";  // the velocity scheme (scene/scene.h, VelocityScheme): or "lagged"
};

int bench_command(const BenchOptions& options);

}  // namespace debrisbox
