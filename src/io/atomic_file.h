// Whole-file reads and crash-safe whole-file writes (POSIX).
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

namespace debrisbox {

// Replaces `path` with `contents` so that a reader (or a crash) sees either the old file or the
// complete new one, never a partial write: the data goes to `.<filename>.tmp.<pid>` in the same
// directory, is fsynced, then renamed over the target. Missing parent directories are created.
// On failure the temp file is removed, the old file is left as it was, and std::runtime_error is
// thrown naming the path and the system error.
void write_file_atomically(const std::filesystem::path& path, std::string_view contents);

// A file written piece by piece with the same guarantee: the pieces go to the temporary file, and only
// commit() (fsync, rename) makes them appear at `path`; destroyed without commit(), it leaves no file and
// the old one untouched. commit(false) renames without the fsyncs, for many small files made durable
// together afterwards by flush_file_system (a run's frames). Errors throw std::runtime_error naming the
// file and the system error.
class AtomicFileWriter {
 public:
  explicit AtomicFileWriter(std::filesystem::path path);
  ~AtomicFileWriter();
  AtomicFileWriter(const AtomicFileWriter&) = delete;
  AtomicFileWriter& operator=(const AtomicFileWriter&) = delete;

  void write(std::string_view bytes);
  void commit(bool durable = true);
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_, temp_;
  int fd_ = -1;
};

// Flushes everything written to the file system that holds `dir` (syncfs): the deferred fsyncs of
// AtomicFileWriter::commit(false). Throws std::runtime_error naming the folder.
void flush_file_system(const std::filesystem::path& dir);

// The whole file as bytes. Throws std::runtime_error naming the path when it cannot be read.
std::string read_file(const std::filesystem::path& path);

}  // namespace debrisbox
