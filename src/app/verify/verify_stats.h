// The arithmetic of `debrisbox verify` (app/verify/verify_command.h): spreads of an ensemble, errors in units of a
// spread, and the criterion a variant (another Δt, a softer Kn) is judged by. Pure functions over numbers.
//
// Why these (DESIGN.md §3c): granular flows are chaotic, so a deviation means something only against the
// spread of the same quantity. Two spreads serve as yardsticks: over generator seeds (different assemblies)
// and over 10^-9 m perturbations of one assembly (chaos alone). A change of Δt perturbs a run much as such a
// nudge does; a single run at another Δt cannot resolve a bias smaller than what chaos alone moves a quantity.
//
// The criterion (within()): every quantity may deviate from the reference run by a third of its seed spread
// (the brief's tolerance); what it deviates beyond that, in units of its perturbation spread, must be no more
// than in the worst of the N perturbed runs of the reference assembly. If the variant acted like one more
// nudge, it would be the worst of N + 1 exchangeable runs with probability 1 / (N + 1), so a variant
// refused is one whose deviation chaos alone rarely produces; a variant whose quantities stay within a third
// of the seed spread (strictly_within()) passes either way.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace debrisbox {

// Of the finite values: the mean (NaN when none), the sample standard deviation with n - 1 (NaN for fewer
// than two) and the median (NaN when none).
double finite_mean(const std::vector<double>& values);
double sample_spread(const std::vector<double>& values);
double finite_median(std::vector<double> values);
std::size_t finite_count(const std::vector<double>& values);

// |value - reference| / spread: 0 when value == reference (whatever the spread), +infinity when the spread is
// 0 and they differ, NaN when any of them is not finite or the spread is negative.
double normalised_error(double value, double reference, double spread);

// The tolerance in seed spreads every quantity has (a third).
inline constexpr double kSeedTolerance = 1.0 / 3.0;

// What a quantity deviates beyond kSeedTolerance seed spreads, in perturbation spreads:
// max(0, |value - reference| - seed_spread / 3) / perturbation_spread (0 / 0 = 0, x / 0 = +infinity; NaN
// when value, reference or seed_spread is not finite).
double chaos_excess(double value, double reference, double seed_spread, double perturbation_spread);

// The largest of `values` and its index: NaN ranks above every number (an error that cannot be computed is
// never taken for a small one); index `values.size()` when empty.
struct Largest {
  double value = 0.0;
  std::size_t index = 0;
};
Largest largest(const std::vector<double>& values);

// The brief's rule: every seed-normalised error finite and <= kSeedTolerance.
bool strictly_within(const std::vector<double>& seed_errors);

// The criterion above: every chaos excess of the variant finite and no larger than `chaos_bound`, the largest
// chaos excess of any perturbed run of the reference.
bool within(const std::vector<double>& variant_excess, double chaos_bound);

}  // namespace debrisbox
