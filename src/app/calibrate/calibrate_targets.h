// How a point of `debrisbox calibrate` does against its targets (app/calibrate/calibrate_spec.h). A target's
// quantity is read from each seed's summary.json; the point's value is their mean, its spread their sample standard
// deviation (0 with one seed). A point meets a target when its mean does within the tolerance widened by the seed
// spread:
//   value v ± tol:      |mean - v| <= tol + spread
//   below b (above b):  mean <= b + tol + spread (mean >= b - tol - spread)
//   less than target o: mean <= mean_o + tol + spread + spread_o
// Its miss is how far the mean lies outside that band, in the target's scale (0 when met); the point's loss, which
// the search weighs points by, is the sum of the squared misses. A quantity a run did not give is a miss of NaN:
// the point meets no target and has no loss.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/calibrate/calibrate_spec.h"

namespace debrisbox {

struct TargetResult {
  double mean = 0.0, spread = 0.0;
  std::size_t runs = 0;  // seeds whose run gave the quantity
  double miss = 0.0;     // in the target's scale; NaN without a value
  bool met = false;
};

// The number at `dotted_path` of a summary.json, keys joined by '.' (a key of digits indexes an array:
// lesson.measured.disks.5.ratio; a boolean reads as 0 or 1); NaN when there is none.
double summary_number(const nlohmann::json& summary, const std::string& dotted_path);

// How far `dotted_path` (as summary_number reads it) reaches into `summary`: the deepest value on it, the keys that
// reached it joined by '.' (empty for the summary itself), and whether the whole path did.
struct PathReach {
  const nlohmann::json* value = nullptr;
  std::string reached;
  bool complete = false;
};
PathReach follow_path(const nlohmann::json& summary, const std::string& dotted_path);

// Mean and spread of `values` (NaN ones left out: runs that failed or lack the quantity, which then make the point
// miss the target).
TargetResult seed_statistics(const std::vector<double>& values);

// `r` (mean and spread filled in) judged against `t`; `other` is the result of t.other for a less_than target.
TargetResult judge(const CalibrationTarget& t, TargetResult r, const TargetResult* other);

// Every target of `spec` judged from per target its seeds' values (in target order).
std::vector<TargetResult> judge_all(const CalibrationSpec& spec, const std::vector<std::vector<double>>& values,
                                    std::size_t seeds);

// The sum of the squared misses; NaN when one is NaN.
double point_loss(const std::vector<TargetResult>& results);

std::size_t targets_met(const std::vector<TargetResult>& results);

}  // namespace debrisbox
