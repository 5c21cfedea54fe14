#include "app/verify/verify_advice.h"

#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "app/verify/verify_stats.h"
#include "common/format.h"

namespace debrisbox {

namespace {

using nlohmann::json;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// NaN and the infinities are not JSON: null.
json number(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

double number_of(const json& j, const char* key) {
  const auto it = j.find(key);
  return it != j.end() && it->is_number() ? it->get<double>() : kNaN;
}

json variant_json(const VariantSummary& v) {
  return {{"name", v.name},
          {"dt_s", number(v.dt)},
          {"dt_factor", number(v.dt_factor)},
          {"kn_factor", number(v.kn_factor)},
          {"exit_status", v.status ? json(*v.status) : json(nullptr)},
          {"cpu_time_s", number(v.cpu_s)},
          {"speedup", number(v.speedup)},
          {"largest_error_seed", number(v.largest_seed_error)},
          {"largest_error_seed_quantity", v.largest_seed_quantity},
          {"energy_residual", number(v.energy_residual)},
          {"max_overlap_ratio", number(v.max_overlap_ratio)},
          {"within", v.within},
          {"strictly_within", v.strictly_within}};
}

VariantSummary variant_of(const json& j) {
  VariantSummary v;
  v.name = j.at("name").get<std::string>();
  v.dt = number_of(j, "dt_s");
  v.dt_factor = number_of(j, "dt_factor");
  v.kn_factor = number_of(j, "kn_factor");
  if (j.contains("exit_status") && j["exit_status"].is_number_integer()) v.status = j["exit_status"].get<int>();
  v.cpu_s = number_of(j, "cpu_time_s");
  v.speedup = number_of(j, "speedup");
  v.largest_seed_error = number_of(j, "largest_error_seed");
  v.largest_seed_quantity = j.value("largest_error_seed_quantity", "");
  v.energy_residual = number_of(j, "energy_residual");
  v.max_overlap_ratio = number_of(j, "max_overlap_ratio");
  v.within = j.value("within", false);
  v.strictly_within = j.value("strictly_within", false);
  return v;
}

json advice_json(const SceneAdvice& a) {
  return {{"dt_factor", number(a.dt_factor)},   {"dt_s", number(a.dt)},
          {"dt_speedup", number(a.dt_speedup)}, {"kn_factor", number(a.kn_factor)},
          {"kn_dt_s", number(a.kn_dt)},         {"kn_speedup", number(a.kn_speedup)},
          {"strict_dt_factor", number(a.strict_dt_factor)}, {"strict_kn_factor", number(a.strict_kn_factor)}};
}

SceneAdvice advice_of(const json& j) {
  SceneAdvice a;
  a.dt_factor = number_of(j, "dt_factor");
  a.dt = number_of(j, "dt_s");
  a.dt_speedup = number_of(j, "dt_speedup");
  a.kn_factor = number_of(j, "kn_factor");
  a.kn_dt = number_of(j, "kn_dt_s");
  a.kn_speedup = number_of(j, "kn_speedup");
  a.strict_dt_factor = number_of(j, "strict_dt_factor");
  a.strict_kn_factor = number_of(j, "strict_kn_factor");
  return a;
}

json family_json(const FamilyAdvice& f) {
  json variants = json::array();
  for (const VariantSummary& v : f.variants) variants.push_back(variant_json(v));
  return {{"name", f.name},
          {"file", f.file},
          {"reference_dt_s", number(f.dt)},
          {"allowed_dt_s", number(f.allowed_dt)},
          {"seeds", f.seeds},
          {"perturbations", f.perturbations},
          {"advice", advice_json(f.advice)},
          {"variants", variants}};
}

FamilyAdvice family_of(const json& j) {
  FamilyAdvice f;
  f.name = j.at("name").get<std::string>();
  f.file = j.value("file", "");
  f.dt = number_of(j, "reference_dt_s");
  f.allowed_dt = number_of(j, "allowed_dt_s");
  f.seeds = j.value("seeds", std::size_t{0});
  f.perturbations = j.value("perturbations", std::size_t{0});
  f.advice = advice_of(j.at("advice"));
  for (const json& v : j.value("variants", json::array())) f.variants.push_back(variant_of(v));
  return f;
}

std::string speedup_text(double s) { return std::isfinite(s) ? format_double(s, "%.2g") + "x" : "an unmeasured"; }

// What the softer Kn costs in overlap: ", largest overlap X of the smaller radius (reference Y)".
std::string overlap_cost(const FamilyAdvice& f, double kn_factor) {
  const VariantSummary *ref = nullptr, *soft = nullptr;
  for (const VariantSummary& v : f.variants) {
    if (v.name == "reference") ref = &v;
    if (v.kn_factor == kn_factor && v.name != "reference") soft = &v;
  }
  if (!ref || !soft || !std::isfinite(soft->max_overlap_ratio)) return "";
  return ", largest overlap " + format_double(soft->max_overlap_ratio, "%.2g") + " of the smaller radius (reference " +
         format_double(ref->max_overlap_ratio, "%.2g") + ")";
}

}  // namespace

std::string criterion_text() {
  return "every headline quantity within a third of its seed spread of the reference run's value or, where chaos "
         "alone moves it further, by no more (beyond that third, in perturbation spreads) than the worst of the "
         "perturbed runs of the reference assembly; a factor counts only when every factor between it and 1 "
         "passes too";
}

FamilyAdvice family_advice(const SceneStudy& s) {
  FamilyAdvice f;
  f.name = s.name;
  f.file = s.file;
  f.dt = s.dt;
  f.allowed_dt = s.allowed_dt;
  f.seeds = s.seeds;
  f.perturbations = s.perturbations;
  f.advice = s.advice;
  for (std::size_t k = 0; k + 1 < s.verdicts.size(); ++k) {
    const VariantVerdict& v = s.verdicts[k];
    f.variants.push_back(VariantSummary{v.name, v.dt, v.dt_factor, v.kn_factor, v.status, v.cpu_s, v.speedup,
                                        v.largest_seed_error, v.largest_seed_quantity, v.energy_residual,
                                        v.max_overlap_ratio, v.within, v.strictly_within});
  }
  return f;
}

std::string verify_json(const VerifyResult& r) {
  json families = json::array();
  for (const FamilyAdvice& f : r.families) families.push_back(family_json(f));
  const json j = {{"program", "debrisbox"},         {"version", r.version},     {"mode", r.mode},
                  {"perturbation_m", number(r.displacement)}, {"criterion", r.criterion}, {"families", families}};
  return j.dump(2) + "\n";
}

VerifyResult parse_verify_json(const std::string& text, const std::string& source) {
  try {
    const json j = json::parse(text);
    VerifyResult r;
    r.version = j.at("version").get<std::string>();
    r.mode = j.value("mode", "");
    r.displacement = number_of(j, "perturbation_m");
    r.criterion = j.value("criterion", "");
    for (const json& f : j.at("families")) r.families.push_back(family_of(f));
    return r;
  } catch (const json::exception& e) {
    throw std::runtime_error(source + ": not a verify.json of debrisbox verify (" + e.what() + ")");
  }
}

const FamilyAdvice* find_family(const VerifyResult& r, const std::string& scene_name) {
  const FamilyAdvice* best = nullptr;
  for (const FamilyAdvice& f : r.families) {
    if (f.name.empty() || scene_name.rfind(f.name, 0) != 0) continue;
    if (!best || f.name.size() > best->name.size()) best = &f;
  }
  return best;
}

std::vector<std::string> advice_lines(const VerifyResult& r, const FamilyAdvice& f) {
  const SceneAdvice& a = f.advice;
  std::vector<std::string> lines;
  lines.push_back("verify (debrisbox " + r.version + ", " + r.mode + ", " + std::to_string(f.seeds) + " seeds, " +
                  std::to_string(f.perturbations) + " perturbations of " + format_double(r.displacement, "%.3g") +
                  " m) for the " + f.name + " family, reference dt " + format_double(f.dt, "%.4g") + " s:");
  if (a.dt_factor > 1.0) {
    lines.push_back("  dt up to " + format_double(a.dt_factor, "%.3g") + " x (" + format_double(a.dt, "%.4g") +
                    " s) keeps every headline quantity within the criterion, " + speedup_text(a.dt_speedup) +
                    " faster");
  } else {
    lines.push_back("  no larger dt kept every headline quantity within the criterion: keep " +
                    format_double(f.dt, "%.4g") + " s");
  }
  if (a.kn_factor < 1.0) {
    lines.push_back("  Kn down to " + format_double(a.kn_factor, "%.3g") + " x (with dt " +
                    format_double(a.kn_dt, "%.4g") + " s) keeps every headline quantity within the criterion, " +
                    speedup_text(a.kn_speedup) + " faster" + overlap_cost(f, a.kn_factor));
  } else {
    lines.push_back("  no softer Kn kept every headline quantity within the criterion");
  }
  lines.push_back("  by the strict rule (every quantity within a third of its seed spread): dt up to " +
                  format_double(a.strict_dt_factor, "%.3g") + " x, Kn down to " +
                  format_double(a.strict_kn_factor, "%.3g") + " x");
  lines.push_back("  criterion: " + r.criterion);
  return lines;
}

}  // namespace debrisbox
