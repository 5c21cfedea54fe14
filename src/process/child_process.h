// Starting another program and waiting for it: every child process of debrisbox (the runs of a sweep, LAMMPS,
// ffmpeg, gnuplot) goes through spawn(). There is no shell: the program gets the words it is given, so that no
// file name is ever parsed as a command. The standard streams are redirected as asked, the child may get a
// process group of its own (a Ctrl-C at the terminal then reaches debrisbox alone, which decides what the child
// should do) and a parent-death signal (Linux's PR_SET_PDEATHSIG: the kernel sends it should the thread that
// started the child die first, so that no child is left running unattended).
//
// spawn() returns only once the program runs: a program that cannot be executed, or a redirection that cannot
// be opened, is a SpawnError naming it, not an exit status 127 to be told apart from the program's own.
#pragma once

#include <sys/types.h>

#include <cstddef>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "process/child_exit.h"

namespace debrisbox {

// Where a child's stdin comes from. Files are named as this process sees them (before any working_dir).
struct InputSource {
  enum class Kind { inherit, null, pipe, file };
  Kind kind = Kind::inherit;
  std::filesystem::path file;

  static InputSource inherit() { return {}; }
  static InputSource null() { return {Kind::null, {}}; }
  static InputSource pipe() { return {Kind::pipe, {}}; }  // written with ChildProcess::write_stdin
  static InputSource from_file(std::filesystem::path f) { return {Kind::file, std::move(f)}; }
};

// Where a child's stdout or stderr goes. A file is created or truncated (mode 0644 less the umask).
struct OutputSink {
  enum class Kind { inherit, null, file, same_as_stdout };
  Kind kind = Kind::inherit;
  std::filesystem::path file;

  static OutputSink inherit() { return {}; }
  static OutputSink null() { return {Kind::null, {}}; }
  static OutputSink to_file(std::filesystem::path f) { return {Kind::file, std::move(f)}; }
  static OutputSink same_as_stdout() { return {Kind::same_as_stdout, {}}; }  // stderr only: `2>&1`
};

struct SpawnOptions {
  InputSource stdin_from;
  OutputSink stdout_to;
  OutputSink stderr_to;
  std::filesystem::path working_dir;  // empty: this process's
  bool own_process_group = false;
  int parent_death_signal = 0;  // 0: none
};

// The options of a child that works on its own until it ends (the runs of a sweep, LAMMPS): stdin from /dev/null,
// stdout and stderr into `output`, a process group of its own (a Ctrl-C at the terminal reaches debrisbox alone,
// which passes it on once: a second SIGINT would end a run without its checkpoint), and SIGTERM should debrisbox
// die first.
SpawnOptions background_job(const std::filesystem::path& output);

// A child that could not be started: the message names the program and the step that failed.
class SpawnError : public std::runtime_error {
 public:
  SpawnError(const std::string& what, int error) : std::runtime_error(what), error_(error) {}
  int error() const { return error_; }  // the errno

 private:
  int error_;
};

// A started child. Destroying one that has not been waited for closes its stdin pipe and leaves it running
// (its parent-death signal, if any, still ends it with this process): a sweep stopped by an error must not
// cut its runs short of their checkpoints. Wait for it, or kill_and_wait(), to reap it.
class ChildProcess {
 public:
  ChildProcess(ChildProcess&& other) noexcept;
  ChildProcess& operator=(ChildProcess&& other) noexcept;
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;
  ~ChildProcess();

  pid_t pid() const { return pid_; }
  // The status, once wait() or try_wait() has seen the child end.
  const std::optional<ChildExit>& status() const { return status_; }

  // Writes all of `data` to the child's stdin pipe; 0, or the errno that stopped it (EPIPE once the child has
  // stopped reading: SIGPIPE is held off meanwhile, so that a child's death never kills this process).
  int write_stdin(const void* data, std::size_t size);
  int stdin_fd() const { return stdin_fd_; }  // -1 without a pipe, or once closed
  void close_stdin();                         // the end of the child's input

  // Blocks until the child ends (retrying when a signal interrupts). std::system_error if it cannot be waited for.
  ChildExit wait();
  // The status if the child has ended, without blocking.
  std::optional<ChildExit> try_wait();
  // Sends `signal` unless the child has been reaped (its pid may then belong to another process).
  void send_signal(int signal);
  // SIGKILL and reap: for a child whose work is discarded.
  void kill_and_wait() noexcept;

 private:
  friend ChildProcess spawn(const std::filesystem::path&, const std::vector<std::string>&, const SpawnOptions&);
  ChildProcess(pid_t pid, int stdin_fd) : pid_(pid), stdin_fd_(stdin_fd) {}

  pid_t pid_ = -1;
  int stdin_fd_ = -1;
  std::optional<ChildExit> status_;
};

// Starts `program` (a path, relative to this process's working directory: find_on_path, process/program_path.h,
// looks a name up) with argv[0] = `program` and `args` after it, in this process's environment. SpawnError when it cannot be started; std::invalid_argument
// for same_as_stdout as stdout.
ChildProcess spawn(const std::filesystem::path& program, const std::vector<std::string>& args,
                   const SpawnOptions& options = {});

}  // namespace debrisbox
