// The two tables of `debrisbox verify` (app/verify/verify_command.h), as text: '#' lines (program version, what was
// run, the criterion, what the columns mean), a header, then the rows.
//
// scenes.csv, one row per scene and headline quantity:
//   scene, quantity, reference (the reference run's value), seed_mean, seed_spread (sample standard
//   deviation over the generator seeds), seed_runs, perturbation_spread (over the reference and its
//   perturbed copies), perturbation_runs, chaos_error (the largest |perturbed - reference| / seed_spread),
//   then per variant V: V_value, V_error_seed (|value - reference| / seed_spread), V_error_perturbation
//   (/ perturbation_spread); a variant a scene does not have, or a run that did not finish, leaves them empty.
// frontier.csv, one row per scene and variant (the reference first, the perturbations' median last):
//   scene, variant, dt_s, dt_factor, kn_factor, exit_status, cpu_time_s, speedup, largest_error_seed,
//   largest_error_seed_quantity, largest_error_perturbation, largest_error_perturbation_quantity,
//   chaos_excess, chaos_bound, energy_residual, max_overlap_ratio, within, strictly_within, message.
// Numbers are %.9g, a NaN "nan", an infinity "inf" (io/table_writer.h).
#pragma once

#include <string>
#include <vector>

#include "app/verify/verify_study.h"

namespace debrisbox {

// Every variant name of `studies`, in order of first appearance (the columns of scenes.csv).
std::vector<std::string> variant_columns(const std::vector<SceneStudy>& studies);

std::string scenes_csv(const std::vector<std::string>& comments, const std::vector<SceneStudy>& studies);
std::string frontier_csv(const std::vector<std::string>& comments, const std::vector<SceneStudy>& studies);

}  // namespace debrisbox
