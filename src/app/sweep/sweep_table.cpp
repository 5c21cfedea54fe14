#include "app/sweep/sweep_table.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "io/atomic_file.h"
#include "io/csv_table.h"
#include "io/table_writer.h"

namespace debrisbox {

namespace {

void add_numbers(const nlohmann::json& j, const std::string& name, Headlines& out) {
  if (j.is_object()) {
    for (auto it = j.begin(); it != j.end(); ++it) add_numbers(it.value(), name + "." + it.key(), out);
  } else if (j.is_boolean()) {
    out.emplace_back(name, j.get<bool>() ? 1.0 : 0.0);
  } else if (j.is_number()) {
    out.emplace_back(name, j.get<double>());
  }
}

// sweep.csv's columns: those of the grid's parameters and the runs' headline numbers are known only when it is
// written.
TableWriter sweep_table(const std::vector<SweepParameter>& parameters, const std::vector<std::string>& headlines) {
  std::vector<TableColumn> c = {text_column("run")};
  for (const SweepParameter& p : parameters) c.push_back(text_column(p.label()));
  c.push_back(integer_column("seed"));
  c.push_back(integer_column("exit_status"));
  c.push_back(number_column("wall_time_s", "s", "%.3f"));
  c.push_back(number_column("particle_steps_per_s", "1/s", "%.4g"));
  for (const std::string& h : headlines) c.push_back(number_column(h, "", "%.9g"));
  c.push_back(text_column("message"));
  return TableWriter(std::move(c));
}

// A number the run did not give (a headline its summary lacks, a failed run's timing, both NaN here) is an empty
// cell: nothing to say, rather than a value that is not a number.
TableCell given(double v) { return std::isnan(v) ? TableCell() : TableCell(v); }

std::vector<TableCell> row(const std::vector<SweepParameter>& parameters, const std::vector<std::string>& headlines,
                           const SweepResult& r) {
  std::vector<TableCell> cells = {r.run.folder};
  for (std::size_t k = 0; k < parameters.size(); ++k) cells.emplace_back(parameters[k].values[r.run.values[k]]);
  cells.push_back(r.seed ? TableCell(*r.seed) : TableCell());
  cells.push_back(r.status ? TableCell(*r.status) : TableCell());
  cells.insert(cells.end(), {given(r.wall_s), given(r.particle_steps_per_s)});
  for (const std::string& c : headlines) cells.push_back(given(headline_value(r, c)));
  cells.emplace_back(r.message);
  return cells;
}

}  // namespace

Headlines headline_numbers(const nlohmann::json& summary) {
  Headlines out;
  if (!summary.is_object()) return out;
  for (const char* block : {"final", "energy", "analysis", "walls"}) {
    if (summary.contains(block)) add_numbers(summary.at(block), block, out);
  }
  if (summary.contains("time") && summary["time"].contains("to")) add_numbers(summary["time"]["to"], "time.to", out);
  if (summary.contains("particles") && summary["particles"].contains("removed")) {
    add_numbers(summary["particles"]["removed"], "particles.removed", out);
  }
  return out;
}

std::vector<std::string> headline_columns(const std::vector<SweepResult>& results) {
  std::vector<std::string> columns;
  for (const SweepResult& r : results) {
    for (const auto& [name, value] : r.headlines) {
      if (std::find(columns.begin(), columns.end(), name) == columns.end()) columns.push_back(name);
    }
  }
  return columns;
}

double headline_value(const SweepResult& r, const std::string& column) {
  for (const auto& [name, value] : r.headlines) {
    if (name == column) return value;
  }
  return std::numeric_limits<double>::quiet_NaN();
}

std::string first_error_line(const std::string& output) {
  std::istringstream in(output);
  std::string line, first;
  while (std::getline(in, line)) {
    if (line.rfind("error: ", 0) == 0) {
      first = line.substr(7);
      break;
    }
    if (first.empty() && line.find_first_not_of(" \t\r") != std::string::npos) first = line;
  }
  while (!first.empty() && (first.back() == '\r' || first.back() == ' ')) first.pop_back();
  return first.size() > 300 ? first.substr(0, 297) + "..." : first;
}

std::string sweep_csv(const std::vector<std::string>& comments, const std::vector<SweepParameter>& parameters,
                      const std::vector<SweepResult>& results) {
  const std::vector<std::string> headlines = headline_columns(results);
  TableText csv(sweep_table(parameters, headlines));
  for (const SweepResult& r : results) csv.add(row(parameters, headlines, r));
  return csv_comments(comments) + csv.text();
}

namespace {

std::size_t column_of(const std::vector<std::string>& header, const std::string& name, const std::filesystem::path& path) {
  const auto it = std::find(header.begin(), header.end(), name);
  if (it == header.end()) throw std::runtime_error(path.string() + ": no column " + name);
  return static_cast<std::size_t>(it - header.begin());
}

}  // namespace

SweepCsvRead read_sweep_csv(const std::filesystem::path& path) {
  std::istringstream in(read_file(path));
  SweepCsvRead out;
  std::vector<std::string> header;
  std::size_t run = 0, status = 0, wall = 0, message = 0;
  for (std::string line; std::getline(in, line);) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    if (line[0] == '#') {
      out.comments.push_back(line.rfind("# ", 0) == 0 ? line.substr(2) : line.substr(1));
      continue;
    }
    const std::vector<std::string> cells = split_csv_line(line);
    if (header.empty()) {
      header = cells;
      run = column_of(header, "run", path);
      status = column_of(header, "exit_status", path);
      wall = column_of(header, "wall_time_s", path);
      message = column_of(header, "message", path);
      continue;
    }
    SweepRowRead r;
    const auto cell = [&](std::size_t k) { return k < cells.size() ? cells[k] : std::string(); };
    r.run = cell(run);
    if (!cell(status).empty()) r.status = std::atoi(cell(status).c_str());
    if (!cell(wall).empty()) r.wall_s = std::strtod(cell(wall).c_str(), nullptr);
    r.message = cell(message);
    out.rows.push_back(std::move(r));
  }
  if (header.empty()) throw std::runtime_error(path.string() + ": no header");
  return out;
}

}  // namespace debrisbox
