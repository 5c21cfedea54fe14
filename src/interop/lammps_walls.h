// The scene's walls as LAMMPS can hold them. A wall of one straight edge that crosses the whole box, with its
// open side known (its solid_side, or every mobile disk on one side), is exactly a `region plane` under
// `fix wall/gran/region` (inside the box the two are the same line, and no disk reaches its ends). Any other
// wall (a polyline, a rough bed, a box, a segment ending inside the domain) has no exact LAMMPS counterpart;
// it becomes a row of fixed disks, an approximation that is stated (LammpsWalls::approximations), never silent:
//
// - radius r_w = half the smallest mobile radius R (element_length / 2 when no disk is mobile), so that the
//   row is fine beside the grains: a disk of radius R sinks at most (R + r_w) - sqrt((R + r_w)^2 - r_w^2)
//   = 0.17 r_w = 0.086 R between two of them, and larger disks less;
// - centres every <= 2 r_w along each edge (each edge split into ceil(length / (2 r_w)) equal parts, its
//   vertices included), so neighbours touch or overlap and no disk passes between them (two fixed disks never
//   interact: LAMMPS excludes frozen-frozen pairs as debrisbox skips fixed-fixed ones);
// - offset by r_w behind the face on a solid-sided wall, so that the row's tops lie on the polyline; on a thin
//   wall centred on it (the wall becomes 2 r_w thick);
// - the wall's material and the particle_wall law (or its pair's), and the mass the wall has in debrisbox's
//   contacts (infinite: LAMMPS's m_eff against a frozen disk is the mobile disk's mass).
#pragma once

#include <string>
#include <vector>

#include "common/vec2.h"
#include "model/particle_state.h"
#include "scene/scene.h"

namespace debrisbox {

struct LammpsPlane {
  std::string wall;     // the scene wall's name
  Vec2d point;          // m, a point of the line
  Vec2d normal;         // unit, pointing to the open side (where the disks are)
  MaterialRow material = 0;
};

struct LammpsWallDisk {
  Vec2d position;       // m
  double radius = 0.0;  // m
  MaterialRow material = 0;
};

struct LammpsWalls {
  std::vector<LammpsPlane> planes;
  std::vector<LammpsWallDisk> disks;
  std::vector<std::string> approximations;  // one sentence per wall turned into disks
};

// `box` is the domain the deck's box holds (min, max).
LammpsWalls lammps_walls(const Scene& scene, const ParticleState& start, const Domain& box);

}  // namespace debrisbox
