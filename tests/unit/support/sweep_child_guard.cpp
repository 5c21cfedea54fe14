// The guard of sweep_child_guard.h: before main(), a test binary started with --no-render ends here.
#include "unit/support/sweep_child_guard.h"

#include <unistd.h>

#include <cstdio>
#include <string>

#include "unit/support/expect.h"

namespace debrisbox::test_support {

namespace {

const bool kGuarded = [] {
  const std::string cmdline = read_text("/proc/self/cmdline");  // the arguments, each ended by a NUL
  if (cmdline.find(std::string("--no-render") + '\0') != std::string::npos) {
    std::printf("error: %s\n", kSweepChildGuardError);
    std::fflush(stdout);
    ::_exit(kSweepChildGuardStatus);
  }
  return true;
}();

}  // namespace

bool sweep_child_guard_installed() { return kGuarded; }

}  // namespace debrisbox::test_support
