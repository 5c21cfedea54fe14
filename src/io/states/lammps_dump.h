// One snapshot of a LAMMPS `dump custom` (or `write_dump ... custom`) text file, read as the disks of a scene's
// `particles.from_file` ("format": "lammps_dump"; docs/scene-format.md). The file is, as LAMMPS writes it:
//
//   ITEM: TIMESTEP
//   12000
//   ITEM: NUMBER OF ATOMS
//   2
//   ITEM: BOX BOUNDS pp pp pp
//   0 10
//   0 5
//   -0.5 0.5
//   ITEM: ATOMS id type x y z radius vx vy vz omegax omegay omegaz
//   1 1 0.5 0.5 0 0.5 0 0 0 0 0 0
//   2 2 1.5 0.5 0 0.5 0 0 0 0 0 0
//
// Other ITEM: sections before ATOMS (UNITS, TIME, a triclinic BOX BOUNDS xy xz yz) are skipped with their
// value lines. Of the ATOMS columns, id, type, x, y and radius are required; vx, vy and omegaz are read when
// present (0 when not); every other column is ignored. The values must be SI (LAMMPS `units si`): nothing in
// the file says which units it is in.
#pragma once

#include <cstdint>
#include <set>
#include <string>
#include <vector>

#include "io/states/state_disk.h"

namespace debrisbox {

// The atoms of the one snapshot in `text` (the contents of `file`, which names it in errors), sorted by id;
// an atom whose type is in `fixed_types` is fixed. SceneError naming the line (and the column) for a missing
// or malformed ITEM: section, missing required columns (all named), a row with another number of values than
// the ATOMS header, a value that is not a number, an id or type that is not an integer >= 1, a repeated id,
// a radius <= 0, fewer rows than NUMBER OF ATOMS, and a second snapshot.
std::vector<StateDisk> parse_lammps_dump(const std::string& text, const std::string& file,
                                         const std::set<std::int64_t>& fixed_types);

}  // namespace debrisbox
