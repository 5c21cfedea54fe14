// The search of `debrisbox calibrate` in the unit cube of its parameters (each parameter's coordinate u in [0, 1],
// app/calibrate/calibrate_spec.h), as sequential Bayesian filtering does it for DEM (GrainLearning: Cheng et al.,
// 2019): a space-filling start, then rounds that draw new points where the likelihood of the targets is high.
//
// - The start: the Halton sequence (bases 2, 3, 5, ...; from its second point), which fills the cube evenly for the
//   few dimensions a calibration has.
// - Likelihood: a point's loss L (the sum of its targets' squared misses, app/calibrate/calibrate_targets.h) gives it
//   the weight exp(-(L - L_min) / (2 T)), the temperature T chosen so that the weights' effective number of points
//   is a third of the points (at least 2): a round concentrates on the best points without collapsing onto one. A
//   point whose runs failed has weight 0.
// - A round: each new point is a weighted point (systematic resampling) moved by a normal step, per coordinate the
//   weighted spread of the points times Silverman's factor (4 / (d + 2))^(1 / (d + 4)) n_eff^(-1 / (d + 4)), at
//   least 0.02, reflected into [0, 1].
// Every draw comes from a counter-based generator seeded by (seed, round), so that a campaign's points are the same
// on any machine, and a continued campaign draws what the uninterrupted one did.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace debrisbox {

using UnitPoint = std::vector<double>;

// `count` points of the Halton sequence in `dims` dimensions, from its point `first` (>= 1).
std::vector<UnitPoint> halton_points(std::size_t count, std::size_t dims, std::size_t first = 1);

// The normalised weights of points with these losses (NaN: a failed point, weight 0); all equal when every loss
// is equal; all 0 when every point failed.
std::vector<double> likelihood_weights(const std::vector<double>& losses);

// The effective number of points of normalised weights, 1 / sum w^2 (0 for no weight).
double effective_points(const std::vector<double>& weights);

// `count` new points drawn around `points` by their weights (above), for round `round` of a search seeded `seed`.
// Without any weight (every point failed) they are drawn uniformly.
std::vector<UnitPoint> draw_round(const std::vector<UnitPoint>& points, const std::vector<double>& weights,
                                  std::size_t count, std::uint64_t seed, int round);

}  // namespace debrisbox
