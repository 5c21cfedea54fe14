// One disk of a state file (`particles.from_file`: debrisbox's state CSV, io/states/state_csv.h, or a LAMMPS dump,
// io/states/lammps_dump.h), as read, before the scene's limits are checked; and the cell parsing both formats share.
// Every error is a SceneError "FILE: line N, column "C": expected ..., found ...", so that it exits 2 as a bad
// scene does and names the file, the line and the column.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace debrisbox {

struct StateDisk {
  std::int64_t id = 0;    // the file's id (disks are ordered by it)
  double x = 0.0, y = 0.0;  // m
  double radius = 0.0;      // m
  double vx = 0.0, vy = 0.0;  // m/s
  double omega = 0.0;       // rad/s
  bool fixed = false;
  std::size_t line = 0;     // 1-based line of the file the disk was read from
};

// "line N, column "C"": where a cell's error points (the JSON path slot of the SceneError).
std::string cell_where(std::size_t line, std::string_view column);

// `cell` as a finite number (the whole cell, surrounding blanks allowed), or nothing.
std::optional<double> cell_number(std::string_view cell);
// `cell` as a finite number (the whole cell, surrounding blanks allowed): SceneError at the cell otherwise.
double parse_cell_number(std::string_view cell, const std::string& file, std::size_t line, std::string_view column);
// `cell` as an integer >= `lo` (up to 2^53, written as an integer or an integral number).
std::int64_t parse_cell_integer(std::string_view cell, std::int64_t lo, const std::string& file, std::size_t line,
                                std::string_view column);

// Sorts the disks by id; two disks with one id are a SceneError naming both lines.
void sort_by_id(std::vector<StateDisk>& disks, const std::string& file, std::string_view id_column);

}  // namespace debrisbox
