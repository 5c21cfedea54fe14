#include "app/verify/analytic/analytic_report.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>
#include <cstdio>
#include <ostream>
#include <stdexcept>

#include "common/format.h"
#include "io/atomic_file.h"
#include "io/table_writer.h"
#include "version.h"

namespace debrisbox {

namespace {

using gnuplot::number;
using gnuplot::quote;

std::string provenance(const std::string& what) {
  return "# debrisbox " + std::string(kVersion) + ", debrisbox verify: " + what + "\n";
}

// The distinct quantities with their scheme, in the order they first appear.
using SchemeQuantity = std::pair<std::string, std::string>;
std::vector<SchemeQuantity> quantities(const std::vector<AnalyticResult>& results) {
  std::vector<SchemeQuantity> out;
  for (const AnalyticResult& r : results) {
    const SchemeQuantity q{r.scheme, r.quantity};
    if (std::find(out.begin(), out.end(), q) == out.end()) out.push_back(q);
  }
  return out;
}

std::string padded(const std::string& s, std::size_t width) {
  return s.size() >= width ? s : s + std::string(width - s.size(), ' ');
}

}  // namespace

std::string analytic_csv(const std::vector<AnalyticResult>& results) {
  std::string s = provenance("the analytic cases against their closed forms, across dt/dt_c");
  s += "# scheme: where the velocity-dependent terms take the velocity at the step (semi_implicit: each contact's "
       "own spring-dashpot at the mean velocity over the step, lagged: v(t - dt/2)); case: the scene; quantity: what is measured; closed_form: "
       "the formula of `expected` (its text); dt_ratio: dt / dt_c, dt_c the scene's critical step "
       "2 sqrt(m_min/K_max)(sqrt(1 + zeta^2) - zeta), the same for both schemes; dt_s: the step, s\n";
  s += "# expected: the closed form's value; measured: the simulation's (SI units of the quantity); error: "
       "|measured - expected| / |expected|; wall_time_s: wall time of the case's run (shared by its quantities)\n";
  TableText csv(TableWriter({text_column("scheme"), text_column("case"), text_column("quantity"), text_column("closed_form"),
                             number_column("dt_ratio", "1", "%.9g"), number_column("dt_s", "s", "%.9g"),
                             number_column("expected", "", "%.9g"), number_column("measured", "", "%.9g"),
                             number_column("error", "1", "%.9g"), number_column("wall_time_s", "s", "%.9g")}));
  for (const AnalyticResult& r : results) {
    csv.add({r.scheme, r.case_name, r.quantity, r.closed_form, r.dt_ratio, r.dt, r.expected, r.measured, r.error,
             r.wall_s});
  }
  return s + csv.text();
}

std::string analytic_order_csv(const std::vector<ObservedOrder>& orders) {
  std::string s = provenance("observed order of convergence of each analytic quantity");
  s += "# observed_order: least-squares slope of log(error) against log(dt) over the points with error >= " +
       format_double(kRoundingLevel, "%g") + " (below it the error is rounding, not dt); expected_order: what the "
       "dashpots, Coulomb slip and drag shape converges at the scheme's order (2 semi_implicit, 1 lagged), 0 where every "
       "force is constant and the step is exact at any dt (no order exists)\n";
  s += "# note: what the errors do across the ratios when the expected order alone does not say it\n";
  TableText csv(TableWriter({text_column("scheme"), text_column("quantity"), integer_column("expected_order"),
                             number_column("observed_order", "1", "%.4f"), integer_column("points_used"),
                             integer_column("points_at_rounding_level"), text_column("note")}));
  for (const ObservedOrder& o : orders) {
    csv.add({o.scheme, o.quantity, o.expected_order, o.order, o.points, o.rounding, o.note});
  }
  return s + csv.text();
}

std::string analytic_error_plot(const std::vector<AnalyticResult>& results) {
  std::string blocks, plot;
  double x0 = INFINITY, x1 = -INFINITY;
  for (const AnalyticResult& r : results) {
    x0 = std::min(x0, r.dt_ratio);
    x1 = std::max(x1, r.dt_ratio);
  }
  if (!std::isfinite(x0)) x0 = x1 = 0.01;
  double log_sum = 0.0;
  int anchors = 0, lines = 0;
  std::map<std::string, std::size_t> lines_of_scheme;
  for (const auto& [scheme, q] : quantities(results)) {
    std::string data;
    int order = 0;
    for (const AnalyticResult& r : results) {
      if (r.quantity != q || r.scheme != scheme) continue;
      order = r.expected_order;
      if (!(r.error > 0.0) || !std::isfinite(r.error)) continue;  // a log axis has no place for 0
      data += number(r.dt_ratio) + "," + number(r.error) + "\n";
      if (order > 0 && r.dt_ratio == x0) {
        log_sum += std::log(r.error);
        ++anchors;
      }
    }
    if (data.empty()) continue;
    const std::string n = std::to_string(++lines);
    blocks += "$q" + n + " << EOD\n# dt/dt_c, error\n" + data + "EOD\n";
    // Each scheme's quantities in the same colours and points, the lagged ones dashed.
    const std::string title = scheme + ": " + q + (order == 0 ? " (exact at any dt)" : "");
    const int style = static_cast<int>(lines_of_scheme[scheme]++);
    plot += std::string(lines > 1 ? ", \\\n     " : "") + "$q" + n + " using 1:2 with linespoints lc " +
            std::to_string(style % 8 + 1) + " pt " + std::to_string(style / 8 * 2 + 5) + " lw 1.5 dt " +
            (scheme == "lagged" ? "2" : "1") + " title " + quote(title);
  }
  // The reference slopes pass through the geometric mean of the converging quantities' errors at the finest step.
  const double y0 = anchors > 0 ? std::exp(log_sum / anchors) : 1e-3;
  std::string b = blocks;
  b += "set logscale xy\nset format y '%.0e'\nset xlabel 'dt / dt_c'\nset ylabel 'relative error'\n";
  b += "set title 'Analytic cases: error against the closed form'\n";
  b += "set key outside right top Left reverse font ',8'\n";
  b += "set xrange [" + number(x0 / 1.15) + ":" + number(x1 * 1.15) + "]\n";
  b += "x0 = " + number(x0) + "\ny0 = " + number(y0) + "\n";
  b += "plot " + (plot.empty() ? std::string() : plot + ", \\\n     ") +
       "y0 * (x / x0) with lines lc rgb 'black' dt 2 lw 2 title 'slope 1', \\\n"
       "     y0 * (x / x0)**2 with lines lc rgb 'gray40' dt 4 lw 2 title 'slope 2', \\\n"
       "     " + number(kRoundingLevel) + " with lines lc rgb 'gray70' dt 3 lw 2 title " +
       quote("rounding level (" + format_double(kRoundingLevel, "%g") + "): below it, no order is fitted") + "\n";
  return b;
}

AnalyticFiles write_analytic_report(const std::filesystem::path& dir, const std::vector<AnalyticResult>& results,
                                    std::ostream& warnings) {
  AnalyticFiles files;
  files.csv = dir / "analytic.csv";
  files.order_csv = dir / "analytic_order.csv";
  write_file_atomically(files.csv, analytic_csv(results));
  write_file_atomically(files.order_csv, analytic_order_csv(observed_orders(results)));
  try {
    files.plot = render_gnuplot((dir / "plots").string(), "analytic_error", analytic_error_plot(results), 1400, 800).png;
  } catch (const std::exception& e) {
    warnings << "warning: no analytic plot: " << e.what() << "\n";
  }
  return files;
}

std::string analytic_table(const std::vector<AnalyticResult>& results) {
  std::size_t width = 8;
  for (const AnalyticResult& r : results) width = std::max(width, r.quantity.size());
  std::string s = "scheme     " + padded("quantity", width) + "  dt/dt_c      expected      measured     error   wall s\n";
  char line[256];
  for (const AnalyticResult& r : results) {
    std::snprintf(line, sizeof line, "  %7.3g  %12.6g  %12.6g  %8.2e  %7.3f\n", r.dt_ratio, r.expected, r.measured, r.error,
                  r.wall_s);
    s += padded(r.scheme, 11) + padded(r.quantity, width) + line;
  }
  return s;
}

std::string order_table(const std::vector<ObservedOrder>& orders) {
  std::size_t width = 8;
  for (const ObservedOrder& o : orders) width = std::max(width, o.quantity.size());
  std::string s = "scheme     " + padded("quantity", width) + "  expected  observed  points used\n";
  char line[128];
  for (const ObservedOrder& o : orders) {
    const std::string observed = std::isfinite(o.order) ? format_double(o.order, "%.2f") : std::string("-");
    std::snprintf(line, sizeof line, "  %8s  %8s  %d of %d", o.expected_order ? std::to_string(o.expected_order).c_str() : "none",
                  observed.c_str(), static_cast<int>(o.points), static_cast<int>(o.points + o.rounding));
    s += padded(o.scheme, 11) + padded(o.quantity, width) + line + (o.rounding ? " (" + std::to_string(o.rounding) + " at rounding level)" : "") + "\n";
    // The notes of converging quantities (the others all say that every force is constant).
    if (o.expected_order > 0 && !o.note.empty()) s += "    " + o.note + "\n";
  }
  return s;
}

}  // namespace debrisbox
