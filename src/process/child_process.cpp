#include "process/child_process.h"

#include <fcntl.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstring>
#include <stdexcept>

namespace debrisbox {

namespace fs = std::filesystem;

namespace {

// Between fork and exec: only async-signal-safe calls.
[[noreturn]] void become_child(const char* exe, char* const* argv, const char* output, pid_t parent) {
  ::setpgid(0, 0);
  ::prctl(PR_SET_PDEATHSIG, SIGTERM);
  if (::getppid() != parent) ::_exit(128 + SIGTERM);  // the parent died before the line above
  const int out = ::open(output, O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  const int in = ::open("/dev/null", O_RDONLY | O_CLOEXEC);
  if (out < 0 || in < 0) ::_exit(127);
  ::dup2(in, 0);
  ::dup2(out, 1);
  ::dup2(out, 2);
  ::execv(exe, argv);
  const char* why = "error: cannot execute the program: ";
  [[maybe_unused]] ssize_t n = ::write(2, why, std::strlen(why));
  const char* reason = std::strerror(errno);
  n = ::write(2, reason, std::strlen(reason));
  n = ::write(2, "\n", 1);
  ::_exit(127);
}

}  // namespace

fs::path own_executable() {
  std::error_code ec;
  fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec) throw std::runtime_error("cannot find this program's own file (/proc/self/exe): " + ec.message());
  return exe;
}

pid_t start_child(const fs::path& exe, const std::vector<std::string>& args, const fs::path& output) {
  std::vector<std::string> words{exe.string()};
  words.insert(words.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);
  const std::string exe_text = exe.string(), output_text = output.string();
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error(std::string("cannot start a run (fork): ") + std::strerror(errno));
  if (pid == 0) become_child(exe_text.c_str(), argv.data(), output_text.c_str(), parent);
  ::setpgid(pid, pid);  // also here, so that the group exists whichever of the two runs first
  return pid;
}

std::optional<ChildExit> ended_child() {
  int raw = 0;
  const pid_t pid = ::waitpid(-1, &raw, WNOHANG);
  if (pid <= 0) return std::nullopt;
  return ChildExit{pid, WIFEXITED(raw) ? WEXITSTATUS(raw) : 128 + (WIFSIGNALED(raw) ? WTERMSIG(raw) : 0)};
}

}  // namespace debrisbox
