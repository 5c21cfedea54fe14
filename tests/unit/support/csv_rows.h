// The numeric rows of a CSV text as the program writes them ('#' provenance lines, a header, rows): each row's
// cells as doubles (an empty cell is NaN), for tests that check a written file's numbers.
#pragma once

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

namespace debrisbox::test_support {

struct CsvRows {
  std::vector<std::string> comments;  // without their "# "
  std::string header;
  std::vector<std::vector<double>> rows;
};

inline CsvRows csv_rows(const std::string& text) {
  CsvRows out;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("# ", 0) == 0) {
      out.comments.push_back(line.substr(2));
    } else if (out.header.empty()) {
      out.header = line;
    } else if (!line.empty()) {
      std::vector<double> cells;
      std::istringstream row(line);
      std::string cell;
      while (std::getline(row, cell, ',')) cells.push_back(cell.empty() ? std::nan("") : std::stod(cell));
      if (!line.empty() && line.back() == ',') cells.push_back(std::nan(""));
      out.rows.push_back(std::move(cells));
    }
  }
  return out;
}

}  // namespace debrisbox::test_support
