#include "io/atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <system_error>

namespace debrisbox {
namespace fs = std::filesystem;

namespace {

[[noreturn]] void fail(const fs::path& path, const std::string& what, int error) {
  throw std::runtime_error("cannot " + what + " " + path.string() + ": " + std::strerror(error));
}

// The same for a failure on the temporary file: the message names the file the user asked for.
[[noreturn]] void fail_temp(const fs::path& path, const fs::path& temp, const std::string& what, int error) {
  throw std::runtime_error("cannot " + what + " " + path.string() + " (temporary file " + temp.filename().string() +
                           "): " + std::strerror(error));
}

// Closes the descriptor on every exit path; close errors matter only on the success path,
// where the caller checks them through release().
class FileDescriptor {
 public:
  explicit FileDescriptor(int fd) : fd_(fd) {}
  FileDescriptor(const FileDescriptor&) = delete;
  FileDescriptor& operator=(const FileDescriptor&) = delete;
  ~FileDescriptor() {
    if (fd_ >= 0) ::close(fd_);
  }
  int get() const { return fd_; }
  int release() {
    int fd = fd_;
    fd_ = -1;
    return fd;
  }

 private:
  int fd_;
};

// Removes the temp file unless the rename has consumed it.
class TempFileGuard {
 public:
  explicit TempFileGuard(fs::path path) : path_(std::move(path)) {}
  TempFileGuard(const TempFileGuard&) = delete;
  TempFileGuard& operator=(const TempFileGuard&) = delete;
  ~TempFileGuard() {
    if (armed_) ::unlink(path_.c_str());
  }
  void disarm() { armed_ = false; }

 private:
  fs::path path_;
  bool armed_ = true;
};

void write_all(int fd, std::string_view contents, const fs::path& path, const fs::path& temp) {
  const char* data = contents.data();
  std::size_t left = contents.size();
  while (left > 0) {
    ssize_t written = ::write(fd, data, left);
    if (written < 0) {
      if (errno == EINTR) continue;
      fail_temp(path, temp, "write", errno);
    }
    data += written;
    left -= static_cast<std::size_t>(written);
  }
}

void create_parent_directories(const fs::path& directory) {
  if (directory.empty()) return;
  std::error_code error;
  fs::create_directories(directory, error);
  if (error) fail(directory, "create directory", error.value());
}

// Makes the rename itself durable. Best effort: some file systems refuse fsync on directories,
// and by now the new contents are complete either way.
void sync_directory(const fs::path& directory) {
  int fd = ::open(directory.empty() ? "." : directory.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;
  ::fsync(fd);
  ::close(fd);
}

}  // namespace

AtomicFileWriter::AtomicFileWriter(fs::path path) : path_(std::move(path)) {
  if (!path_.has_filename()) fail(path_, "write", EISDIR);
  create_parent_directories(path_.parent_path());
  temp_ = path_.parent_path() / ("." + path_.filename().string() + ".tmp." + std::to_string(::getpid()));
  fd_ = ::open(temp_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd_ < 0) fail_temp(path_, temp_, "create", errno);
}

AtomicFileWriter::~AtomicFileWriter() {
  if (fd_ >= 0) {
    ::close(fd_);
    ::unlink(temp_.c_str());
  }
}

void AtomicFileWriter::write(std::string_view bytes) {
  if (fd_ < 0) fail(path_, "write (already committed)", EBADF);
  write_all(fd_, bytes, path_, temp_);
}

void AtomicFileWriter::commit(bool durable) {
  if (fd_ < 0) fail(path_, "commit (already committed)", EBADF);
  FileDescriptor fd(fd_);
  fd_ = -1;
  TempFileGuard guard(temp_);
  if (durable && ::fsync(fd.get()) != 0) fail_temp(path_, temp_, "fsync", errno);
  if (::close(fd.release()) != 0) fail_temp(path_, temp_, "close", errno);
  if (::rename(temp_.c_str(), path_.c_str()) != 0) fail(path_, "replace", errno);
  guard.disarm();
  if (durable) sync_directory(path_.parent_path());
}

void flush_file_system(const fs::path& dir) {
  FileDescriptor fd(::open(dir.empty() ? "." : dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC));
  if (fd.get() < 0) fail(dir, "open", errno);
  if (::syncfs(fd.get()) != 0) fail(dir, "flush", errno);
}

void write_file_atomically(const fs::path& path, std::string_view contents) {
  AtomicFileWriter file(path);
  file.write(contents);
  file.commit();
}

std::string read_file(const fs::path& path) {
  FileDescriptor fd(::open(path.c_str(), O_RDONLY | O_CLOEXEC));
  if (fd.get() < 0) fail(path, "read", errno);
  std::string contents;
  char buffer[1 << 16];
  for (;;) {
    ssize_t got = ::read(fd.get(), buffer, sizeof buffer);
    if (got < 0) {
      if (errno == EINTR) continue;
      fail(path, "read", errno);
    }
    if (got == 0) return contents;
    contents.append(buffer, static_cast<std::size_t>(got));
  }
}

}  // namespace debrisbox
