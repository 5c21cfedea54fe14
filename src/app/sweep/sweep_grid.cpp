#include "app/sweep/sweep_grid.h"

#include <algorithm>

#include "app/chain/chain_overrides.h"
#include "common/scene_error.h"
#include "scene/json_reader.h"

namespace debrisbox {

std::string SweepParameter::label() const { return (scene.empty() ? std::string() : scene + ":") + pointer; }

Override SweepParameter::at(std::size_t value_index) const {
  return Override{pointer, values.at(value_index), scene};
}

std::vector<std::string> split_value_list(const std::string& list) {
  std::vector<std::string> values(1);
  int depth = 0;
  bool in_string = false, escaped = false;
  for (const char c : list) {
    if (in_string) {
      in_string = escaped || c != '"';
      escaped = !escaped && c == '\\';
    } else if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      ++depth;
    } else if ((c == ']' || c == '}') && depth > 0) {
      --depth;
    } else if (c == ',' && depth == 0) {
      values.emplace_back();
      continue;
    }
    values.back() += c;
  }
  return values;
}

SweepParameter parse_sweep_parameter(const std::string& text) {
  const auto eq = text.find('=');
  Override head;
  try {  // the pointer and prefix are checked as a single --set checks them
    head = parse_chain_override(eq == std::string::npos ? text : text.substr(0, eq) + "=");
  } catch (const SceneError& e) {
    throw SceneError("", "--set", e.expected() + " (in a sweep: a list of values, v1,v2,...)", json_quote(text));
  }
  SweepParameter p{head.scene, head.pointer, split_value_list(text.substr(eq + 1))};
  const bool any_empty = std::any_of(p.values.begin(), p.values.end(), [](const std::string& v) { return v.empty(); });
  if (any_empty) {
    throw SceneError("", "--set",
                     "[SCENE:]/json/pointer=v1,v2,... with at least one value and no empty one (commas inside [...], "
                     "{...} and \"...\" belong to the value)",
                     json_quote(text));
  }
  return p;
}

std::vector<SweepParameter> parse_sweep_parameters(const std::vector<std::string>& sets) {
  std::vector<SweepParameter> out;
  for (const std::string& s : sets) {
    SweepParameter p = parse_sweep_parameter(s);
    for (const SweepParameter& q : out) {
      if (q.label() == p.label()) {
        throw SceneError("", "--set", "each value set by one --set only (its list holds every value to try)",
                         json_quote(p.label()) + " twice");
      }
    }
    out.push_back(std::move(p));
  }
  return out;
}

namespace {

std::string folder_name(std::size_t index, std::size_t total) {
  std::string digits = std::to_string(index);
  const std::size_t width = std::max<std::size_t>(3, std::to_string(total > 0 ? total - 1 : 0).size());
  if (digits.size() < width) digits.insert(0, width - digits.size(), '0');
  return "run-" + digits;
}

// The number of points: the grid's, or with `zip` the common length of the lists.
std::size_t point_count(const std::vector<SweepParameter>& parameters, bool zip) {
  std::size_t points = 1;
  if (zip && !parameters.empty()) {
    points = parameters.front().values.size();
    for (const SweepParameter& p : parameters) {
      if (p.values.size() != points) {
        throw SceneError("", "--set", "with --zip, lists of one length (" + std::to_string(points) + " values, as " +
                                          json_quote(parameters.front().label()) + ")",
                         json_quote(p.label()) + " with " + std::to_string(p.values.size()));
      }
    }
    return points;
  }
  for (const SweepParameter& p : parameters) points *= p.values.size();
  return points;
}

}  // namespace

std::vector<SweepRun> sweep_runs(const std::vector<SweepParameter>& parameters, int seeds, bool zip) {
  const std::size_t points = point_count(parameters, zip);
  const std::size_t total = points * static_cast<std::size_t>(std::max(seeds, 1));
  std::vector<SweepRun> runs;
  for (std::size_t point = 0; point < points; ++point) {
    std::vector<std::size_t> values(parameters.size(), point);
    std::size_t rest = point;
    for (std::size_t k = parameters.size(); !zip && k-- > 0;) {  // the last parameter varies fastest
      values[k] = rest % parameters[k].values.size();
      rest /= parameters[k].values.size();
    }
    for (int s = 0; s < std::max(seeds, 1); ++s) {
      const std::size_t index = runs.size();
      runs.push_back(SweepRun{index, folder_name(index, total), point, values, s});
    }
  }
  return runs;
}

std::vector<Override> run_overrides(const std::vector<SweepParameter>& parameters, const SweepRun& run) {
  std::vector<Override> out;
  for (std::size_t k = 0; k < parameters.size(); ++k) out.push_back(parameters[k].at(run.values[k]));
  return out;
}

}  // namespace debrisbox
