// Other processes of this same program (the runs of a sweep): started with fork and exec, what they print
// going to a file, each in its own process group (a Ctrl-C at the terminal reaches the sweep alone, which
// passes it on to each run once: a second SIGINT would end a run without its checkpoint), and sent SIGTERM
// by the kernel should the sweep die first (Linux's parent-death signal), so that none is left running
// unattended.
#pragma once

#include <sys/types.h>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace debrisbox {

// This program's own file (/proc/self/exe); std::runtime_error when it cannot be read.
std::filesystem::path own_executable();

// Starts `exe` with `args` (argv[1...]), its stdout and stderr into `output` (created or truncated), stdin
// from /dev/null; returns its pid. std::runtime_error when it cannot be started. A program that cannot be
// executed ends its process with status 127 after writing why into `output`.
pid_t start_child(const std::filesystem::path& exe, const std::vector<std::string>& args,
                  const std::filesystem::path& output);

struct ChildExit {
  pid_t pid = 0;
  int status = 0;  // its exit status, or 128 + the signal that ended it
};

// A child of this process that has ended, when one has (it does not wait).
std::optional<ChildExit> ended_child();

}  // namespace debrisbox
