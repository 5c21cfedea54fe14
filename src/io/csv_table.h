// The CSV files debrisbox writes, read back (plots, `debrisbox compare`): '#' provenance lines, one header
// line naming the columns, then numeric rows. "nan" is NaN (io/table_writer.h writes every NaN so), and so are an
// empty cell (a cell with nothing in it on purpose) and a cell missing at the end of a row (head_radii.csv leaves
// one column short when fewer particles are mobile at one of the two times).
// Every error names the file, and the line when it is about one.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

namespace debrisbox {

struct CsvTable {
  std::filesystem::path path;            // the file read (what errors name)
  std::vector<std::string> provenance;   // the '#' lines, as written, in file order
  std::vector<std::string> columns;      // the header's names
  std::vector<std::vector<double>> rows;  // each columns.size() long; NaN for empty or missing cells

  bool has(const std::string& column) const;
  // Position of `column` in the header; std::runtime_error naming the file, the column and the header
  // when there is none.
  std::size_t index(const std::string& column) const;
  // The column top to bottom (std::runtime_error as index() when it is missing).
  std::vector<double> values(const std::string& column) const;
};

// `text` as the contents of the CSV file `path` (which only names it in errors). Blank lines and a '\r'
// before a line's end are ignored. std::runtime_error "PATH line N: ..." for a row with more cells than
// the header or a cell that is not a number, "PATH has no header line" when there is none.
CsvTable parse_csv_table(const std::string& text, const std::filesystem::path& path);

// The file at `path`, parsed as parse_csv_table does; std::runtime_error naming it when it cannot be read.
CsvTable read_csv_table(const std::filesystem::path& path);

// Only the header of the file at `path` (its first line that is neither blank nor a '#' line), split into
// names, without reading the rows as numbers: empty when the file has no header. std::runtime_error
// naming it when it cannot be read.
std::vector<std::string> read_csv_columns(const std::filesystem::path& path);

// One CSV line split at its commas outside double quotes; a quoted cell is unquoted, a doubled quote in it is
// one quote (RFC 4180, as io/table_writer.h's csv_cell writes them). A trailing comma ends with an empty cell;
// an empty line has no cells.
std::vector<std::string> split_csv_line(const std::string& line);

}  // namespace debrisbox
