#include "io/states/state_csv.h"

#include <array>
#include <sstream>

#include "common/format.h"
#include "common/scene_error.h"
#include "io/csv_table.h"
#include "io/table_writer.h"

namespace debrisbox {

namespace {

constexpr std::size_t kColumns = std::size(kStateCsvColumns);

// Position of each of the eight columns in the header at `line`; SceneError naming the missing ones.
std::array<std::size_t, kColumns> header_positions(const std::vector<std::string>& header, const std::string& file,
                                                   std::size_t line) {
  std::array<std::size_t, kColumns> at{};
  std::string missing;
  for (std::size_t c = 0; c < kColumns; ++c) {
    std::size_t found = header.size();
    for (std::size_t h = 0; h < header.size(); ++h) {
      if (header[h] == kStateCsvColumns[c]) found = h;
    }
    if (found == header.size()) missing += std::string(missing.empty() ? "" : ", ") + "\"" + kStateCsvColumns[c] + "\"";
    at[c] = found;
  }
  if (!missing.empty()) {
    std::string names;
    for (const std::string& h : header) names += (names.empty() ? "" : ",") + h;
    throw SceneError(file, "line " + std::to_string(line) + " (the header)",
                     "a header naming the columns id, x, y, r, vx, vy, omega, fixed",
                     "no column " + missing + " in \"" + names + "\"");
  }
  return at;
}

StateDisk parse_row(const std::vector<std::string>& cells, const std::array<std::size_t, kColumns>& at,
                    const std::string& file, std::size_t line) {
  const auto number = [&](std::size_t c) { return parse_cell_number(cells[at[c]], file, line, kStateCsvColumns[c]); };
  StateDisk d;
  d.line = line;
  d.id = parse_cell_integer(cells[at[0]], 0, file, line, "id");
  d.x = number(1);
  d.y = number(2);
  d.radius = cell_number(cells[at[3]]).value_or(0.0);  // not a number: reported as a bad radius
  if (!(d.radius > 0.0)) throw SceneError(file, cell_where(line, "r"), "a number > 0 (m)", "\"" + cells[at[3]] + "\"");
  d.vx = number(4);
  d.vy = number(5);
  d.omega = number(6);
  const double fixed = number(7);
  if (fixed != 0.0 && fixed != 1.0) {
    throw SceneError(file, cell_where(line, "fixed"), "0 (mobile) or 1 (fixed)", "\"" + cells[at[7]] + "\"");
  }
  d.fixed = fixed == 1.0;
  return d;
}

}  // namespace

std::vector<StateDisk> parse_state_csv(const std::string& text, const std::string& file) {
  std::istringstream in(text);
  std::string raw;
  std::vector<std::string> header;
  std::array<std::size_t, kColumns> at{};
  std::vector<StateDisk> disks;
  for (std::size_t line = 1; std::getline(in, raw); ++line) {
    if (!raw.empty() && raw.back() == '\r') raw.pop_back();
    if (raw.find_first_not_of(" \t") == std::string::npos || raw[raw.find_first_not_of(" \t")] == '#') continue;
    std::vector<std::string> cells = split_csv_line(raw);
    if (header.empty()) {
      for (std::string& c : cells) {
        c.erase(0, c.find_first_not_of(" \t"));
        c.erase(c.find_last_not_of(" \t") + 1);
      }
      header = cells;
      at = header_positions(header, file, line);
      continue;
    }
    if (cells.size() != header.size()) {
      throw SceneError(file, "line " + std::to_string(line),
                       std::to_string(header.size()) + " cells (one per column of the header)",
                       std::to_string(cells.size()) + " cells");
    }
    disks.push_back(parse_row(cells, at, file, line));
  }
  if (header.empty()) throw SceneError(file, "", "a header line id,x,y,r,vx,vy,omega,fixed", "no header");
  if (disks.empty()) throw SceneError(file, "", "at least one disk after the header", "no disk");
  sort_by_id(disks, file, "id");
  return disks;
}

namespace {

// The columns kStateCsvColumns names, in its order (which the reader does not need).
const TableWriter& state_table() {
  static const TableWriter table(
      {integer_column(kStateCsvColumns[0]), number_column(kStateCsvColumns[1], "m", kExactFormat),
       number_column(kStateCsvColumns[2], "m", kExactFormat), number_column(kStateCsvColumns[3], "m", kExactFormat),
       number_column(kStateCsvColumns[4], "m/s", kExactFormat), number_column(kStateCsvColumns[5], "m/s", kExactFormat),
       number_column(kStateCsvColumns[6], "rad/s", kExactFormat), integer_column(kStateCsvColumns[7])});
  return table;
}

}  // namespace

std::string format_state_csv(const Checkpoint& c, const std::string& provenance) {
  TableText csv(state_table());
  for (std::size_t i = 0; i < c.x.size(); ++i) {
    if (c.alive[i]) csv.add({i, c.x[i], c.y[i], c.radius[i], c.vx[i], c.vy[i], c.omega[i], c.fixed[i] != 0});
  }
  return csv_comments({provenance}) + csv.text();
}

}  // namespace debrisbox
