// What the figures read from a run folder (plots/run_figures.cpp, plots/comparison_figures.cpp): its scene
// name, its summary.json, its CSVs, and the head's regression lines.
#pragma once

#include <filesystem>
#include <initializer_list>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "common/line_fit.h"
#include "io/csv_table.h"

namespace debrisbox {

struct RunFolder {
  std::filesystem::path dir;
  std::string scene;         // from summary.json, else a CSV's provenance line, else the folder's name
  nlohmann::json summary;    // null when the run has no summary.json
  bool deposition = false;   // the deposition's runs sample the head (Fig. 24) and measure the deposit
};

// std::runtime_error when `dir` is not a folder or its summary.json is not JSON.
RunFolder load_run_folder(const std::filesystem::path& dir);

// The CSV when the run wrote it. Present means "the run wrote it": a path that exists but cannot be read
// (a folder, no permission) is an error, not a figure silently left out.
std::optional<CsvTable> read_if_present(const std::filesystem::path& path);

// The value at the object keys `path` of `j`, nullptr when there is none.
const nlohmann::json* json_at(const nlohmann::json& j, std::initializer_list<const char*> path);
// The number at `path`, NaN when there is none or it is not a number.
double number_at(const nlohmann::json& j, std::initializer_list<const char*> path);

// True when some row has a finite value in `column` (and, when given, `count` > 0): a plot element
// with no valid points makes gnuplot warn, and a figure made only of such elements fails.
bool any_value(const CsvTable& t, const std::string& column, const std::string& count = {});

// True when the line has a finite slope and intercept (a line to draw).
bool drawable(const LineFit& line);

// The head's line radius = intercept + slope rank `which` ("initial" or "final"): the summary's when it
// has one (exact radii), else the fit of the CSV's rounded radii in `column` against its ranks.
LineFit head_line(const RunFolder& run, const CsvTable& radii, const char* which, const std::string& column);

// The highest rank in head_radii.csv (0 without one).
double max_rank(const CsvTable& radii);

// A key entry for a head line: "WHAT: r = 0.2873 m +7.00e-04 m x rank".
std::string head_line_title(const std::string& what, const LineFit& line);

}  // namespace debrisbox
