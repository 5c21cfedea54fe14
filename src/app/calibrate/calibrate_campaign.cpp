#include "app/calibrate/calibrate_campaign.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>

#include "app/chain/chain_overrides.h"
#include "app/chain/scene_plan.h"
#include "app/exit_status.h"
#include "app/sweep/sweep_command.h"
#include "app/sweep/sweep_table.h"
#include "common/scene_error.h"
#include "io/atomic_file.h"
#include "scene/json_reader.h"

namespace debrisbox {

namespace fs = std::filesystem;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The pointers a parameter sets ("[SCENE:]/pointer").
std::vector<std::string> parameter_pointers(const CalibrationParameter& p) {
  if (!p.is_choice()) return p.pointers;
  std::vector<std::string> out;
  for (const auto& [pointer, value] : p.options.front()) out.push_back(pointer);
  return out;
}

std::string prefix_of(const std::string& pointer) { return parse_chain_override(pointer + "=0").scene; }

// The overrides of `scene` with every parameter at the unit coordinate `u` (the same for all).
std::vector<Override> overrides_at(const CalibrationSpec& spec, const ScenePointers& scene, double u) {
  std::vector<Override> out;
  UnitPoint point(spec.parameters.size(), u);
  for (const std::string& s : point_sets(spec, scene, point)) out.push_back(parse_chain_override(s));
  return out;
}

void check_each_pointer_used(const CalibrationSpec& spec, const std::set<std::string>& all_names) {
  for (std::size_t k = 0; k < spec.parameters.size(); ++k) {
    for (const std::string& pointer : parameter_pointers(spec.parameters[k])) {
      const std::string prefix = prefix_of(pointer);
      if (prefix.empty() || all_names.count(prefix)) continue;
      std::string names;
      for (const std::string& n : all_names) names += (names.empty() ? "" : ", ") + n;
      throw SceneError(spec.file, "/parameters/" + std::to_string(k), "pointers whose SCENE: is a scene of the chains run (" + names + ")",
                       json_quote(pointer));
    }
  }
  for (const auto& [pointer, value] : spec.fixed) {
    const std::string prefix = prefix_of(pointer);
    if (!prefix.empty() && !all_names.count(prefix)) {
      throw SceneError(spec.file, "/fixed", "pointers whose SCENE: is a scene of the chains run", json_quote(pointer));
    }
  }
}

}  // namespace

std::vector<std::string> point_sets(const CalibrationSpec& spec, const ScenePointers& scene, const UnitPoint& u) {
  std::vector<std::string> out;
  for (const auto& [pointer, value] : scene.fixed) out.push_back(pointer + "=" + value);
  for (const auto& [k, pointer] : scene.pointers) {
    for (const auto& [p, value] : spec.parameters[k].sets_at(u[k])) {
      if (p == pointer) out.push_back(pointer + "=" + value);
    }
  }
  return out;
}

std::vector<std::string> sweep_sets(const CalibrationSpec& spec, const ScenePointers& scene,
                                    const std::vector<UnitPoint>& points) {
  std::vector<std::string> out;
  for (const auto& [pointer, value] : scene.fixed) {
    std::string list;
    for (std::size_t p = 0; p < points.size(); ++p) list += (p ? "," : "") + value;
    out.push_back(pointer + "=" + list);
  }
  for (const auto& [k, pointer] : scene.pointers) {
    std::string list;
    for (const UnitPoint& u : points) {
      for (const auto& [p, value] : spec.parameters[k].sets_at(u[k])) {
        if (p == pointer) list += (list.empty() ? "" : ",") + value;
      }
    }
    out.push_back(pointer + "=" + list);
  }
  return out;
}

