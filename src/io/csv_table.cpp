#include "io/csv_table.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "io/atomic_file.h"

namespace debrisbox {

namespace {

std::string at_line(const std::filesystem::path& path, int number) {
  return path.string() + " line " + std::to_string(number) + ": ";
}

// The next line of `in` without its '\r', counting lines in `number`; false at the end.
bool next_line(std::istringstream& in, std::string& line, int& number) {
  if (!std::getline(in, line)) return false;
  ++number;
  if (!line.empty() && line.back() == '\r') line.pop_back();
  return true;
}

// A data row: numbers, NaN for empty cells and for the cells missing at its end.
std::vector<double> parse_row(const std::vector<std::string>& cells, std::size_t width,
                              const std::filesystem::path& path, int number) {
  if (cells.size() > width) {
    throw std::runtime_error(at_line(path, number) + std::to_string(cells.size()) + " cells under a header of " +
                             std::to_string(width));
  }
  std::vector<double> row;
  row.reserve(width);
  for (const std::string& c : cells) {
    if (c.empty()) {
      row.push_back(NAN);
      continue;
    }
    char* end = nullptr;
    const double v = std::strtod(c.c_str(), &end);
    if (end == c.c_str() || *end != '\0') throw std::runtime_error(at_line(path, number) + "'" + c + "' is not a number");
    row.push_back(v);
  }
  row.resize(width, NAN);
  return row;
}

}  // namespace

bool CsvTable::has(const std::string& column) const {
  return std::find(columns.begin(), columns.end(), column) != columns.end();
}

std::size_t CsvTable::index(const std::string& column) const {
  const auto it = std::find(columns.begin(), columns.end(), column);
  if (it == columns.end()) {
    std::string header;
    for (const std::string& c : columns) header += (header.empty() ? "" : ",") + c;
    throw std::runtime_error(path.string() + " has no column '" + column + "' (header: " + header + ")");
  }
  return static_cast<std::size_t>(it - columns.begin());
}

std::vector<double> CsvTable::values(const std::string& column) const {
  const std::size_t c = index(column);
  std::vector<double> out;
  out.reserve(rows.size());
  for (const auto& r : rows) out.push_back(c < r.size() ? r[c] : NAN);
  return out;
}

std::vector<std::string> split_csv_line(const std::string& line) {
  if (line.empty()) return {};
  std::vector<std::string> cells(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted && c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
      cells.back() += '"';  // a doubled quote inside a quoted cell
      ++i;
    } else if (c == '"') {
      quoted = !quoted;
    } else if (c == ',' && !quoted) {
      cells.emplace_back();
    } else {
      cells.back() += c;
    }
  }
  return cells;
}

CsvTable parse_csv_table(const std::string& text, const std::filesystem::path& path) {
  CsvTable t;
  t.path = path;
  std::istringstream in(text);
  std::string line;
  int number = 0;
  while (next_line(in, line, number)) {
    if (line.empty()) continue;
    if (line[0] == '#') {
      t.provenance.push_back(line);
    } else if (t.columns.empty()) {
      t.columns = split_csv_line(line);
    } else {
      t.rows.push_back(parse_row(split_csv_line(line), t.columns.size(), path, number));
    }
  }
  if (t.columns.empty()) throw std::runtime_error(path.string() + " has no header line");
  return t;
}

CsvTable read_csv_table(const std::filesystem::path& path) { return parse_csv_table(read_file(path), path); }

std::vector<std::string> read_csv_columns(const std::filesystem::path& path) {
  std::istringstream in(read_file(path));
  std::string line;
  int number = 0;
  while (next_line(in, line, number)) {
    if (!line.empty() && line[0] != '#') return split_csv_line(line);
  }
  return {};
}

}  // namespace debrisbox
