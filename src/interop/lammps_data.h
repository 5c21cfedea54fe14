// The disks of an exported scene as a LAMMPS data file (`read_data`, atom_style sphere, 2-D): the scene's
// disks with ids 1.. in debrisbox's order (removed disks left out), then the fixed disks that stand for walls.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "common/vec2.h"
#include "scene/scene.h"

namespace debrisbox {

// LAMMPS atom types of an export with `rows` material rows (1 + contact.materials): mobile disks of row m are
// type 1 + m, fixed disks 1 + rows + m, wall disks of wall material w 1 + 2 rows + w. Fixed and mobile disks
// of one material have one law; the types tell the deck's groups (frozen, mobile) apart without id lists.
struct LammpsTypes {
  std::size_t rows = 1;
  int mobile(MaterialRow m) const { return static_cast<int>(1 + m); }
  int fixed(MaterialRow m) const { return static_cast<int>(1 + rows + m); }
  int wall(MaterialRow w) const { return static_cast<int>(1 + 2 * rows + w); }
  int count() const { return static_cast<int>(3 * rows); }
  // The material row of type t, and whether it is a wall's.
  MaterialRow row(int t) const { return static_cast<MaterialRow>(static_cast<std::size_t>(t - 1) % rows); }
  bool is_wall(int t) const { return static_cast<std::size_t>(t - 1) >= 2 * rows; }
};

struct LammpsAtom {
  Vec2d position;        // m
  double radius = 0.0;   // m
  Vec2d velocity;        // m/s, LAMMPS's v(0) (see lammps_export.cpp: debrisbox's v(-dt/2) + g dt / 2)
  double omega = 0.0;    // rad/s
  int type = 1;
};

// The data file's text: header (title), box, Atoms (id type diameter density x y 0) and Velocities. The
// density column is the scene's rho_s; the deck then sets the masses rho_s pi r^2 with `set ... density/disc`
// (read_data's own mass, 4/3 pi r^3 rho even in 2-D, is not debrisbox's).
std::string lammps_data_text(const std::vector<LammpsAtom>& atoms, int types, const Domain& box, double density,
                             const std::string& title);

}  // namespace debrisbox
