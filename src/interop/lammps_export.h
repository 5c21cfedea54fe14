// `debrisbox export lammps SCENE -o DIR`: a scene as a LAMMPS (29 Sep 2021, Debian's `lammps`) data file and
// input deck that run the same model with `pair granular`, so that a scene too big for one machine runs under
// MPI, and so that an independent code checks debrisbox (tests/lammps). What LAMMPS cannot express is refused
// (SceneError naming the JSON path and the setting); what it can only approximate (a wall polyline as a row of
// fixed disks) is done only when stated, in the deck's comments and in `approximations`.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "model/particle_state.h"
#include "scene/scene.h"

namespace debrisbox {

struct LammpsDeck {
  std::filesystem::path input;              // DIR/in.debrisbox: run with `lmp -in in.debrisbox` from DIR
  std::filesystem::path data;               // DIR/data.debrisbox: the disks (read_data)
  std::vector<std::string> approximations;  // one sentence each; empty when the deck is the scene exactly
  double steps = 0;                         // time steps the deck runs (time.end / time.dt)
  std::vector<int> fixed_types;             // atom types of fixed and wall disks (particles.from_file's fixed_types)
};

struct LammpsExportOptions {
  double time_origin = 0.0;  // s, the scene's clock at `start` (a chained scene's start.clock): steps = (end - it) / dt
  // The domain the run uses (model/scene_domain.h, scene_domain: a chained scene's default is built from its root's
  // particles); absent: the scene's, or that default built from `start`.
  std::optional<Domain> domain;
};

// Writes the deck for `scene` started from `start` (initial_state(scene), or a settled state) into `dir`
// (created if absent; each file written atomically). Throws SceneError for a setting LAMMPS cannot express.
LammpsDeck export_lammps(const Scene& scene, const ParticleState& start, const std::filesystem::path& dir);
LammpsDeck export_lammps(const Scene& scene, const ParticleState& start, const std::filesystem::path& dir,
                         const LammpsExportOptions& options);

}  // namespace debrisbox
