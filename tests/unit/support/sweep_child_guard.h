// A sweep (and so `debrisbox verify`) runs this program's own file (/proc/self/exe) once per run; in a unit test that
// file is the test binary. So that such a run can never run the tests again, sweep_child_guard.cpp ends any process
// of the test binary started as a sweep's run (its arguments hold --no-render, which no test run has) before main(),
// printing kSweepChildGuardError and exiting with kSweepChildGuardStatus. A sweep under test then sees every run fail
// that way, at once: what it does with failed runs can be tested without the program.
#pragma once

namespace debrisbox::test_support {

inline constexpr int kSweepChildGuardStatus = 99;
inline constexpr const char* kSweepChildGuardError = "the unit test binary was started as a sweep's run";

// True once the guard has looked at this process's arguments (always, in the test process itself).
bool sweep_child_guard_installed();

}  // namespace debrisbox::test_support
