#include "io/states/lammps_dump.h"

#include <array>
#include <sstream>

#include "common/scene_error.h"

namespace debrisbox {

namespace {

// The file's lines, '\r' stripped, with a cursor; line numbers are 1-based.
struct Lines {
  std::vector<std::string> text;
  std::size_t next = 0;  // index of the next line to read
  bool done() const { return next >= text.size(); }
  std::size_t number() const { return next + 1; }  // of the next line
};

Lines split_lines(const std::string& text) {
  Lines l;
  std::istringstream in(text);
  std::string raw;
  while (std::getline(in, raw)) {
    if (!raw.empty() && raw.back() == '\r') raw.pop_back();
    l.text.push_back(raw);
  }
  return l;
}

std::vector<std::string> tokens(const std::string& line) {
  std::istringstream in(line);
  std::vector<std::string> out;
  for (std::string t; in >> t;) out.push_back(t);
  return out;
}

std::string where(std::size_t line) { return "line " + std::to_string(line); }

// The column names of the ATOMS header and the atom count of NUMBER OF ATOMS, the cursor left on the first atom.
struct AtomsHeader {
  std::vector<std::string> columns;
  std::int64_t count = -1;
  std::size_t line = 0;  // of the ITEM: ATOMS line
};

AtomsHeader read_header(Lines& l, const std::string& file) {
  AtomsHeader h;
  while (!l.done()) {
    const std::size_t n = l.number();
    const std::string& item = l.text[l.next++];
    if (item.rfind("ITEM:", 0) != 0) {
      throw SceneError(file, where(n), "an \"ITEM: ...\" line of a LAMMPS dump", "\"" + item.substr(0, 60) + "\"");
    }
    if (item.rfind("ITEM: ATOMS", 0) == 0) {
      const std::vector<std::string> t = tokens(item);
      h.columns.assign(t.begin() + 2, t.end());
      h.line = n;
      if (h.count < 0) throw SceneError(file, where(n), "an \"ITEM: NUMBER OF ATOMS\" section before the atoms", "none");
      return h;
    }
    const std::size_t values = item.rfind("ITEM: BOX BOUNDS", 0) == 0 ? 3 : 1;
    if (l.next + values > l.text.size()) throw SceneError(file, where(n), "the value lines of \"" + item + "\"", "the end of the file");
    if (item.rfind("ITEM: NUMBER OF ATOMS", 0) == 0) {
      h.count = parse_cell_integer(l.text[l.next], 0, file, l.number(), "NUMBER OF ATOMS");
    }
    l.next += values;
  }
  throw SceneError(file, where(l.number()), "an \"ITEM: ATOMS id type x y ...\" section", "the end of the file");
}

// Column positions of id, type, x, y, radius, vx, vy, omegaz (npos for an absent optional one).
using Positions = std::array<std::size_t, 8>;
constexpr std::array<const char*, 8> kNames = {"id", "type", "x", "y", "radius", "vx", "vy", "omegaz"};
constexpr std::size_t kRequired = 5;

Positions column_positions(const AtomsHeader& h, const std::string& file) {
  Positions at;
  at.fill(std::string::npos);
  for (std::size_t c = 0; c < kNames.size(); ++c) {
    for (std::size_t k = 0; k < h.columns.size(); ++k) {
      if (h.columns[k] == kNames[c]) at[c] = k;
    }
  }
  std::string missing;
  for (std::size_t c = 0; c < kRequired; ++c) {
    if (at[c] == std::string::npos) missing += std::string(missing.empty() ? "" : ", ") + kNames[c];
  }
  if (!missing.empty()) {
    throw SceneError(file, where(h.line), "ATOMS columns including id, type, x, y and radius (vx, vy, omegaz optional)",
                     "no column " + missing);
  }
  return at;
}

StateDisk parse_atom(const std::vector<std::string>& t, const Positions& at, const std::set<std::int64_t>& fixed_types,
                     const std::string& file, std::size_t line) {
  const auto number = [&](std::size_t c) {
    return at[c] == std::string::npos ? 0.0 : parse_cell_number(t[at[c]], file, line, kNames[c]);
  };
  StateDisk d;
  d.line = line;
  d.id = parse_cell_integer(t[at[0]], 1, file, line, "id");
  d.fixed = fixed_types.count(parse_cell_integer(t[at[1]], 1, file, line, "type")) > 0;
  d.x = number(2);
  d.y = number(3);
  d.radius = cell_number(t[at[4]]).value_or(0.0);
  if (!(d.radius > 0.0)) throw SceneError(file, cell_where(line, "radius"), "a number > 0 (m)", "\"" + t[at[4]] + "\"");
  d.vx = number(5);
  d.vy = number(6);
  d.omega = number(7);
  return d;
}

}  // namespace

std::vector<StateDisk> parse_lammps_dump(const std::string& text, const std::string& file,
                                         const std::set<std::int64_t>& fixed_types) {
  Lines l = split_lines(text);
  const AtomsHeader h = read_header(l, file);
  const Positions at = column_positions(h, file);
  std::vector<StateDisk> disks;
  while (static_cast<std::int64_t>(disks.size()) < h.count) {
    if (l.done()) {
      throw SceneError(file, where(l.number()), std::to_string(h.count) + " atom rows (NUMBER OF ATOMS)",
                       "the end of the file after " + std::to_string(disks.size()));
    }
    const std::size_t n = l.number();
    const std::vector<std::string> t = tokens(l.text[l.next++]);
    if (t.size() != h.columns.size()) {
      throw SceneError(file, where(n), std::to_string(h.columns.size()) + " values (one per ATOMS column)",
                       std::to_string(t.size()) + " values");
    }
    disks.push_back(parse_atom(t, at, fixed_types, file, n));
  }
  for (; !l.done(); ++l.next) {
    if (tokens(l.text[l.next]).empty()) continue;
    throw SceneError(file, where(l.number()), "the end of the file after the " + std::to_string(h.count) +
                     " atoms (one snapshot: write it with write_dump, or cut the others out)", "\"" + l.text[l.next].substr(0, 60) + "\"");
  }
  if (disks.empty()) throw SceneError(file, where(h.line), "at least one atom", "NUMBER OF ATOMS 0");
  sort_by_id(disks, file, "id");
  return disks;
}

}  // namespace debrisbox
