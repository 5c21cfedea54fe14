#include "process/child_process.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <system_error>
#include <utility>

namespace debrisbox {

namespace fs = std::filesystem;

namespace {

// Blocks SIGPIPE in this thread while writing to a child, so that a child which died makes write() fail with
// EPIPE (reported as an error) instead of killing the whole simulation; a SIGPIPE raised meanwhile is consumed
// before the mask is restored.
class SigpipeBlock {
 public:
  SigpipeBlock() {
    sigemptyset(&pipe_);
    sigaddset(&pipe_, SIGPIPE);
    sigset_t pending;
    sigpending(&pending);
    was_pending_ = sigismember(&pending, SIGPIPE) == 1;
    pthread_sigmask(SIG_BLOCK, &pipe_, &old_);
  }
  ~SigpipeBlock() {
    if (!was_pending_) {
      const timespec zero{0, 0};
      while (sigtimedwait(&pipe_, nullptr, &zero) == SIGPIPE) {
      }
    }
    pthread_sigmask(SIG_SETMASK, &old_, nullptr);
  }
  SigpipeBlock(const SigpipeBlock&) = delete;
  SigpipeBlock& operator=(const SigpipeBlock&) = delete;

 private:
  sigset_t pipe_, old_;
  bool was_pending_ = false;
};

// The set-up steps a child reports back when one fails.
enum class Step : int { stdin_stream, stdout_stream, stderr_stream, directory, execute };

// Everything the child needs, prepared before fork: between fork and exec only async-signal-safe calls run, so
// nothing may allocate there.
struct ChildPlan {
  const char* program;
  char* const* argv;
  InputSource::Kind input;
  const char* input_file;
  int input_pipe;  // the read end, for InputSource::pipe
  OutputSink::Kind output, error;
  const char* output_file;
  const char* error_file;
  const char* working_dir;  // nullptr: stay
  bool own_process_group;
  int parent_death_signal;
  pid_t parent;
  int report;  // the write end of the pipe a failed step is reported on
};

// A pipe whose ends are closed on exec, so that no other child (e.g. a second video encoder) inherits the write end
// of one's stdin, which would keep it from ever seeing the end of its input; and not 0, 1 or 2 (which the child is
// about to replace, should this process have been started with one of them closed). Its ends still open are
// closed on destruction.
struct Pipe {
  int read = -1, write = -1;

  Pipe() = default;
  explicit Pipe(const std::string& program) {
    int fds[2];
    if (::pipe2(fds, O_CLOEXEC) != 0) fail(program);
    read = above_std_streams(fds[0]);
    write = above_std_streams(fds[1]);
    if (read < 0 || write < 0) fail(program);
  }
  ~Pipe() {
    close_end(read);
    close_end(write);
  }
  Pipe(const Pipe&) = delete;
  Pipe& operator=(const Pipe&) = delete;

  static void close_end(int& fd) {
    if (fd >= 0) ::close(fd);
    fd = -1;
  }

