#include "io/states/state_disk.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "common/scene_error.h"

namespace debrisbox {

namespace {

std::string_view trim(std::string_view s) {
  const auto blank = [](char c) { return c == ' ' || c == '\t' || c == '\r'; };
  while (!s.empty() && blank(s.front())) s.remove_prefix(1);
  while (!s.empty() && blank(s.back())) s.remove_suffix(1);
  return s;
}

std::string quoted(std::string_view cell) {
  std::string out = "\"";
  out.append(cell.substr(0, 60));
  if (cell.size() > 60) out += "...";
  return out + "\"";
}

}  // namespace

std::string cell_where(std::size_t line, std::string_view column) {
  return "line " + std::to_string(line) + ", column \"" + std::string(column) + "\"";
}

std::optional<double> cell_number(std::string_view cell) {
  const std::string text(trim(cell));
  if (text.empty()) return std::nullopt;
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);  // an underflow to a subnormal number is that number
  if (end != text.c_str() + text.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

double parse_cell_number(std::string_view cell, const std::string& file, std::size_t line, std::string_view column) {
  const std::optional<double> v = cell_number(cell);
  if (!v) throw SceneError(file, cell_where(line, column), "a finite number", quoted(cell));
  return *v;
}

std::int64_t parse_cell_integer(std::string_view cell, std::int64_t lo, const std::string& file, std::size_t line,
                                std::string_view column) {
  const double v = parse_cell_number(cell, file, line, column);
  if (v != std::floor(v) || v < static_cast<double>(lo) || v > 9007199254740992.0) {
    throw SceneError(file, cell_where(line, column), "an integer >= " + std::to_string(lo), quoted(cell));
  }
  return static_cast<std::int64_t>(v);
}

void sort_by_id(std::vector<StateDisk>& disks, const std::string& file, std::string_view id_column) {
  std::stable_sort(disks.begin(), disks.end(), [](const StateDisk& a, const StateDisk& b) { return a.id < b.id; });
  for (std::size_t i = 1; i < disks.size(); ++i) {
    if (disks[i].id != disks[i - 1].id) continue;
    const StateDisk& later = disks[i].line > disks[i - 1].line ? disks[i] : disks[i - 1];
    const StateDisk& earlier = disks[i].line > disks[i - 1].line ? disks[i - 1] : disks[i];
    throw SceneError(file, cell_where(later.line, id_column), "an id no other disk of the file has",
                     std::to_string(later.id) + " (already the id at line " + std::to_string(earlier.line) + ")");
  }
}

}  // namespace debrisbox
