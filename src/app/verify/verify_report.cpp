#include "app/verify/verify_report.h"

#include <cmath>
#include <cstdio>

#include "common/format.h"

namespace debrisbox {

namespace {

// A number in the report's columns: "-" when there is none, "inf" for an error over a spread of zero.
std::string cell(double v, const char* format = "%.4g") {
  return std::isinf(v) ? "inf" : format_finite_or(v, format, "-");
}

std::string padded(const std::string& s, std::size_t width) {
  return s.size() >= width ? s + " " : s + std::string(width - s.size(), ' ');
}

std::string quantity_lines(const SceneStudy& s) {
  std::string t = "  " + padded("quantity", 34) + padded("reference", 12) + padded("seed mean", 12) +
                  padded("seed spread", 12) + "perturbation spread\n";
  for (const QuantityStats& q : s.quantities) {
    t += "  " + padded(q.name, 34) + padded(cell(q.reference), 12) + padded(cell(q.seed_mean), 12) +
         padded(cell(q.seed_spread), 12) + cell(q.perturbation_spread) + "\n";
  }
  return t;
}

std::string verdict_line(const VariantVerdict& v, bool median) {
  const std::string error = cell(v.largest_seed_error, "%.2f") +
                            (v.largest_seed_quantity.empty() ? std::string() : " (" + v.largest_seed_quantity + ")");
  const std::string status = v.status ? (*v.status == 0 ? "" : "exit " + std::to_string(*v.status)) : "";
  const std::string strict = v.strictly_within ? " (strict: yes)" : "";
  const std::string within = median ? "" : (v.within ? "yes" : "no") + strict;
  return "  " + padded(v.name, 21) + padded(cell(v.dt), 11) + padded(cell(v.kn_factor, "%.3g"), 6) +
         padded(cell(v.cpu_s, "%.3g"), 9) + padded(cell(v.speedup, "%.2f"), 9) + padded(error, 44) +
         padded(cell(v.energy_residual, "%.2g"), 10) + padded(cell(v.max_overlap_ratio, "%.3g"), 9) +
         (status.empty() ? within : status) + "\n";
}

}  // namespace

std::string scene_report(const SceneStudy& s, const VerifyResult& r) {
  std::string t = "scene " + s.name + " (" + s.file + "): " + std::to_string(s.seeds) + " seeds, " +
                  std::to_string(s.perturbations) + " perturbations of " + format_double(r.displacement, "%.3g") +
                  " m; dt " + format_double(s.dt, "%.4g") + " s, allowed up to " + format_double(s.allowed_dt, "%.4g") +
                  " s\n";
  t += quantity_lines(s);
  t += "  " + padded("variant", 21) + padded("dt (s)", 11) + padded("Kn x", 6) + padded("cpu (s)", 9) +
       padded("speed-up", 9) + padded("largest error, seed spreads (quantity)", 44) + padded("residual", 10) +
       padded("overlap", 9) + "within\n";
  for (std::size_t k = 0; k < s.verdicts.size(); ++k) t += verdict_line(s.verdicts[k], k + 1 == s.verdicts.size());
  if (s.perturbations_had_no_effect) {
    t += "  warning: every perturbed run equals the reference in every quantity: the perturbation had no effect "
         "(a scene with /start needs the perturbation applied to the state it takes over)\n";
  }
  for (const FamilyAdvice& f : r.families) {
    if (f.name != s.name) continue;
    for (const std::string& line : advice_lines(r, f)) t += "  " + line + "\n";
  }
  return t;
}

}  // namespace debrisbox
