// How a child process ended: the exit code it gave, or the signal that killed it. One type for every caller,
// so that "exit status 1" and "signal 9" are spelled once, and the shell's single number (128 + the signal)
// is derived in one place for the tables and messages that print it.
#pragma once

#include <string>

namespace debrisbox {

class ChildExit {
 public:
  static ChildExit exited(int code) { return ChildExit(code, 0); }
  static ChildExit killed_by(int signal) { return ChildExit(0, signal); }
  // From the status word waitpid(2) fills in (a process that ended, not one stopped or continued).
  static ChildExit from_wait_status(int raw);

  bool success() const { return signal_ == 0 && code_ == 0; }
  bool killed() const { return signal_ != 0; }
  int exit_code() const { return code_; }  // 0 when killed
  int signal() const { return signal_; }   // 0 when it exited

  // The exit code, or 128 + the signal, as a shell reports it ($?).
  int shell_code() const { return killed() ? 128 + signal_ : code_; }

  // "exit status 3" or "signal 9", for messages.
  std::string describe() const;

  bool operator==(const ChildExit&) const = default;

 private:
  ChildExit(int code, int signal) : code_(code), signal_(signal) {}
  int code_;
  int signal_;
};

}  // namespace debrisbox