std::vector<ScenePointers> plan_scenes(const CalibrationSpec& spec) {
  std::vector<ScenePointers> out;
  std::set<std::string> all_names;
  for (std::size_t s = 0; s < spec.scenes.size(); ++s) {
    const std::vector<Scene> chain = load_chain(spec.scenes[s], {});
    const std::vector<std::string> names = chain_names(chain);
    all_names.insert(names.begin(), names.end());
    ScenePointers sp{spec.scenes[s], spec.scene_names[s], {}, {}};
    std::map<std::string, std::string> set_by;  // "scene:pointer" -> parameter
    for (std::size_t k = 0; k < spec.parameters.size(); ++k) {
      for (const std::string& pointer : parameter_pointers(spec.parameters[k])) {
        const std::string prefix = prefix_of(pointer);
        if (!prefix.empty() && std::find(names.begin(), names.end(), prefix) == names.end()) continue;
        const std::string key = (prefix.empty() ? names.front() : prefix) + ":" + parse_chain_override(pointer + "=0").pointer;
        if (set_by.count(key) && set_by[key] != spec.parameters[k].name) {
          throw SceneError(spec.file, "/parameters/" + std::to_string(k), "each value of a scene set by one parameter",
                           json_quote(key) + " set by " + set_by[key] + " too");
        }
        set_by[key] = spec.parameters[k].name;
        sp.pointers.emplace_back(k, pointer);
      }
    }
    for (const auto& [pointer, value] : spec.fixed) {
      const std::string prefix = prefix_of(pointer);
      if (!prefix.empty() && std::find(names.begin(), names.end(), prefix) == names.end()) continue;
      const std::string key = (prefix.empty() ? names.front() : prefix) + ":" + parse_chain_override(pointer + "=0").pointer;
      if (set_by.count(key)) {
        throw SceneError(spec.file, "/fixed", "values no parameter sets", json_quote(key) + " set by " + set_by[key] + " too");
      }
      sp.fixed.emplace_back(pointer, value);
    }
    // The chain takes the parameters at both ends of their ranges (SceneError naming the scene and the path).
    for (double u : {0.0, 1.0}) load_chain(sp.file, overrides_at(spec, sp, u));
    out.push_back(std::move(sp));
  }
  check_each_pointer_used(spec, all_names);
  return out;
}

namespace {

// The values of the targets of `scene` at every point of a round, from its sweep's folder: values[target][point]
// holds one number per seed (NaN for a run that failed or lacks it). Counts the failed runs per point.
void read_scene_round(const CalibrationSpec& spec, const ScenePointers& scene, const fs::path& dir, std::size_t points,
                      bool one_point, std::vector<std::vector<std::vector<double>>>& values,
                      std::vector<std::size_t>& failed) {
  SweepCsvRead table;
  try {
    table = read_sweep_csv(dir / "sweep.csv");
  } catch (const std::exception&) {
    table = {};
  }
  const auto seeds = static_cast<std::size_t>(spec.seeds);
  for (std::size_t p = 0; p < points; ++p) {
    for (std::size_t j = 0; j < seeds; ++j) {
      const std::size_t row = (one_point ? 0 : p) * seeds + j;
      nlohmann::json summary;
      bool done = row < table.rows.size() && table.rows[row].done();
      if (done) {
        try {
          summary = nlohmann::json::parse(read_file(dir / table.rows[row].run / "summary.json"));
        } catch (const std::exception&) {
          done = false;
        }
      }
      if (!done) ++failed[p];
      for (std::size_t t = 0; t < spec.targets.size(); ++t) {
        if (spec.targets[t].scene != scene.name) continue;
        values[t][p].push_back(done ? summary_number(summary, spec.targets[t].path) : kNaN);
      }
    }
  }
}

}  // namespace

