#include "process/child_exit.h"

#include <sys/wait.h>

namespace debrisbox {

ChildExit ChildExit::from_wait_status(int raw) {
  if (WIFSIGNALED(raw)) return killed_by(WTERMSIG(raw));
  return exited(WIFEXITED(raw) ? WEXITSTATUS(raw) : 0);
}

std::string ChildExit::describe() const {
  return killed() ? "signal " + std::to_string(signal_) : "exit status " + std::to_string(code_);
}

}  // namespace debrisbox
