// libFuzzer harness: the snapshots.bin reader (SnapshotArchiveReader, io/states/snapshot_archive.h).
//
// The reader maps a file, so each input is written to one file in /dev/shm (memory, no disk; the system's
// temporary directory if there is no /dev/shm), one per process (its pid in the name, so that -jobs/-fork
// workers do not share it), reused for every input and removed at exit. The reader is constructed from the
// path, then next() is called until it returns nothing.
//
// Expected failure: std::runtime_error. Anything else escaping, a crash, a hang or a sanitizer report is a bug.
#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <string>

#include "io/states/snapshot_archive.h"

namespace {

std::filesystem::path g_path;
int g_fd = -1;

[[noreturn]] void die(const char* what) {
  std::fprintf(stderr, "fuzz_snapshots: %s %s: %s\n", what, g_path.c_str(), std::strerror(errno));
  std::abort();
}

void remove_file() {
  if (g_fd >= 0) ::close(g_fd);
  if (!g_path.empty()) ::unlink(g_path.c_str());
}

void write_input(const std::uint8_t* data, std::size_t size) {
  if (::ftruncate(g_fd, 0) != 0) die("cannot truncate");
  std::size_t done = 0;
  while (done < size) {
    const ssize_t n = ::pwrite(g_fd, data + done, size - done, static_cast<off_t>(done));
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) die("cannot write");
    done += static_cast<std::size_t>(n);
  }
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  std::error_code ec;
  const std::filesystem::path dir =
      std::filesystem::is_directory("/dev/shm", ec) ? std::filesystem::path("/dev/shm") : std::filesystem::temp_directory_path();
  g_path = dir / ("debrisbox-fuzz-snapshots-" + std::to_string(::getpid()) + ".bin");
  g_fd = ::open(g_path.c_str(), O_RDWR | O_CREAT | O_TRUNC | O_CLOEXEC, 0600);
  if (g_fd < 0) die("cannot create");
  std::atexit(remove_file);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  write_input(data, size);
  try {
    debrisbox::SnapshotArchiveReader reader(g_path);
    while (reader.next()) {
    }
  } catch (const std::runtime_error&) {
    return 0;
  }
  return 0;
}