 private:
  static int above_std_streams(int fd) {
    if (fd > 2) return fd;
    const int moved = ::fcntl(fd, F_DUPFD_CLOEXEC, 3);
    ::close(fd);
    return moved;
  }
  [[noreturn]] void fail(const std::string& program) {
    const int error = errno;
    close_end(read);
    close_end(write);
    throw SpawnError("cannot start " + program + ": pipe: " + std::strerror(error), error);
  }
};

// Makes `fd` the child's descriptor `target`, kept open across exec; false when fd is not open.
bool move_to(int fd, int target) {
  if (fd < 0) return false;
  if (fd == target) return ::fcntl(fd, F_SETFD, 0) == 0;
  return ::dup2(fd, target) >= 0;
}

bool redirect_input(const ChildPlan& p) {
  switch (p.input) {
    case InputSource::Kind::inherit: return true;
    case InputSource::Kind::null: return move_to(::open("/dev/null", O_RDONLY | O_CLOEXEC), STDIN_FILENO);
    case InputSource::Kind::pipe: return move_to(p.input_pipe, STDIN_FILENO);
    case InputSource::Kind::file: return move_to(::open(p.input_file, O_RDONLY | O_CLOEXEC), STDIN_FILENO);
  }
  return false;
}

bool redirect_output(OutputSink::Kind kind, const char* file, int target) {
  switch (kind) {
    case OutputSink::Kind::inherit: return true;
    case OutputSink::Kind::null: return move_to(::open("/dev/null", O_WRONLY | O_CLOEXEC), target);
    case OutputSink::Kind::file:
      return move_to(::open(file, O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644), target);
    case OutputSink::Kind::same_as_stdout: return ::dup2(STDOUT_FILENO, target) >= 0;
  }
  return false;
}

[[noreturn]] void report_failure(int report, Step step) {
  const int message[2] = {static_cast<int>(step), errno};
  [[maybe_unused]] const ssize_t n = ::write(report, message, sizeof message);
  ::_exit(127);
}

[[noreturn]] void become_child(const ChildPlan& p) {
  if (p.own_process_group) ::setpgid(0, 0);
  if (p.parent_death_signal != 0) {
    ::prctl(PR_SET_PDEATHSIG, p.parent_death_signal);
    if (::getppid() != p.parent) ::_exit(128 + p.parent_death_signal);  // the parent died before prctl
  }
  if (!redirect_input(p)) report_failure(p.report, Step::stdin_stream);
  if (!redirect_output(p.output, p.output_file, STDOUT_FILENO)) report_failure(p.report, Step::stdout_stream);
  if (!redirect_output(p.error, p.error_file, STDERR_FILENO)) report_failure(p.report, Step::stderr_stream);
  if (p.working_dir && ::chdir(p.working_dir) != 0) report_failure(p.report, Step::directory);
  ::execv(p.program, p.argv);
  report_failure(p.report, Step::execute);
}

std::string step_text(Step step, const SpawnOptions& o) {
  const auto stream = [](const char* name, const fs::path& file, bool to_file) {
    return std::string("cannot open its ") + name + " " + (to_file ? file.string() : "/dev/null") + ": ";
  };
  switch (step) {
    case Step::stdin_stream:
      return o.stdin_from.kind == InputSource::Kind::pipe
                 ? "cannot connect its stdin: "
                 : stream("stdin", o.stdin_from.file, o.stdin_from.kind == InputSource::Kind::file);
    case Step::stdout_stream: return stream("stdout", o.stdout_to.file, o.stdout_to.kind == OutputSink::Kind::file);
    case Step::stderr_stream: return stream("stderr", o.stderr_to.file, o.stderr_to.kind == OutputSink::Kind::file);
    case Step::directory: return "cannot enter " + o.working_dir.string() + ": ";
    case Step::execute: return {};
  }
  return {};
}

// waitpid, retried when a signal interrupts it.
pid_t wait_pid(pid_t pid, int& raw, int flags) {
  pid_t got = 0;
  while ((got = ::waitpid(pid, &raw, flags)) < 0 && errno == EINTR) {
  }
  return got;
}

// Reads what the child reports: nothing (the report pipe closes on exec) once the program runs, else the step
// that failed and why, which is thrown once the child is reaped.
void await_exec(pid_t pid, int report, const fs::path& program, const SpawnOptions& options) {
  int message[2] = {0, 0};
  ssize_t got = 0;
  while ((got = ::read(report, message, sizeof message)) < 0 && errno == EINTR) {
  }
  if (got != static_cast<ssize_t>(sizeof message)) return;
  int raw = 0;
  wait_pid(pid, raw, 0);
  throw SpawnError("cannot start " + program.string() + ": " + step_text(static_cast<Step>(message[0]), options) +
                       std::strerror(message[1]),
                   message[1]);
}

}  // namespace

ChildProcess::ChildProcess(ChildProcess&& other) noexcept
    : pid_(std::exchange(other.pid_, -1)), stdin_fd_(std::exchange(other.stdin_fd_, -1)), status_(other.status_) {}

ChildProcess& ChildProcess::operator=(ChildProcess&& other) noexcept {
  if (this != &other) {
    close_stdin();
    pid_ = std::exchange(other.pid_, -1);
    stdin_fd_ = std::exchange(other.stdin_fd_, -1);
    status_ = other.status_;
  }
  return *this;
}

ChildProcess::~ChildProcess() { close_stdin(); }

int ChildProcess::write_stdin(const void* data, std::size_t size) {
  if (stdin_fd_ < 0) return EBADF;
  SigpipeBlock block;
  const auto* p = static_cast<const unsigned char*>(data);
  while (size > 0) {
    const ssize_t n = ::write(stdin_fd_, p, size);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return n < 0 ? errno : EIO;
    p += n, size -= static_cast<std::size_t>(n);
  }
  return 0;
}

void ChildProcess::close_stdin() {
  if (stdin_fd_ >= 0) ::close(stdin_fd_);
  stdin_fd_ = -1;
}

ChildExit ChildProcess::wait() {
  if (status_) return *status_;
  if (pid_ <= 0) throw std::logic_error("waiting for a child process that was moved away");
  int raw = 0;
  if (wait_pid(pid_, raw, 0) < 0) {
    throw std::system_error(errno, std::generic_category(), "waiting for process " + std::to_string(pid_));
  }
  status_ = ChildExit::from_wait_status(raw);
  return *status_;
}

std::optional<ChildExit> ChildProcess::try_wait() {
  if (status_) return status_;
  if (pid_ <= 0) throw std::logic_error("waiting for a child process that was moved away");
  int raw = 0;
  const pid_t got = wait_pid(pid_, raw, WNOHANG);
  if (got < 0) throw std::system_error(errno, std::generic_category(), "waiting for process " + std::to_string(pid_));
  if (got == 0) return std::nullopt;
  status_ = ChildExit::from_wait_status(raw);
  return status_;
}

void ChildProcess::send_signal(int signal) {
  if (!status_ && pid_ > 0) ::kill(pid_, signal);
}

void ChildProcess::kill_and_wait() noexcept {
  if (status_ || pid_ <= 0) return;
  ::kill(pid_, SIGKILL);
  int raw = 0;
  // Reaped either way: should the wait fail, the pid must not be signalled again.
  status_ = wait_pid(pid_, raw, 0) == pid_ ? ChildExit::from_wait_status(raw) : ChildExit::killed_by(SIGKILL);
}

SpawnOptions background_job(const fs::path& output) {
  SpawnOptions o;
  o.stdin_from = InputSource::null();
  o.stdout_to = OutputSink::to_file(output);
  o.stderr_to = OutputSink::same_as_stdout();
  o.own_process_group = true;
  o.parent_death_signal = SIGTERM;
  return o;
}

ChildProcess spawn(const fs::path& program, const std::vector<std::string>& args, const SpawnOptions& options) {
  if (options.stdout_to.kind == OutputSink::Kind::same_as_stdout) {
    throw std::invalid_argument("spawn " + program.string() + ": same_as_stdout is for stderr only");
  }
  std::vector<std::string> words{program.string()};
  words.insert(words.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);
  // Absolute, so that a working_dir does not change which program runs.
  const std::string executable = fs::absolute(program).string();
  const std::string input_file = options.stdin_from.file.string(), output_file = options.stdout_to.file.string(),
                    error_file = options.stderr_to.file.string(), working_dir = options.working_dir.string();
  Pipe input = options.stdin_from.kind == InputSource::Kind::pipe ? Pipe(words[0]) : Pipe();
  Pipe report(words[0]);
  const ChildPlan plan{executable.c_str(), argv.data(), options.stdin_from.kind, input_file.c_str(), input.read,
                       options.stdout_to.kind, options.stderr_to.kind, output_file.c_str(), error_file.c_str(),
                       working_dir.empty() ? nullptr : working_dir.c_str(), options.own_process_group,
                       options.parent_death_signal, ::getpid(), report.write};
  const pid_t pid = ::fork();
  if (pid == 0) become_child(plan);
  if (pid < 0) {
    const int error = errno;
    throw SpawnError("cannot start " + words[0] + ": fork: " + std::strerror(error), error);
  }
  if (options.own_process_group) ::setpgid(pid, pid);  // also here: the group exists whichever runs first
  Pipe::close_end(input.read);
  Pipe::close_end(report.write);
  ChildProcess child(pid, std::exchange(input.write, -1));
  await_exec(pid, report.read, program, options);
  return child;
}

}  // namespace debrisbox
