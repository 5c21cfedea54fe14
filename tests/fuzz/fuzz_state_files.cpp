// libFuzzer harness: the two state-file readers of a scene's `particles.from_file`, parse_state_csv
// (io/states/state_csv.h) and parse_lammps_dump (io/states/lammps_dump.h). The first byte chooses the reader (even: CSV,
// odd: LAMMPS dump, with atom types 1 and 3 fixed); the rest is the file's text.
//
// Expected failure: SceneError (a std::runtime_error naming the file, the line and the column). Anything else
// escaping, a crash, a hang or a sanitizer report is a bug.
//
// What an accepted file must give: at least one disk, ids strictly increasing (sorted, none repeated), every
// number finite, every radius > 0, and a line number within the file.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <vector>

#include "io/states/lammps_dump.h"
#include "io/states/state_csv.h"

namespace {

[[noreturn]] void fail(const char* what, std::size_t k) {
  std::fprintf(stderr, "fuzz_state_files: disk %zu: %s\n", k, what);
  std::abort();
}

void check_disks(const std::vector<debrisbox::StateDisk>& disks, const std::string& text) {
  if (disks.empty()) fail("an accepted file without a disk", 0);
  const auto lines = static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n')) + 1;
  for (std::size_t k = 0; k < disks.size(); ++k) {
    const debrisbox::StateDisk& d = disks[k];
    if (k > 0 && !(disks[k - 1].id < d.id)) fail("ids not strictly increasing", k);
    for (const double v : {d.x, d.y, d.radius, d.vx, d.vy, d.omega}) {
      if (!std::isfinite(v)) fail("a number that is not finite", k);
    }
    if (!(d.radius > 0.0)) fail("a radius <= 0", k);
    if (d.line < 1 || d.line > lines) fail("a line number outside the file", k);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const bool csv = (data[0] & 1u) == 0;
  const std::string text(reinterpret_cast<const char*>(data) + 1, size - 1);
  std::vector<debrisbox::StateDisk> disks;
  try {
    disks = csv ? debrisbox::parse_state_csv(text, "fuzz.csv") : debrisbox::parse_lammps_dump(text, "fuzz.dump", {1, 3});
  } catch (const std::runtime_error&) {
    return 0;
  }
  check_disks(disks, text);
  return 0;
}
