// The one writer of the CSV tables debrisbox writes (series.csv, the analyses' and wall probes' files, head_overturn,
// lesson.csv, compare_*.csv, export csv's states, sweep.csv, verify's and bench's tables): a table declares its
// columns once, each with its name, unit and how its values are written, and its rows are given as values, so that
// a header and the rows under it cannot drift apart. io/csv_table.h reads them back.
//
//   const TableWriter table({number_column("time_s", "s", "%.6f"), integer_column("contacts"), text_column("case")});
//   table.header()                  -> "time_s,contacts,case"
//   table.row({0.25, 12, "pile"})   -> "0.250000,12,pile"
//
// The header is the names as declared: the house spells the unit into the name (time_s, mean_speed_m_per_s), so
// the declared unit is not written; it is the column's SI unit stated beside its format, for the reader of the
// declaration and the docs ("1" for counts and ratios, "" for text and for a column whose name alone says it:
// lesson.csv's, sweep.csv's headline numbers).
//
// One rule for what is not a number: a NaN is written "nan", in every table, whatever its sign bit (printf would
// write "-nan" for some), and an infinity "inf" or "-inf". Every reader takes them: strtod (io/csv_table), Python's
// float(), pandas, spreadsheets, ParaView; and gnuplot (plots/) takes "nan" for invalid data, which breaks a curve
// drawn with lines there, as a value that does not exist should (an empty cell is missing data to gnuplot, and the
// curve would run on across it, drawing a surface over an empty bin). An empty cell is kept for a cell with
// nothing in it on purpose (TableCell{}: a run not started, a rank beyond the shorter list); io/csv_table reads it
// as NaN too, as it does the cells missing at the end of a short row (head_radii.csv).
//
// A text cell, and a header name, is written as RFC 4180 says (csv_cell below), which split_csv_line undoes.
// A row with another number of cells than the header, or a cell of the wrong kind for its column, is a bug in
// the caller: std::logic_error naming the table (its header) and the column.
#pragma once

#include <concepts>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace debrisbox {

enum class CellKind { number, integer, text };

struct TableColumn {
  std::string name;  // the header's cell
  std::string unit;  // SI unit ("s", "m/s", "J/m", "1"), or "" (above)
  CellKind kind = CellKind::number;
  std::string printf_format;  // numbers: a printf format for one double, "%.9g"; empty for the other kinds
};

TableColumn number_column(std::string name, std::string unit, std::string printf_format);
TableColumn integer_column(std::string name, std::string unit = "1");  // counts, ids, exit statuses, flags
TableColumn text_column(std::string name);

// One cell's value: a number, an integer (a bool as 0 or 1), a text, or none (an empty cell).
class TableCell {
 public:
  TableCell() = default;
  TableCell(double value) : kind_(CellKind::number), number_(value), empty_(false) {}
  template <std::integral Integer>
  TableCell(Integer value) : kind_(CellKind::integer), text_(std::to_string(value)), empty_(false) {}
  TableCell(bool value) : kind_(CellKind::integer), text_(value ? "1" : "0"), empty_(false) {}
  TableCell(std::string text) : kind_(CellKind::text), text_(std::move(text)), empty_(false) {}
  TableCell(const char* text) : TableCell(std::string(text)) {}

  bool empty() const { return empty_; }
  CellKind kind() const { return kind_; }
  // The cell as written in `column` (which must be of its kind): a number through the column's format.
  std::string text_in(const TableColumn& column) const;

 private:
  CellKind kind_ = CellKind::number;
  double number_ = 0.0;
  std::string text_;  // an integer's digits or the text
  bool empty_ = true;
};

class TableWriter {
 public:
  // std::logic_error for no column or a number column without a format.
  explicit TableWriter(std::vector<TableColumn> columns);

  const std::vector<TableColumn>& columns() const { return columns_; }
  // The names, comma-separated, without a line break.
  std::string header() const;
  // One row, without a line break (see above for the rules and the std::logic_error).
  std::string row(const std::vector<TableCell>& cells) const;

 private:
  std::vector<TableColumn> columns_;
};

// A table's text as it grows, what an observer keeps between output times and saves into its checkpoints: the
// header line, then a line per row added.
class TableText {
 public:
  explicit TableText(TableWriter table);

  void add(const std::vector<TableCell>& cells);
  const std::string& text() const { return text_; }
  // Replaces the text with one saved from text(); std::runtime_error when it does not start with this table's
  // header (a checkpoint written for other columns).
  void restore(std::string text);

 private:
  TableWriter table_;
  std::string text_;
};

// A text as a CSV cell: in double quotes, its own doubled, when it holds a comma, a quote or a line break.
std::string csv_cell(const std::string& text);

// `lines` as a CSV file's '#' lines ("# " + line + "\n" each); a line break inside one becomes a blank, so that a
// scene name cannot end the comment early.
std::string csv_comments(const std::vector<std::string>& lines);

}  // namespace debrisbox
