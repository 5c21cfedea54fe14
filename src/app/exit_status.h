// What every command's exit status means (docs/usage.md, "Exit status"): 0 the results can be trusted, 2 refused
// before any work started, 3 stopped by the watchdog, 1 any other failure (a full disk). A run stopped by
// SIGINT or SIGTERM exits with 128 + the signal (130, 143), after its rolling checkpoint.
#pragma once

namespace debrisbox {

enum ExitStatus : int { kExitDone = 0, kExitFailure = 1, kExitBadInput = 2, kExitWatchdog = 3 };

}  // namespace debrisbox
