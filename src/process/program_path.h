// Where the programs debrisbox starts are: found on PATH as a shell finds them (ffmpeg, gnuplot, lmp, mpirun),
// or this program's own file (the runs of a sweep).
#pragma once

#include <filesystem>
#include <optional>
#include <string>

namespace debrisbox {

// The first executable regular file named `program` in the directories of `path_list` (a PATH value: an empty
// entry is the current directory), made absolute so that it still names the program from another working
// directory. A `program` with a '/' is not looked up: it is itself, when executable.
std::optional<std::filesystem::path> find_on_path(const std::string& program, const std::string& path_list);

// The same on this process's PATH (none when PATH is unset).
std::optional<std::filesystem::path> find_on_path(const std::string& program);

// This program's own file (/proc/self/exe); std::runtime_error when it cannot be read.
std::filesystem::path own_executable();

}  // namespace debrisbox
