// `debrisbox bench`: particle-steps per second on standard cases, one core. Not a test: it never fails,
// it reports throughput (and contacts per particle, so cases can be compared) and writes CSV on request.
#pragma once

#include <string>
#include <vector>

namespace debrisbox {

struct BenchOptions {
  std::vector<int> sizes{1000, 10000, 100000};
  std::vector<std::string> cases{"collapse", "pile"};
  double min_seconds = 2.0;  // measured wall time per case at least
  int steps = 0;             // > 0: measure exactly this many steps (for instruction counts under callgrind)
  std::string csv;
};

int bench_command(const BenchOptions& options);

}  // namespace debrisbox
