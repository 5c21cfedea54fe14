#include "app/calibrate/calibrate_targets.h"

#include <cmath>
#include <cstdlib>
#include <limits>
#include <sstream>

namespace debrisbox {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
}

PathReach follow_path(const nlohmann::json& summary, const std::string& dotted_path) {
  PathReach r{&summary, "", true};
  std::istringstream keys(dotted_path);
  for (std::string key; std::getline(keys, key, '.');) {
    const nlohmann::json* next = nullptr;
    if (r.value->is_array()) {  // a key of digits indexes an array
      char* end = nullptr;
      const unsigned long k = std::strtoul(key.c_str(), &end, 10);
      if (!key.empty() && *end == '\0' && k < r.value->size()) next = &(*r.value)[k];
    } else if (r.value->is_object() && r.value->contains(key)) {
      next = &(*r.value)[key];
    }
    if (!next) {
      r.complete = false;
      return r;
    }
    r.value = next;
    r.reached += (r.reached.empty() ? "" : ".") + key;
  }
  return r;
}

double summary_number(const nlohmann::json& summary, const std::string& dotted_path) {
  const PathReach r = follow_path(summary, dotted_path);
  if (!r.complete) return kNaN;
  if (r.value->is_boolean()) return r.value->get<bool>() ? 1.0 : 0.0;
  if (r.value->is_number()) return r.value->get<double>();
  return kNaN;
}

TargetResult seed_statistics(const std::vector<double>& values) {
  TargetResult r;
  double sum = 0.0;
  for (double v : values) {
    if (std::isnan(v)) continue;
    sum += v;
    ++r.runs;
  }
  if (r.runs == 0) {
    r.mean = r.spread = r.miss = kNaN;
    return r;
  }
  r.mean = sum / static_cast<double>(r.runs);
  double ss = 0.0;
  for (double v : values) {
    if (!std::isnan(v)) ss += (v - r.mean) * (v - r.mean);
  }
  r.spread = r.runs > 1 ? std::sqrt(ss / static_cast<double>(r.runs - 1)) : 0.0;
  return r;
}

TargetResult judge(const CalibrationTarget& t, TargetResult r, const TargetResult* other) {
  double excess = kNaN;
  const double band = t.tolerance + r.spread;
  switch (t.kind) {
    case TargetKind::value:
      excess = std::abs(r.mean - t.value) - band;
      break;
    case TargetKind::below:
      excess = r.mean - (t.value + band);
      break;
    case TargetKind::above:
      excess = (t.value - band) - r.mean;
      break;
    case TargetKind::less_than:
      if (other) excess = r.mean - (other->mean + band + other->spread);
      break;
  }
  r.met = excess <= 0.0;  // false for NaN
  r.miss = std::isnan(excess) ? kNaN : std::max(0.0, excess) / t.scale;
  return r;
}

std::vector<TargetResult> judge_all(const CalibrationSpec& spec, const std::vector<std::vector<double>>& values,
                                    std::size_t seeds) {
  std::vector<TargetResult> stats;
  for (const std::vector<double>& v : values) {
    TargetResult r = seed_statistics(v);
    if (r.runs < seeds) r.mean = r.spread = kNaN;  // a seed missing: the point does not have the quantity
    stats.push_back(r);
  }
  std::vector<TargetResult> out;
  for (std::size_t k = 0; k < spec.targets.size(); ++k) {
    const CalibrationTarget& t = spec.targets[k];
    const TargetResult* other = nullptr;
    for (std::size_t j = 0; j < spec.targets.size(); ++j) {
      if (spec.targets[j].name == t.other && t.kind == TargetKind::less_than) other = &stats[j];
    }
    out.push_back(judge(t, stats[k], other));
  }
  return out;
}

double point_loss(const std::vector<TargetResult>& results) {
  double loss = 0.0;
  for (const TargetResult& r : results) loss += r.miss * r.miss;
  return loss;
}

std::size_t targets_met(const std::vector<TargetResult>& results) {
  std::size_t n = 0;
  for (const TargetResult& r : results) n += r.met ? 1 : 0;
  return n;
}

}  // namespace debrisbox
