#include "app/verify/verify_tables.h"

#include <algorithm>

#include "io/table_writer.h"

namespace debrisbox {

namespace {

// The index of variant `name` among a study's variants (its verdicts after the reference), or npos.
std::size_t variant_index(const SceneStudy& s, const std::string& name) {
  for (std::size_t k = 1; k + 1 < s.verdicts.size(); ++k) {
    if (s.verdicts[k].name == name) return k - 1;
  }
  return std::string::npos;
}

TableWriter scenes_table(const std::vector<std::string>& variants) {
  std::vector<TableColumn> c = {text_column("scene"),
                                text_column("quantity"),
                                number_column("reference", "", "%.9g"),
                                number_column("seed_mean", "", "%.9g"),
                                number_column("seed_spread", "", "%.9g"),
                                integer_column("seed_runs"),
                                number_column("perturbation_spread", "", "%.9g"),
                                integer_column("perturbation_runs"),
                                number_column("chaos_error", "1", "%.9g")};
  for (const std::string& v : variants) {
    c.push_back(number_column(v + "_value", "", "%.9g"));
    c.push_back(number_column(v + "_error_seed", "1", "%.9g"));
    c.push_back(number_column(v + "_error_perturbation", "1", "%.9g"));
  }
  return TableWriter(std::move(c));
}

std::vector<TableCell> quantity_row(const SceneStudy& s, const QuantityStats& q,
                                    const std::vector<std::string>& variants) {
  std::vector<TableCell> cells = {s.name,        q.name,      q.reference,           q.seed_mean,
                                  q.seed_spread, q.seed_runs, q.perturbation_spread, q.perturbation_runs,
                                  q.chaos_error};
  for (const std::string& v : variants) {
    const std::size_t k = variant_index(s, v);
    if (k == std::string::npos || k >= q.values.size()) {
      cells.insert(cells.end(), 3, TableCell());
    } else {
      cells.insert(cells.end(), {q.values[k], q.seed_errors[k], q.perturbation_errors[k]});
    }
  }
  return cells;
}

TableWriter frontier_table() {
  return TableWriter(
      {text_column("scene"), text_column("variant"), number_column("dt_s", "s", "%.9g"),
       number_column("dt_factor", "1", "%.9g"), number_column("kn_factor", "1", "%.9g"), integer_column("exit_status"),
       number_column("cpu_time_s", "s", "%.9g"), number_column("speedup", "1", "%.9g"),
       number_column("largest_error_seed", "1", "%.9g"), text_column("largest_error_seed_quantity"),
       number_column("largest_error_perturbation", "1", "%.9g"), text_column("largest_error_perturbation_quantity"),
       number_column("chaos_excess", "1", "%.9g"), number_column("chaos_bound", "1", "%.9g"),
       number_column("energy_residual", "1", "%.9g"), number_column("max_overlap_ratio", "1", "%.9g"),
       integer_column("within"), integer_column("strictly_within"), text_column("message")});
}

// The median of the perturbations (`median`) is no run: it has no verdict.
std::vector<TableCell> verdict_row(const SceneStudy& s, const VariantVerdict& v, bool median) {
  const auto flag = [&](bool b) { return median ? TableCell() : TableCell(b); };
  return {s.name,
          v.name,
          v.dt,
          v.dt_factor,
          v.kn_factor,
          v.status ? TableCell(*v.status) : TableCell(),
          v.cpu_s,
          v.speedup,
          v.largest_seed_error,
          v.largest_seed_quantity,
          v.largest_perturbation_error,
          v.largest_perturbation_quantity,
          v.chaos_excess,
          s.chaos_bound,
          v.energy_residual,
          v.max_overlap_ratio,
          flag(v.within),
          flag(v.strictly_within),
          v.message};
}

}  // namespace

std::vector<std::string> variant_columns(const std::vector<SceneStudy>& studies) {
  std::vector<std::string> names;
  for (const SceneStudy& s : studies) {
    for (std::size_t k = 1; k + 1 < s.verdicts.size(); ++k) {
      if (std::find(names.begin(), names.end(), s.verdicts[k].name) == names.end()) names.push_back(s.verdicts[k].name);
    }
  }
  return names;
}

std::string scenes_csv(const std::vector<std::string>& comments, const std::vector<SceneStudy>& studies) {
  const std::vector<std::string> variants = variant_columns(studies);
  TableText csv(scenes_table(variants));
  for (const SceneStudy& s : studies) {
    for (const QuantityStats& q : s.quantities) csv.add(quantity_row(s, q, variants));
  }
  return csv_comments(comments) + csv.text();
}

std::string frontier_csv(const std::vector<std::string>& comments, const std::vector<SceneStudy>& studies) {
  TableText csv(frontier_table());
  for (const SceneStudy& s : studies) {
    for (std::size_t k = 0; k < s.verdicts.size(); ++k)
      csv.add(verdict_row(s, s.verdicts[k], k + 1 == s.verdicts.size()));
  }
  return csv_comments(comments) + csv.text();
}

}  // namespace debrisbox
