// `debrisbox export lammps SCENE [--set ...] -o DIR`: the scene as a LAMMPS data file and input deck
// (interop/lammps_export.h), from the state the scene starts from (a chained scene's prerequisite state, from the
// cache or run into it). Prints the files, every approximation, and how to run the deck; exit 2 with the
// refusal's message for a scene LAMMPS cannot express.
#pragma once

#include <string>
#include <vector>

#include "scene/scene_json.h"

namespace debrisbox {

struct ExportLammpsOptions {
  std::string scene;
  std::vector<Override> overrides;
  std::string output;     // empty: out/<scene name>/lammps
  std::string cache_dir;  // empty: out/.cache
};

int export_lammps_command(const ExportLammpsOptions& options);

}  // namespace debrisbox
