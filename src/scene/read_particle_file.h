// Scene `particles.from_file`: the disks of a state file, a debrisbox state CSV (io/states/state_csv.h, what
// `debrisbox export csv` writes) or one snapshot of a LAMMPS dump (io/states/lammps_dump.h), appended to the listed
// disks so that everything the list obeys (the overlaps policy, the particle limit, the ids) holds for them
// too. docs/scene-format.md, "particles.from_file".
#pragma once

#include <vector>

#include "scene/json_reader.h"
#include "scene/scene.h"

namespace debrisbox {

// The keys of particles.from_file.
inline const JsonReader::Keys kParticleFileKeys = {"file", "format", "fixed_types", "offset"};

// Reads the from_file object `f` (already checked with expect_object(kParticleFileKeys)) of the scene file
// f.file(), appends the file's disks, ordered by id and moved by `offset`, to `list`, and returns where they
// are. SceneError at the JSON path for a bad field or a file that does not exist or cannot be read; at the
// file's line and column for its content, the scene's limits (docs/scene-format.md, "Input limits")
// included.
ParticleFile read_particle_file(const JsonReader& f, std::vector<ParticleSpec>& list);

}  // namespace debrisbox
