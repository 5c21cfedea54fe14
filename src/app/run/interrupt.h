// SIGINT and SIGTERM during a run: the handler only notes the signal; the run loop sees it after the step
// in progress, writes its rolling checkpoint and stops with exit status 128 + the signal (130, 143), as a
// shell reports a process killed by it. A second Ctrl-C kills at once (the handler is reset after the first).
#pragma once

namespace debrisbox {

// Installs the handlers for its lifetime (restoring the previous ones after).
class InterruptGuard {
 public:
  InterruptGuard();
  ~InterruptGuard();
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;
};

// The signal received since the guard was installed, or 0.
int interrupt_signal();

}  // namespace debrisbox