std::vector<CampaignPoint> run_round(const CalibrationSpec& spec, const std::vector<ScenePointers>& scenes, int round,
                                     const std::vector<UnitPoint>& points, const RoundSettings& settings,
                                     int& stop_signal, bool& refused) {
  stop_signal = 0;
  refused = false;
  std::vector<std::vector<std::vector<double>>> values(spec.targets.size(),
                                                       std::vector<std::vector<double>>(points.size()));
  std::vector<std::size_t> failed(points.size(), 0);
  for (const ScenePointers& scene : scenes) {
    SweepOptions o;
    o.scene_file = scene.file;
    o.sets = sweep_sets(spec, scene, points);
    o.seeds = spec.seeds;
    o.jobs = settings.jobs;
    o.output_dir = (settings.dir / ("round-" + std::to_string(round)) / scene.name).string();
    o.cache_dir = settings.cache_dir;
    o.quiet = settings.quiet;
    o.no_plots = true;
    o.zip = true;
    o.resume = true;
    const int status = sweep_command(o);
    if (status == kExitBadInput) {
      refused = true;
      return {};
    }
    if (status > 128) {
      stop_signal = status - 128;
      return {};
    }
    read_scene_round(spec, scene, o.output_dir, points.size(), o.sets.empty(), values, failed);
  }
  std::vector<CampaignPoint> out;
  for (std::size_t p = 0; p < points.size(); ++p) {
    CampaignPoint c;
    c.round = round;
    c.index = p;
    c.u = points[p];
    std::vector<std::vector<double>> per_target;
    for (std::size_t t = 0; t < spec.targets.size(); ++t) per_target.push_back(values[t][p]);
    c.results = judge_all(spec, per_target, static_cast<std::size_t>(spec.seeds));
    c.loss = point_loss(c.results);
    c.met = targets_met(c.results);
    c.failed_runs = failed[p];
    out.push_back(std::move(c));
  }
  return out;
}

namespace {

// Where `dotted_path` leaves `summary`: "analysis.deposit has behind_plain, central_length_m, ..." (at most 12 keys).
std::string where_path_ends(const nlohmann::json& summary, const std::string& dotted_path) {
  const PathReach r = follow_path(summary, dotted_path);
  const std::string reached = r.reached.empty() ? "the summary" : r.reached;
  if (!r.value->is_object()) return reached + " is not an object";
  std::string list;
  std::size_t n = 0;
  for (auto it = r.value->begin(); it != r.value->end() && n < 12; ++it, ++n) list += (n ? ", " : "") + it.key();
  return reached + " has " + (list.empty() ? std::string("nothing") : list) + (r.value->size() > 12 ? ", ..." : "");
}

}  // namespace

void check_targets_found(const CalibrationSpec& spec, const fs::path& round_dir) {
  for (std::size_t s = 0; s < spec.scenes.size(); ++s) {
    const fs::path dir = round_dir / spec.scene_names[s];
    SweepCsvRead table;
    try {
      table = read_sweep_csv(dir / "sweep.csv");
    } catch (const std::exception&) {
      continue;
    }
    std::vector<nlohmann::json> summaries;
    for (const SweepRowRead& row : table.rows) {
      if (!row.done()) continue;
      try {
        summaries.push_back(nlohmann::json::parse(read_file(dir / row.run / "summary.json")));
      } catch (const std::exception&) {
      }
    }
    if (summaries.empty()) continue;
    for (std::size_t t = 0; t < spec.targets.size(); ++t) {
      const CalibrationTarget& target = spec.targets[t];
      if (target.scene != spec.scene_names[s]) continue;
      const bool found = std::any_of(summaries.begin(), summaries.end(),
                                     [&](const nlohmann::json& j) { return !std::isnan(summary_number(j, target.path)); });
      if (found) continue;
      throw SceneError(spec.file, "/targets/" + std::to_string(t) + "/path",
                       "a number the summary.json of " + target.scene + "'s runs has",
                       json_quote(target.path) + " in none of the " + std::to_string(summaries.size()) +
                           " runs of the first round (" + where_path_ends(summaries.front(), target.path) + ")");
    }
  }
}

const CampaignPoint* best_point(const std::vector<CampaignPoint>& points) {
  const CampaignPoint* best = nullptr;
  for (const CampaignPoint& p : points) {
    if (!best) {
      best = &p;
      continue;
    }
    const bool more = p.met > best->met;
    const bool as_many = p.met == best->met;
    const bool lower = !std::isnan(p.loss) && (std::isnan(best->loss) || p.loss < best->loss);
    if (more || (as_many && lower)) best = &p;
  }
  return best;
}

}  // namespace debrisbox
