#include "io/table_writer.h"

#include <cmath>
#include <stdexcept>

#include "common/format.h"

namespace debrisbox {

namespace {

const char* kind_name(CellKind kind) {
  switch (kind) {
    case CellKind::number:
      return "a number";
    case CellKind::integer:
      return "an integer";
    case CellKind::text:
      return "a text";
  }
  return "?";
}

// A table as its errors name it: its header, cut to a line's length.
std::string table_name(const TableWriter& table) {
  const std::string header = table.header();
  return "table " + (header.size() > 100 ? header.substr(0, 97) + "..." : header);
}

}  // namespace

TableColumn number_column(std::string name, std::string unit, std::string printf_format) {
  return {std::move(name), std::move(unit), CellKind::number, std::move(printf_format)};
}

TableColumn integer_column(std::string name, std::string unit) {
  return {std::move(name), std::move(unit), CellKind::integer, {}};
}

TableColumn text_column(std::string name) { return {std::move(name), {}, CellKind::text, {}}; }

std::string TableCell::text_in(const TableColumn& column) const {
  if (empty_) return {};
  if (column.kind != kind_) {
    throw std::logic_error("column " + column.name + " holds " + kind_name(column.kind) + ", given " +
                           kind_name(kind_));
  }
  switch (kind_) {
    case CellKind::number:
      return std::isnan(number_) ? std::string("nan") : format_double(number_, column.printf_format.c_str());
    case CellKind::integer:
      return text_;
    case CellKind::text:
      return csv_cell(text_);
  }
  return {};
}

TableWriter::TableWriter(std::vector<TableColumn> columns) : columns_(std::move(columns)) {
  if (columns_.empty()) throw std::logic_error("a table without columns");
  for (const TableColumn& c : columns_) {
    if (c.kind == CellKind::number && c.printf_format.empty()) {
      throw std::logic_error("number column " + c.name + " without a printf format");
    }
  }
}

std::string TableWriter::header() const {
  std::string line;
  for (const TableColumn& c : columns_) line += (line.empty() ? "" : ",") + csv_cell(c.name);
  return line;
}

std::string TableWriter::row(const std::vector<TableCell>& cells) const {
  if (cells.size() != columns_.size()) {
    throw std::logic_error(table_name(*this) + ": a row of " + std::to_string(cells.size()) + " cells under " +
                           std::to_string(columns_.size()) + " columns");
  }
  std::string line;
  for (std::size_t c = 0; c < cells.size(); ++c) {
    try {
      line += (c ? "," : "") + cells[c].text_in(columns_[c]);
    } catch (const std::logic_error& e) {
      throw std::logic_error(table_name(*this) + ": " + e.what());
    }
  }
  return line;
}

TableText::TableText(TableWriter table) : table_(std::move(table)), text_(table_.header() + "\n") {}

void TableText::add(const std::vector<TableCell>& cells) { text_ += table_.row(cells) + "\n"; }

void TableText::restore(std::string text) {
  const std::string header = table_.header() + "\n";
  if (text.compare(0, header.size(), header) != 0) {
    throw std::runtime_error("a checkpoint's " + table_name(table_) + " starts with another header");
  }
  text_ = std::move(text);
}

std::string csv_cell(const std::string& text) {
  if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
  std::string quoted = "\"";
  for (const char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

std::string csv_comments(const std::vector<std::string>& lines) {
  std::string text;
  for (std::string line : lines) {
    for (char& c : line) c = c == '\n' || c == '\r' ? ' ' : c;
    text += "# " + line + "\n";
  }
  return text;
}

}  // namespace debrisbox
