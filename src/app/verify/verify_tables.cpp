#include "app/verify/verify_tables.h"

#include <algorithm>
#include <cmath>

#include "app/sweep/sweep_table.h"
#include "common/format.h"

namespace debrisbox {

namespace {

std::string comment_lines(const std::vector<std::string>& comments) {
  std::string text;
  for (const std::string& c : comments) text += "# " + c + "\n";
  return text;
}

// The index of variant `name` among a study's variants (its verdicts after the reference), or npos.
std::size_t variant_index(const SceneStudy& s, const std::string& name) {
  for (std::size_t k = 1; k + 1 < s.verdicts.size(); ++k) {
    if (s.verdicts[k].name == name) return k - 1;
  }
  return std::string::npos;
}

std::string quantity_row(const SceneStudy& s, const QuantityStats& q, const std::vector<std::string>& variants) {
  std::string line = csv_cell(s.name) + "," + csv_cell(q.name) + "," + table_number(q.reference) + "," +
                     table_number(q.seed_mean) + "," + table_number(q.seed_spread) + "," + std::to_string(q.seed_runs) +
                     "," + table_number(q.perturbation_spread) + "," + std::to_string(q.perturbation_runs) + "," +
                     table_number(q.chaos_error);
  for (const std::string& v : variants) {
    const std::size_t k = variant_index(s, v);
    if (k == std::string::npos || k >= q.values.size()) {
      line += ",,,";
      continue;
    }
    line += "," + table_number(q.values[k]) + "," + table_number(q.seed_errors[k]) + "," +
            table_number(q.perturbation_errors[k]);
  }
  return line;
}

std::string verdict_row(const SceneStudy& s, const VariantVerdict& v, bool median) {
  const auto flag = [&](bool b) { return median ? std::string() : std::string(b ? "1" : "0"); };
  return csv_cell(s.name) + "," + csv_cell(v.name) + "," + table_number(v.dt) + "," + table_number(v.dt_factor) + "," +
         table_number(v.kn_factor) + "," + (v.status ? std::to_string(*v.status) : std::string()) + "," +
         table_number(v.cpu_s) + "," + table_number(v.speedup) + "," + table_number(v.largest_seed_error) + "," +
         csv_cell(v.largest_seed_quantity) + "," + table_number(v.largest_perturbation_error) + "," +
         csv_cell(v.largest_perturbation_quantity) + "," + table_number(v.chaos_excess) + "," +
         table_number(s.chaos_bound) + "," + table_number(v.energy_residual) + "," + table_number(v.max_overlap_ratio) +
         "," + flag(v.within) + "," + flag(v.strictly_within) + "," + csv_cell(v.message);
}

}  // namespace

std::string table_number(double v) {
  if (std::isnan(v)) return "";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  return format_double(v, "%.9g");
}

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
  std::string text = comment_lines(comments);
  text += "scene,quantity,reference,seed_mean,seed_spread,seed_runs,perturbation_spread,perturbation_runs,chaos_error";
  for (const std::string& v : variants) {
    text += "," + csv_cell(v + "_value") + "," + csv_cell(v + "_error_seed") + "," +
            csv_cell(v + "_error_perturbation");
  }
  text += "\n";
  for (const SceneStudy& s : studies) {
    for (const QuantityStats& q : s.quantities) text += quantity_row(s, q, variants) + "\n";
  }
  return text;
}

std::string frontier_csv(const std::vector<std::string>& comments, const std::vector<SceneStudy>& studies) {
  std::string text = comment_lines(comments);
  text += "scene,variant,dt_s,dt_factor,kn_factor,exit_status,cpu_time_s,speedup,largest_error_seed,"
          "largest_error_seed_quantity,largest_error_perturbation,largest_error_perturbation_quantity,chaos_excess,"
          "chaos_bound,energy_residual,max_overlap_ratio,within,strictly_within,message\n";
  for (const SceneStudy& s : studies) {
    for (std::size_t k = 0; k < s.verdicts.size(); ++k) {
      text += verdict_row(s, s.verdicts[k], k + 1 == s.verdicts.size()) + "\n";
    }
  }
  return text;
}

}  // namespace debrisbox
