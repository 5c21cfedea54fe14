#include "app/calibrate/calibrate_spec.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <set>

#include <nlohmann/json.hpp>

#include "app/chain/chain_overrides.h"
#include "common/scene_error.h"
#include "io/atomic_file.h"
#include "scene/json_reader.h"

namespace debrisbox {

namespace fs = std::filesystem;

double CalibrationParameter::number_at(double u) const {
  u = std::clamp(u, 0.0, 1.0);
  if (log) return std::exp(std::log(lo) + u * (std::log(hi) - std::log(lo)));
  return lo + u * (hi - lo);
}

std::size_t CalibrationParameter::option_at(double u) const {
  const std::size_t n = option_names.size();
  const auto k = static_cast<std::size_t>(std::floor(std::clamp(u, 0.0, 1.0) * static_cast<double>(n)));
  return std::min(k, n - 1);
}

std::string CalibrationParameter::text_at(double u) const {
  if (is_choice()) return option_names[option_at(u)];
  char text[64];
  std::snprintf(text, sizeof text, "%.9g", number_at(u));
  return text;
}

std::vector<std::pair<std::string, std::string>> CalibrationParameter::sets_at(double u) const {
  if (is_choice()) return options[option_at(u)];
  char text[64];
  std::snprintf(text, sizeof text, "%.17g", number_at(u));
  std::vector<std::pair<std::string, std::string>> out;
  for (const std::string& p : pointers) out.emplace_back(p, text);
  return out;
}

std::string CalibrationTarget::describe() const {
  char text[160];
  switch (kind) {
    case TargetKind::value:
      std::snprintf(text, sizeof text, "= %.6g ± %.3g", value, tolerance);
      break;
    case TargetKind::below:
      std::snprintf(text, sizeof text, "< %.6g", value + tolerance);
      break;
    case TargetKind::above:
      std::snprintf(text, sizeof text, "> %.6g", value - tolerance);
      break;
    case TargetKind::less_than:
      std::snprintf(text, sizeof text, "< target %s", other.c_str());
      break;
  }
  return text;
}

namespace {

// A pointer as --set names one, "[SCENE:]/json/pointer"; SceneError at `path` of `file` otherwise.
void check_pointer(const std::string& text, const std::string& file, const std::string& path) {
  try {
    parse_chain_override(text + "=0");  // its own check of the prefix and the pointer
  } catch (const SceneError&) {
    throw SceneError(file, path, "a pointer as --set names one, [SCENE:]/json/pointer", json_quote(text));
  }
}

std::string checked_pointer(const JsonReader& r) {
  const std::string text = r.as_string(true);
  check_pointer(text, r.file(), r.path());
  return text;
}

CalibrationParameter read_range(const JsonReader& p, CalibrationParameter c) {
  for (const JsonReader& s : p.array("set", 1, "the pointers this parameter sets")) c.pointers.push_back(checked_pointer(s));
  const std::vector<JsonReader> range = p.array("range", 2, "[lo, hi]");
  if (range.size() != 2) throw SceneError(p.file(), p.key_path("range"), "[lo, hi]", std::to_string(range.size()) + " values");
  c.lo = range[0].as_number(NumberRule::any());
  c.hi = range[1].as_number(NumberRule::greater_than(c.lo, "lo"));
  const std::string scale = p.string_or("scale", "linear");
  if (scale != "linear" && scale != "log") throw SceneError(p.file(), p.key_path("scale"), "\"linear\" or \"log\"", json_quote(scale));
  c.log = scale == "log";
  if (c.log && !(c.lo > 0.0)) throw SceneError(p.file(), p.key_path("range") + "/0", "a number > 0 for a log range", format_number(c.lo));
  return c;
}

CalibrationParameter read_choice(const JsonReader& p, CalibrationParameter c) {
  const JsonReader choice = p.child("choice");
  if (!choice.value().is_object() || choice.value().size() < 2) {
    throw SceneError(p.file(), choice.path(), "an object of at least two options, each {\"[SCENE:]/pointer\": value, ...}",
                     choice.value().dump());
  }
  std::vector<std::string> first;
  for (const auto& [name, option] : choice.value().items()) {
    const std::string at = choice.key_path(name);
    if (!option.is_object()) throw SceneError(p.file(), at, "an object {\"[SCENE:]/pointer\": value, ...}", option.dump());
    std::vector<std::pair<std::string, std::string>> sets;
    std::vector<std::string> names;
    for (const auto& [pointer, value] : option.items()) {
      check_pointer(pointer, p.file(), at);
      sets.emplace_back(pointer, value.dump());
      names.push_back(pointer);
    }
    if (c.options.empty()) first = names;
    if (names != first) {
      throw SceneError(p.file(), at, "the pointers every option of the choice sets (" + std::to_string(first.size()) +
                                         ", as its first option)", "others");
    }
    c.option_names.push_back(name);
    c.options.push_back(std::move(sets));
  }
  return c;
}

CalibrationParameter read_parameter(JsonReader p) {
  p.expect_object({"name", "set", "range", "scale", "choice"}, "a parameter");
  CalibrationParameter c;
  c.name = p.string("name", true);
  if (p.has("choice") == (p.has("range") || p.has("set"))) {
    throw SceneError(p.file(), p.path(), "either \"set\" with \"range\", or \"choice\"", p.value().dump().substr(0, 200));
  }
  return p.has("choice") ? read_choice(p, c) : read_range(p, c);
}

CalibrationTarget read_target(JsonReader t, const CalibrationSpec& spec) {
  t.expect_object({"name", "scene", "path", "value", "tolerance", "below", "above", "sign", "less_than", "scale"}, "a target");
  CalibrationTarget c;
  c.name = t.string("name", true);
  c.path = t.string("path", true);
  if (spec.scene_names.size() == 1 && !t.has("scene")) {
    c.scene = spec.scene_names.front();
  } else {
    c.scene = t.string("scene", true);
    if (std::find(spec.scene_names.begin(), spec.scene_names.end(), c.scene) == spec.scene_names.end()) {
      std::string names;
      for (const std::string& n : spec.scene_names) names += (names.empty() ? "" : ", ") + n;
      throw SceneError(t.file(), t.key_path("scene"), "one of the spec's scenes (" + names + ")", json_quote(c.scene));
    }
  }
  int kinds = 0;
  for (const char* k : {"value", "below", "above", "sign", "less_than"}) kinds += t.has(k) ? 1 : 0;
  if (kinds != 1) {
    throw SceneError(t.file(), t.path(), "exactly one of \"value\", \"below\", \"above\", \"sign\", \"less_than\"",
                     std::to_string(kinds));
  }
  c.tolerance = t.number_or("tolerance", 0.0, NumberRule::non_negative());
  if (t.has("value")) {
    c.kind = TargetKind::value;
    c.value = t.number("value", NumberRule::any());
  } else if (t.has("below") || t.has("above")) {
    c.kind = t.has("below") ? TargetKind::below : TargetKind::above;
    c.value = t.number(t.has("below") ? "below" : "above", NumberRule::any());
  } else if (t.has("sign")) {
    const std::string sign = t.string("sign");
    if (sign != "negative" && sign != "positive") throw SceneError(t.file(), t.key_path("sign"), "\"negative\" or \"positive\"", json_quote(sign));
    c.kind = sign == "negative" ? TargetKind::below : TargetKind::above;
  } else {
    c.kind = TargetKind::less_than;
    c.other = t.string("less_than", true);
  }
  const double fallback = c.tolerance > 0.0 ? c.tolerance : std::abs(c.value) > 0.0 ? std::abs(c.value) : 1.0;
  c.scale = t.number_or("scale", fallback, NumberRule::positive());
  return c;
}

void read_search(const JsonReader& root, CalibrationSpec& s) {
  const JsonReader search = root.object_or_empty("search", {"start", "rounds", "per_round", "seed"}, "the search");
  s.start = static_cast<int>(search.integer_or("start", s.start, IntRule::int_at_least(2)));
  s.rounds = static_cast<int>(search.integer_or("rounds", s.rounds, IntRule::int_at_least(0)));
  s.per_round = static_cast<int>(search.integer_or("per_round", s.per_round, IntRule::int_at_least(1)));
  s.seed = search.uint64_or("seed", s.seed);
}

template <class T>
void check_unique_names(const std::vector<T>& items, const std::string& file, const char* what) {
  std::set<std::string> seen;
  for (std::size_t k = 0; k < items.size(); ++k) {
    if (!seen.insert(items[k].name).second) {
      throw SceneError(file, std::string("/") + what + "/" + std::to_string(k) + "/name", "a name no other has",
                       json_quote(items[k].name) + " twice");
    }
  }
}

void check_other_targets(const CalibrationSpec& s) {
  for (std::size_t k = 0; k < s.targets.size(); ++k) {
    const CalibrationTarget& t = s.targets[k];
    if (t.kind != TargetKind::less_than) continue;
    const bool found = std::any_of(s.targets.begin(), s.targets.end(),
                                   [&](const CalibrationTarget& o) { return o.name == t.other && &o != &t; });
    if (!found) throw SceneError(s.file, "/targets/" + std::to_string(k) + "/less_than", "the name of another target", json_quote(t.other));
  }
}

}  // namespace

CalibrationSpec load_calibration_spec(const std::string& file) {
  nlohmann::json root_json;
  try {
    root_json = nlohmann::json::parse(read_file(file));
  } catch (const nlohmann::json::parse_error& e) {
    throw SceneError(file, "", "a JSON calibration spec", std::string("malformed JSON: ") + e.what());
  } catch (const std::exception& e) {
    throw SceneError(file, "", "a readable calibration spec", e.what());
  }
  JsonReader root(root_json, file, "");
  root.expect_object({"name", "description", "scenes", "parameters", "fixed", "targets", "seeds", "search"},
                     "a calibration spec");
  CalibrationSpec s;
  s.file = file;
  s.name = root.string_or("name", fs::path(file).stem().string(), true);
  for (const JsonReader& r : root.array("scenes", 1, "the scene files run at every point")) {
    const fs::path p = fs::path(file).parent_path() / r.as_string(true);
    std::error_code ec;
    if (!fs::is_regular_file(p, ec)) throw SceneError(file, r.path(), "a scene file (from the spec's folder)", json_quote(p.string()) + ", no such file");
    s.scenes.push_back(p.lexically_normal().string());
    s.scene_names.push_back(scene_file_name(s.scenes.back()));
  }
  for (const JsonReader& p : root.array("parameters", 1, "the parameters searched")) s.parameters.push_back(read_parameter(p));
  if (root.has("fixed")) {
    const JsonReader fixed = root.child("fixed");
    if (!fixed.value().is_object()) throw SceneError(file, "/fixed", "an object {\"[SCENE:]/pointer\": value, ...}", fixed.value().dump());
    for (const auto& [pointer, value] : fixed.value().items()) {
      check_pointer(pointer, file, fixed.key_path(pointer));
      s.fixed.emplace_back(pointer, value.dump());
    }
  }
  for (const JsonReader& t : root.array("targets", 1, "the targets")) s.targets.push_back(read_target(t, s));
  check_unique_names(s.parameters, file, "parameters");
  check_unique_names(s.targets, file, "targets");
  check_other_targets(s);
  s.seeds = static_cast<int>(root.integer_or("seeds", 1, IntRule::int_at_least(1)));
  read_search(root, s);
  return s;
}

}  // namespace debrisbox
