#include "app/run/output_folder.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <iostream>
#include <string>

#include "app/run/checkpoint_policy.h"
#include "common/scene_error.h"
#include "io/partial_file.h"

namespace debrisbox {

namespace fs = std::filesystem;

namespace {

// The pid the holder wrote into the lock (its digits, without the line break), or "unknown".
std::string read_pid(int fd) {
  char buf[32] = {};
  const ssize_t n = ::pread(fd, buf, sizeof buf - 1, 0);
  const std::string text = n > 0 ? std::string(buf, static_cast<std::size_t>(n)) : std::string();
  const std::string digits = text.substr(0, text.find_first_not_of("0123456789"));
  return digits.empty() ? std::string("unknown") : digits;
}

// `.NAME.tmp.PID` or `.NAME.log.tmp.PID` of a process that no longer runs.
bool stale_temporary(const std::string& name) {
  const auto at = name.rfind(".tmp.");
  if (name.empty() || name[0] != '.' || at == std::string::npos) return false;
  const std::string pid = name.substr(at + 5);
  if (pid.empty() || pid.find_first_not_of("0123456789") != std::string::npos) return false;
  const long id = std::stol(pid);
  return id != ::getpid() && ::kill(static_cast<pid_t>(id), 0) != 0 && errno == ESRCH;
}

}  // namespace

OutputFolder::OutputFolder(fs::path dir, bool wait, bool quiet) : dir_(std::move(dir)) {
  std::error_code ec;
  fs::create_directories(dir_, ec);
  if (ec) throw std::runtime_error("cannot create the output folder " + dir_.string() + ": " + ec.message());
  const fs::path lock = dir_ / ".debrisbox.lock";
  lock_fd_ = ::open(lock.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (lock_fd_ < 0) throw std::runtime_error("cannot create " + lock.string() + ": " + std::strerror(errno));
  if (::flock(lock_fd_, LOCK_EX | LOCK_NB) != 0) {
    const std::string holder = read_pid(lock_fd_);
    if (!wait) {
      ::close(lock_fd_);
      throw SceneError(dir_.string(), "-o", "an output folder no other run is writing into",
                       "one in use by debrisbox process " + holder + " (wait for it, or choose another folder with -o)");
    }
    if (!quiet) std::cerr << "waiting for debrisbox process " << holder << ", which is writing " << dir_.string() << "\n";
    while (::flock(lock_fd_, LOCK_EX) != 0 && errno == EINTR) {
    }
  }
  const std::string pid = std::to_string(::getpid()) + "\n";
  if (::ftruncate(lock_fd_, 0) != 0 || ::pwrite(lock_fd_, pid.data(), pid.size(), 0) < 0) {
    // The pid is only for the message another run prints: not worth failing over.
  }
}

OutputFolder::~OutputFolder() {
  if (lock_fd_ >= 0) ::close(lock_fd_);  // releases the lock
}

std::vector<std::string> OutputFolder::clear_leftovers(bool fresh_start) {
  std::vector<std::string> removed;
  std::error_code ec;
  const auto remove = [&](const fs::path& p) {
    if (fs::remove(p, ec)) removed.push_back(fs::relative(p, dir_, ec).string());
  };
  for (const fs::path& sub :
       {dir_, dir_ / "checkpoints", dir_ / "frames", dir_ / "fields", dir_ / "plots", dir_ / "vtk"}) {
    if (!fs::is_directory(sub, ec)) continue;
    for (const auto& e : fs::directory_iterator(sub, ec)) {
      if (stale_temporary(e.path().filename().string())) remove(e.path());
    }
  }
  if (fresh_start) {
    remove(PartialFile::partial_path(dir_ / "snapshots.bin"));
    remove(CheckpointPolicy::rolling_file(dir_ / "checkpoints"));
    remove(dir_ / "summary.json");
  }
  return removed;
}

}  // namespace debrisbox
