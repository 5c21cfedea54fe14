#include "io/partial_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <string>

namespace debrisbox {
namespace fs = std::filesystem;

namespace {

[[noreturn]] void fail(const fs::path& final_path, const fs::path& partial, const std::string& what, int error) {
  throw std::runtime_error("cannot " + what + " " + final_path.string() + " (partial file " +
                           partial.filename().string() + "): " + std::strerror(error));
}

int open_for_writing(const fs::path& final_path, const fs::path& partial, int flags) {
  const int fd = ::open(partial.c_str(), O_WRONLY | O_CLOEXEC | flags, 0644);
  if (fd < 0) fail(final_path, partial, "create", errno);
  return fd;
}

void write_all(int fd, std::string_view bytes, const fs::path& final_path, const fs::path& partial) {
  while (!bytes.empty()) {
    const ssize_t n = ::write(fd, bytes.data(), bytes.size());
    if (n < 0) {
      if (errno == EINTR) continue;
      fail(final_path, partial, "write", errno);
    }
    bytes.remove_prefix(static_cast<std::size_t>(n));
  }
}

// Reads the first `length` bytes of `source` in pieces, handing each to `take`; false when the file is
// shorter or unreadable.
template <class Take>
bool read_prefix(const fs::path& source, std::uint64_t length, Take take) {
  const int fd = ::open(source.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return false;
  std::string buffer(1 << 20, '\0');
  std::uint64_t left = length;
  while (left > 0) {
    const ssize_t n = ::read(fd, buffer.data(), static_cast<std::size_t>(std::min<std::uint64_t>(left, buffer.size())));
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      ::close(fd);
      return false;
    }
    take(std::string_view(buffer.data(), static_cast<std::size_t>(n)));
    left -= static_cast<std::uint64_t>(n);
  }
  ::close(fd);
  return true;
}

// What a source holds against the point, for the error message; empty when it matches.
std::string mismatch(const fs::path& source, const ResumePoint& point) {
  std::error_code ec;
  const auto size = fs::file_size(source, ec);
  if (ec) return source.string() + ": missing";
  if (size < point.length) {
    return source.string() + ": " + std::to_string(size) + " bytes, fewer than the " + std::to_string(point.length) +
           " the checkpoint continues from";
  }
  std::uint64_t hash = kFnv1a64OffsetBasis;
  if (!read_prefix(source, point.length, [&](std::string_view piece) { hash = fnv1a64(piece, hash); })) {
    return source.string() + ": unreadable";
  }
  if (hash != point.hash) {
    return source.string() + ": its first " + std::to_string(point.length) +
           " bytes are not the ones the checkpoint saw (written by another run)";
  }
  return {};
}

}  // namespace

fs::path PartialFile::partial_path(const fs::path& final_path) {
  return final_path.parent_path() / ("." + final_path.filename().string() + ".partial");
}

PartialFile::PartialFile(fs::path final_path) : final_(std::move(final_path)), partial_(partial_path(final_)) {
  std::error_code ec;
  if (!final_.parent_path().empty()) fs::create_directories(final_.parent_path(), ec);
  fd_ = open_for_writing(final_, partial_, O_CREAT | O_TRUNC);
}

PartialFile::PartialFile(fs::path final_path, const ResumePoint& point, const std::vector<fs::path>& sources)
    : final_(std::move(final_path)), partial_(partial_path(final_)), point_(point) {
  std::error_code ec;
  if (!final_.parent_path().empty()) fs::create_directories(final_.parent_path(), ec);
  if (point.length == 0) {  // nothing to keep
    fd_ = open_for_writing(final_, partial_, O_CREAT | O_TRUNC);
    return;
  }
  std::string tried;
  for (const fs::path& source : sources) {
    const std::string why = mismatch(source, point);
    if (!why.empty()) {
      tried += "\n  " + why;
      continue;
    }
    if (fs::equivalent(source, partial_, ec)) {
      fd_ = open_for_writing(final_, partial_, 0);
      if (::ftruncate(fd_, static_cast<off_t>(point.length)) != 0 || ::lseek(fd_, 0, SEEK_END) < 0) {
        fail(final_, partial_, "cut", errno);
      }
    } else {
      fd_ = open_for_writing(final_, partial_, O_CREAT | O_TRUNC);
      const bool copied =
          read_prefix(source, point.length, [&](std::string_view piece) { write_all(fd_, piece, final_, partial_); });
      if (!copied) throw std::runtime_error("cannot copy the beginning of " + source.string());
    }
    return;
  }
  throw std::runtime_error("cannot continue " + final_.string() + " from " + std::to_string(point.length) +
                           " bytes: no file holds them" + tried);
}

PartialFile::~PartialFile() {
  if (fd_ >= 0) ::close(fd_);
}

void PartialFile::write(std::string_view bytes) {
  if (fd_ < 0) fail(final_, partial_, "write (already committed)", EBADF);
  write_all(fd_, bytes, final_, partial_);
  point_.length += bytes.size();
  point_.hash = fnv1a64(bytes, point_.hash);
}

void PartialFile::sync() {
  if (fd_ >= 0 && ::fsync(fd_) != 0) fail(final_, partial_, "fsync", errno);
}

void PartialFile::commit() {
  if (fd_ < 0) fail(final_, partial_, "commit (already committed)", EBADF);
  sync();
  const int fd = fd_;
  fd_ = -1;
  if (::close(fd) != 0) fail(final_, partial_, "close", errno);
  if (::rename(partial_.c_str(), final_.c_str()) != 0) fail(final_, partial_, "replace", errno);
}

}  // namespace debrisbox
