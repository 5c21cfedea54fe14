// What `debrisbox verify` leaves of its analytic part (app/verify/analytic/analytic_cases.h) in its output folder, and
// what it prints:
//   DIR/analytic.csv          one row per quantity and Δt/Δt_c
//   DIR/analytic_order.csv    one row per quantity: the observed order of convergence
//   DIR/plots/analytic_error.png (+ .gp)  error against Δt/Δt_c, log-log, with reference slopes 1 and 2
// Every file is written atomically (io/atomic_file.h).
#pragma once

#include <filesystem>
#include <iosfwd>
#include <string>
#include <vector>

#include "app/verify/analytic/analytic_cases.h"
#include "plots/gnuplot.h"

namespace debrisbox {

// The contents of analytic.csv: '#' lines (program version, what the columns mean), the header
//   case,quantity,closed_form,dt_ratio,dt_s,expected,measured,error,wall_time_s
// and one row per result, written by io/table_writer.h: a text cell holding a comma or a quote double-quoted
// (RFC 4180), a NaN "nan".
std::string analytic_csv(const std::vector<AnalyticResult>& results);

// The contents of analytic_order.csv: '#' lines, the header
//   quantity,expected_order,observed_order,points_used,points_at_rounding_level,note
// and one row per quantity (observed_order empty when fewer than two points are above the rounding level).
std::string analytic_order_csv(const std::vector<ObservedOrder>& orders);

// The gnuplot script body (after render_gnuplot's preamble) of the error plot: the data in datablocks,
// one line per quantity whose error at some ratio is above zero, reference slopes 1 and 2.
std::string analytic_error_plot(const std::vector<AnalyticResult>& results);

struct AnalyticFiles {
  std::filesystem::path csv, order_csv;
  std::filesystem::path plot;  // empty when it could not be drawn
};

// Writes the two CSVs and draws the plot into DIR/plots/. A plot that cannot be drawn (no gnuplot, gnuplot
// failing) costs only the plot: "warning: no analytic plot: ..." goes to `warnings` and the CSVs stay.
// std::runtime_error when a CSV cannot be written (it names the file).
AnalyticFiles write_analytic_report(const std::filesystem::path& dir, const std::vector<AnalyticResult>& results,
                                    std::ostream& warnings);

// The results as a text table for a terminal: case, quantity, Δt/Δt_c, expected, measured, error, wall time.
std::string analytic_table(const std::vector<AnalyticResult>& results);

// The observed orders as a text table: quantity, expected order, observed order, points used.
std::string order_table(const std::vector<ObservedOrder>& orders);

}  // namespace debrisbox
