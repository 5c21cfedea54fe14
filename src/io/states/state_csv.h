// A state as a CSV table of disks: what `debrisbox export csv` writes and a scene's `particles.from_file`
// ("format": "csv") reads (docs/scene-format.md, "particles.from_file").
//
//   # debrisbox 0.3.0, scene chute (hash 0123456789abcdef), time 3 s, from out/chute/checkpoints/final.ckpt
//   id,x,y,r,vx,vy,omega,fixed
//   0,1.25,0.5,0.2,0,0,0,0
//
// SI units (m, m/s, rad/s); fixed is 0 or 1. Lines starting with '#' (provenance) and blank lines are skipped
// anywhere; the first other line is the header, which must name the eight columns (in any order; other
// columns are ignored). Numbers are written with %.17g, so that a state read back is the same bit for bit.
#pragma once

#include <string>
#include <vector>

#include "io/states/checkpoint.h"
#include "io/states/state_disk.h"

namespace debrisbox {

// The columns, in the order export writes them.
inline constexpr const char* kStateCsvColumns[] = {"id", "x", "y", "r", "vx", "vy", "omega", "fixed"};

// The disks of the CSV text of the file `file` (which only names it in errors), sorted by id. SceneError
// naming the line and the column for a missing column, a row with another number of cells than the header,
// a cell that is not a finite number, an id that is not an integer >= 0 or is repeated, r <= 0, fixed
// neither 0 nor 1, and for a file without a header or without a disk.
std::vector<StateDisk> parse_state_csv(const std::string& text, const std::string& file);

// The disks of `c` still in the domain (removed ones left out), ids their index in the checkpoint, after one
// '#' line holding `provenance` (without its "# "; a line break in it becomes a blank).
std::string format_state_csv(const Checkpoint& c, const std::string& provenance);

}  // namespace debrisbox
