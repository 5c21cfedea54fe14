// sweep.csv, the table of a sweep (app/sweep/sweep_command.h): a few '#' lines (program version, scene, grid, what
// the columns mean), the header, then one row per run in sweep order:
//   run, one column per --set (its value), seed, exit_status, wall_time_s, particle_steps_per_s,
//   the headline numbers of the run's summary.json (headline_numbers below), message.
// A run that did not finish leaves its headline cells empty and says why in `message` (the first line of
// its error); a run not started (the sweep was interrupted) has an empty exit status. Cells are written by
// io/table_writer.h (text quoted where it must be, NaN empty).
#pragma once

#include <cstdint>
#include <filesystem>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "app/sweep/sweep_grid.h"

namespace debrisbox {

using Headlines = std::vector<std::pair<std::string, double>>;

struct SweepResult {
  SweepRun run;
  std::optional<std::uint64_t> seed;  // the chain root's generator seed (none without a generator)
  std::optional<int> status;          // the run's exit status; none: not run
  double wall_s = std::numeric_limits<double>::quiet_NaN();                // the whole process, prerequisites included
  double particle_steps_per_s = std::numeric_limits<double>::quiet_NaN();  // of the scene asked for
  Headlines headlines;                // from summary.json, for a run that finished
  std::string message;                // why a run failed

  bool done() const { return status && *status == 0 && message.empty(); }
};

// The headline numbers of a summary.json: every number (a boolean as 0 or 1) under `final`, `energy`,
// `analysis` and `walls`, and `time.to` and `particles.removed`, named by their keys joined with '.'
// (`walls.dam.peak_normal_force_N_per_m`); arrays and text are left out.
Headlines headline_numbers(const nlohmann::json& summary);

// Every headline name any of `results` has, in order of first appearance.
std::vector<std::string> headline_columns(const std::vector<SweepResult>& results);

// The value named `column` in `r`, NaN when it has none.
double headline_value(const SweepResult& r, const std::string& column);

// What a failed run said, as one line: its first "error: " line (without the prefix), else its first line
// that is not blank; cut to 300 characters.
std::string first_error_line(const std::string& output);

// The whole of sweep.csv: `comments` as '#' lines, then the header and the rows.
std::string sweep_csv(const std::vector<std::string>& comments, const std::vector<SweepParameter>& parameters,
                      const std::vector<SweepResult>& results);

// A sweep.csv read back: its '#' lines (without the "# "), and per row the run's folder, exit status (none: not
// run), wall time and message.
struct SweepRowRead {
  std::string run;
  std::optional<int> status;
  double wall_s = std::numeric_limits<double>::quiet_NaN();
  std::string message;

  bool done() const { return status && *status == 0 && message.empty(); }
};
struct SweepCsvRead {
  std::vector<std::string> comments;
  std::vector<SweepRowRead> rows;
};

// std::runtime_error when the file cannot be read or lacks the run, exit_status, wall_time_s or message column.
SweepCsvRead read_sweep_csv(const std::filesystem::path& path);

}  // namespace debrisbox
