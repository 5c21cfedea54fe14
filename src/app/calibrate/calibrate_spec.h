// The spec of `debrisbox calibrate` (app/calibrate/calibrate_command.h): which scenes run at every point, the
// parameters searched, the targets, seeds per point and the search's size. A JSON file:
//
//   {"name": "bounce",
//    "scenes": ["bounce.json"],                          // run at every point (paths from the spec's folder)
//    "parameters": [
//      {"name": "e", "set": ["/contact/particle_wall/restitution"], "range": [0.2, 0.9], "scale": "linear"},
//      {"name": "dashpot", "choice": {"eta": {"debris_flow:/contact/particle_particle": {...}},
//                                     "e":   {"debris_flow:/contact/particle_particle": {...}}}}],
//    "targets": [
//      {"name": "ratio", "scene": "bounce", "path": "lesson.values.h1_over_h0", "value": 0.25, "tolerance": 0.01},
//      {"name": "speed", "path": "final.mean_speed_m_per_s", "below": 0.5},
//      {"name": "slope", "path": "analysis.x", "sign": "negative"},
//      {"name": "a", "path": "...", "less_than": "b"}],
//    "fixed": {"debris_flow:/damping/form": "mass_proportional"},   // set at every point
//    "seeds": 2,
//    "search": {"start": 8, "rounds": 3, "per_round": 6, "seed": 1}}
//
// A range parameter sets every pointer of `set` ("[SCENE:]/json/pointer", as --set names one) to one number, in
// [lo, hi] on a linear or log scale. A choice sets, per option, the pointers it names to the JSON values given;
// every option names the same pointers. A target reads a number of the summary.json of one scene of `scenes` (its
// file name without .json; the only one when there is one), at a path of keys joined by '.', and asks for a value
// within a tolerance, or a bound (`below`, `above`, `sign`: "negative" is below 0, "positive" above), or a
// quantity less than another target's; `tolerance` widens a bound too, and `scale` (default: the tolerance, else
// the bound's size, else 1) is what a miss is measured in.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace debrisbox {

struct CalibrationParameter {
  std::string name;
  // A range: every pointer set to one number.
  std::vector<std::string> pointers;
  double lo = 0.0, hi = 0.0;
  bool log = false;
  // A choice: per option its name and its (pointer, JSON value) pairs, the same pointers in every option.
  std::vector<std::string> option_names;
  std::vector<std::vector<std::pair<std::string, std::string>>> options;

  bool is_choice() const { return !option_names.empty(); }
  // The parameter at the unit coordinate u in [0, 1]: the range's number (linear or log in u), or the choice's
  // option floor(u n) (u = 1 the last).
  double number_at(double u) const;
  std::size_t option_at(double u) const;
  // How the points table shows its value at u: the number (%.9g), or the option's name.
  std::string text_at(double u) const;
  // Its (pointer, value text) pairs at u, the value text as --set reads it.
  std::vector<std::pair<std::string, std::string>> sets_at(double u) const;
};

enum class TargetKind { value, below, above, less_than };

struct CalibrationTarget {
  std::string name;
  std::string scene;  // a scene of CalibrationSpec::scenes, by its file name without .json
  std::string path;   // keys of its summary.json joined by '.'
  TargetKind kind = TargetKind::value;
  double value = 0.0;      // the value, or the bound
  double tolerance = 0.0;  // >= 0
  double scale = 1.0;      // > 0: what a miss is measured in
  std::string other;       // less_than: the other target's name

  std::string describe() const;  // "= 0.25 ± 0.01", "< 0.5", "< target b"
};

struct CalibrationSpec {
  std::string file;                 // as given
  std::string name;
  std::vector<std::string> scenes;  // scene files, resolved from the spec's folder
  std::vector<std::string> scene_names;  // their file names without .json
  std::vector<CalibrationParameter> parameters;
  // Values set at every point ("fixed": {"[SCENE:]/pointer": value}), as (pointer, JSON value text): what the
  // parameters need beside them (a damping block's form, say).
  std::vector<std::pair<std::string, std::string>> fixed;
  std::vector<CalibrationTarget> targets;
  int seeds = 1;
  int start = 8;       // points of the space-filling start
  int rounds = 3;      // rounds after it
  int per_round = 6;   // points per round
  std::uint64_t seed = 1;  // of the search's random draws
};

// The spec in `file`; SceneError (exit 2) naming the file and the JSON path for anything malformed: an unknown
// key, an empty or reversed range, a log range not above 0, a choice with fewer than two options or options naming
// different pointers, a target without exactly one of value / below / above / sign / less_than, a target naming a
// scene not in `scenes` or another target that does not exist, two parameters or targets of one name.
CalibrationSpec load_calibration_spec(const std::string& file);

}  // namespace debrisbox
