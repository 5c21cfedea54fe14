// The input deck of an exported scene (DIR/in.debrisbox): everything but the disks, which are in the data
// file. What each command stands for is in docs/lammps.md; the deck's header comment repeats the scene's
// approximations and the law's known differences, so that a deck read alone says what it is not.
#pragma once

#include <string>
#include <vector>

#include "common/vec2.h"
#include "interop/lammps_data.h"
#include "interop/lammps_walls.h"

namespace debrisbox {

struct LammpsPlaneFix {
  LammpsPlane plane;
  std::string group;       // the mobile disks it acts on (one per material when the laws differ)
  std::string law_words;   // lammps_law_words of the wall's law with those disks
};

struct LammpsDeckSpec {
  std::string title;                       // first comment line (program, scene, hash)
  std::vector<std::string> comments;       // further header comment lines
  std::string data_file = "data.debrisbox";
  double density = 0.0;                    // kg/m^3
  double dt = 0.0;                         // s
  long long steps = 0;                     // run length
  long long output_steps = 1;              // steps between series rows
  double time_origin = 0.0;                // s, the scene's clock at the start
  double skin = 0.0;                       // m, neighbour skin
  Vec2d gravity;                           // m/s^2
  LammpsTypes types;
  std::vector<std::string> pair_coeffs;    // "I J hooke ..." lines, I <= J
  std::vector<int> frozen_types;           // fixed disks and wall disks
  std::vector<std::pair<std::string, std::vector<int>>> material_groups;  // name, its mobile types
  std::vector<LammpsPlaneFix> planes;
};

std::string lammps_input_text(const LammpsDeckSpec& spec);

}  // namespace debrisbox
