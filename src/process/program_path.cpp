#include "process/program_path.h"

#include <unistd.h>

#include <cstdlib>
#include <stdexcept>
#include <string_view>
#include <system_error>

namespace debrisbox {

namespace fs = std::filesystem;

namespace {

std::optional<fs::path> executable(const fs::path& candidate) {
  std::error_code ec;
  if (!fs::is_regular_file(candidate, ec) || ::access(candidate.c_str(), X_OK) != 0) return std::nullopt;
  return fs::absolute(candidate, ec).lexically_normal();
}

}  // namespace

std::optional<fs::path> find_on_path(const std::string& program, const std::string& path_list) {
  if (program.empty()) return std::nullopt;
  if (program.find('/') != std::string::npos) return executable(program);
  std::string_view rest(path_list);
  while (true) {
    const std::size_t colon = rest.find(':');
    const std::string_view dir = rest.substr(0, colon);
    if (auto found = executable(fs::path(dir.empty() ? "." : std::string(dir)) / program)) return found;
    if (colon == std::string_view::npos) return std::nullopt;
    rest.remove_prefix(colon + 1);
  }
}

std::optional<fs::path> find_on_path(const std::string& program) {
  const char* path = std::getenv("PATH");
  if (!path) return std::nullopt;
  return find_on_path(program, path);
}

fs::path own_executable() {
  std::error_code ec;
  fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec) throw std::runtime_error("cannot find this program's own file (/proc/self/exe): " + ec.message());
  return exe;
}

}  // namespace debrisbox
