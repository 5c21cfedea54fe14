#include "app/sweep/sweep_table.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "common/format.h"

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

std::string number_cell(double v, const char* format = "%.9g") {
  return std::isfinite(v) ? format_double(v, format) : std::string();
}

std::string header(const std::vector<SweepParameter>& parameters, const std::vector<std::string>& headlines) {
  std::string h = "run";
  for (const SweepParameter& p : parameters) h += "," + csv_cell(p.label());
  h += ",seed,exit_status,wall_time_s,particle_steps_per_s";
  for (const std::string& c : headlines) h += "," + csv_cell(c);
  return h + ",message";
}

std::string row(const std::vector<SweepParameter>& parameters, const std::vector<std::string>& headlines,
                const SweepResult& r) {
  std::string line = r.run.folder;
  for (std::size_t k = 0; k < parameters.size(); ++k) line += "," + csv_cell(parameters[k].values[r.run.values[k]]);
  line += "," + (r.seed ? std::to_string(*r.seed) : std::string());
  line += "," + (r.status ? std::to_string(*r.status) : std::string());
  line += "," + number_cell(r.wall_s, "%.3f") + "," + number_cell(r.particle_steps_per_s, "%.4g");
  for (const std::string& c : headlines) line += "," + number_cell(headline_value(r, c));
  return line + "," + csv_cell(r.message);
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

std::string csv_cell(const std::string& text) {
  if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
  std::string quoted = "\"";
  for (const char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

std::string sweep_csv(const std::vector<std::string>& comments, const std::vector<SweepParameter>& parameters,
                      const std::vector<SweepResult>& results) {
  const std::vector<std::string> headlines = headline_columns(results);
  std::string text;
  for (const std::string& c : comments) text += "# " + c + "\n";
  text += header(parameters, headlines) + "\n";
  for (const SweepResult& r : results) text += row(parameters, headlines, r) + "\n";
  return text;
}

}  // namespace debrisbox
