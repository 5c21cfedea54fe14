// What `debrisbox verify` (app/verify/verify_command.h) measures in one finished run folder: the headline quantities
// of the paper's scenes that the run has, and what the run cost.
//
// Quantities, each only where the run has it (named as in scenes.csv):
//   mean_flow_velocity_<T>s_m_per_s  mean_velocity.csv's mean flow-direction velocity at T = 2, 6, 10, 20 s
//                                    (value_at_time)
//                                    (a scene without analyses: series.csv's mean speed, mean_speed_<T>s_m_per_s)
//   front_m                          summary final.front
//   scattering_isolated              analysis.scattering.max_isolated
//   scattering_height_m              analysis.scattering.max_height_above_bed_m
//   velocity_deviation_m_per_s       analysis.velocity_deviation_rms_mean_m_per_s
//   <wall>_impact_time_s, <wall>_peak_force_N_per_m   walls.<wall>.impact_time, .peak_normal_force_N_per_m
//   deposit_length_m, deposit_thickness_m             analysis.deposit.length_m, .max_thickness_m
//   boulder_slope_m_per_rank         analysis.segregation.final.slope_m_per_rank
#pragma once

#include <filesystem>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "io/csv_table.h"

namespace debrisbox {

using Quantities = std::vector<std::pair<std::string, double>>;

// The times of the mean flow velocity (s): the paper's Fig. 12 reading points.
inline const std::vector<double> kFlowVelocityTimes = {2.0, 6.0, 10.0, 20.0};

struct RunMeasures {
  Quantities quantities;
  double cpu_s = std::numeric_limits<double>::quiet_NaN();           // summary process.cpu_time_s (the run loop thread: runs share the cores)
  double energy_residual = std::numeric_limits<double>::quiet_NaN();  // summary energy.residual_fraction
  double max_overlap_ratio = std::numeric_limits<double>::quiet_NaN();  // largest of series.csv, else final
};

// The quantities of a summary.json and its run's velocity table (mean_velocity.csv, else series.csv; null: no
// velocity at the times), in the order above.
Quantities run_quantities(const nlohmann::json& summary, const CsvTable* velocity);

// The value of `column` at time `t`: the row's at that time (within a microsecond; the tables write times with
// %.6f), else linear between the rows around it (output rows fall on whole steps, so with a Δt that does not
// divide the output interval they miss the round times), or the last row's when `t` is past it by at most
// half the last spacing (the run ended a fraction of a step before `t`); NaN otherwise or without the column.
double value_at_time(const CsvTable& table, const std::string& column, double t);

// Everything above from a run folder with a summary.json; std::runtime_error when it cannot be read.
RunMeasures read_run_measures(const std::filesystem::path& run_dir);

// The value named `name`, NaN when `q` has none.
double quantity_value(const Quantities& q, const std::string& name);

}  // namespace debrisbox
