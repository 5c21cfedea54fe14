// One scene's study of `debrisbox verify` reduced to numbers (app/verify/verify_stats.h has the arithmetic and the
// criterion): per headline quantity the reference value, the seed mean and spread and the perturbation spread;
// per variant its value of each quantity and errors in both spreads; per run its cost; and the advice, the
// largest Δt factor and the softest Kn factor that keep every quantity within the criterion. Pure: made from
// the plan and the runs' records, no files.
#pragma once

#include <cstddef>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "app/verify/verify_plan.h"
#include "app/verify/verify_runs.h"

namespace debrisbox {

struct QuantityStats {
  std::string name;
  double reference = std::numeric_limits<double>::quiet_NaN();
  double seed_mean = std::numeric_limits<double>::quiet_NaN();
  double seed_spread = std::numeric_limits<double>::quiet_NaN();
  std::size_t seed_runs = 0;
  // Over the reference and its perturbed copies (the reference is one draw of the same assembly too).
  double perturbation_spread = std::numeric_limits<double>::quiet_NaN();
  std::size_t perturbation_runs = 0;
  // The largest |perturbed - reference| / seed spread: how far chaos alone moved it.
  double chaos_error = std::numeric_limits<double>::quiet_NaN();
  std::vector<double> values, seed_errors, perturbation_errors;  // per variant (plan order)
};

// One row of frontier.csv: the reference, a variant, or the perturbations' median.
struct VariantVerdict {
  std::string name;
  double dt = 0.0, dt_factor = 1.0, kn_factor = 1.0;
  bool other_scheme = false;  // a variant under the velocity scheme the scene does not use: not in the advice
  std::optional<int> status;
  std::string message;
  double cpu_s = std::numeric_limits<double>::quiet_NaN();
  double speedup = std::numeric_limits<double>::quiet_NaN();  // the reference's CPU time / this one's
  double largest_seed_error = std::numeric_limits<double>::quiet_NaN();
  std::string largest_seed_quantity;
  double largest_perturbation_error = std::numeric_limits<double>::quiet_NaN();
  std::string largest_perturbation_quantity;
  double chaos_excess = std::numeric_limits<double>::quiet_NaN();  // the largest over the quantities
  double energy_residual = std::numeric_limits<double>::quiet_NaN();
  double max_overlap_ratio = std::numeric_limits<double>::quiet_NaN();
  bool within = false;          // the criterion (verify_stats.h)
  bool strictly_within = false; // every quantity within a third of its seed spread
};

struct SceneAdvice {
  double dt_factor = 1.0, dt = 0.0, dt_speedup = 1.0;          // the largest Δt within the criterion
  double kn_factor = 1.0, kn_dt = 0.0, kn_speedup = 1.0;       // the softest Kn within it (and its Δt)
  double strict_dt_factor = 1.0, strict_kn_factor = 1.0;       // the same by the strict rule
};

struct SceneStudy {
  std::string name, file;
  double dt = 0.0, allowed_dt = 0.0;
  std::size_t seeds = 0, perturbations = 0;
  double chaos_bound = std::numeric_limits<double>::quiet_NaN();  // the largest chaos excess of a perturbed run
  double reference_cpu_s = std::numeric_limits<double>::quiet_NaN();  // median over the runs at the reference
  std::vector<QuantityStats> quantities;
  // The reference first, then the variants (plan order), then "perturbation_median" (each number the median
  // over the perturbed runs: what chaos alone does).
  std::vector<VariantVerdict> verdicts;
  SceneAdvice advice;
  bool perturbations_had_no_effect = false;  // every perturbed run equal to the reference in every quantity
};

SceneStudy study_scene(const SceneStudyPlan& plan, const SceneRuns& runs);

// The advice from the verdicts: the largest Δt factor above 1 such that it and every smaller factor above 1
// meet the criterion (1 when none does), and the softest Kn factor below 1 such that it and every stiffer one
// do; the same by the strict rule.
SceneAdvice advise(const std::vector<VariantVerdict>& verdicts, double reference_dt);

}  // namespace debrisbox
