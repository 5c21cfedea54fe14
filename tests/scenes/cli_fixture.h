// Runs the debrisbox program as a user would, in a scratch folder, and captures what it says.
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace debrisbox::testing {

namespace fs = std::filesystem;

struct CliResult {
  int status = -1;
  std::string out, err;
};

inline std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

inline void spit(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p, std::ios::binary) << text;
}

// A fresh folder per test, removed at the end.
class ScratchDir {
 public:
  explicit ScratchDir(const std::string& name)
      : path_(fs::temp_directory_path() / ("debrisbox-test-" + std::to_string(getpid()) + "-" + name)) {
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~ScratchDir() { fs::remove_all(path_); }
  const fs::path& path() const { return path_; }
  fs::path operator/(const std::string& p) const { return path_ / p; }

 private:
  fs::path path_;
};

// Runs `debrisbox ARGS` with the scratch folder as working directory.
inline CliResult run_cli(const ScratchDir& dir, const std::string& args) {
  const fs::path out = dir / ".stdout", err = dir / ".stderr";
  const std::string cmd = "cd '" + dir.path().string() + "' && '" + std::string(DEBRISBOX_EXE) + "' " + args +
                          " > '" + out.string() + "' 2> '" + err.string() + "' < /dev/null";
  const int raw = std::system(cmd.c_str());
  CliResult r;
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  r.out = slurp(out);
  r.err = slurp(err);
  return r;
}

// Starts `debrisbox ARGS` in the background (output to .stdout/.stderr of the folder); returns its pid, which
// is debrisbox's own (the shell execs it), so that a test can signal it.
inline pid_t spawn_cli(const ScratchDir& dir, const std::string& args) {
  const std::string cmd = "cd '" + dir.path().string() + "' && exec '" + std::string(DEBRISBOX_EXE) + "' " + args +
                          " > .stdout 2> .stderr < /dev/null";
  const pid_t pid = fork();
  if (pid == 0) {
    execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  return pid;
}

// Waits for a spawned run; its exit status, or 128 + the signal that ended it.
inline int wait_cli(pid_t pid) {
  int raw = 0;
  if (waitpid(pid, &raw, 0) != pid) return -1;
  return WIFEXITED(raw) ? WEXITSTATUS(raw) : 128 + WTERMSIG(raw);
}

inline std::string source_path(const std::string& relative) {
  return std::string(DEBRISBOX_SOURCE_DIR) + "/" + relative;
}

}  // namespace debrisbox::testing
