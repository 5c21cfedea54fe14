// Typed, range-checked access to a parsed JSON scene, used by load_scene.cpp.
//
// A JsonReader looks at one JSON value (or at a missing one) and knows its JSON pointer path, so
// that every error is a SceneError(file, path, expected, found) pointing at the offending value.
// Objects are declared with their complete key list first (expect_object), which rejects unknown
// keys before anything else is read and suggests the nearest valid key for a typo.
//
// While reading, the reader writes the *effective* JSON (what was read, with defaults filled in)
// into an output tree; load_scene() dumps that tree as Scene::canonical_json.
#pragma once

#include <cstdint>
#include <initializer_list>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/format.h"

#include "scene/scene.h"

namespace debrisbox {

// Allowed interval of a real number, and how to say it in an error message.
struct NumberRule {
  enum class Bound { none, open, closed };
  Bound lower = Bound::none;
  double lo = 0.0;
  std::string lo_name;  // e.g. "time.dt": the bound is shown as "time.dt (0.00025)"
  Bound upper = Bound::none;
  double hi = 0.0;
  std::string hi_name;

  static NumberRule any() { return {}; }
  static NumberRule positive() { return greater_than(0.0); }      // > 0
  static NumberRule non_negative() { return at_least(0.0); }      // >= 0
  static NumberRule greater_than(double lo, std::string name = {});
  static NumberRule at_least(double lo, std::string name = {});
  // lower and upper bound together, e.g. interval(0, true, 1, false) = (0, 1]
  static NumberRule interval(double lo, bool lo_open, double hi, bool hi_open,
                             std::string lo_name = {}, std::string hi_name = {});

  bool accepts(double v) const;
  // "a number > 0 (N/m)", "a number in (0, 1]", "a number >= time.dt (0.00025) (s)"
  std::string describe(std::string_view unit) const;
};

// Allowed interval of an integer.
struct IntRule {
  std::int64_t lo = std::numeric_limits<std::int64_t>::min();
  std::int64_t hi = std::numeric_limits<std::int64_t>::max();
  // Range of a C++ `int` field that must be >= lo.
  static IntRule int_at_least(std::int64_t lo) { return IntRule{lo, std::numeric_limits<int>::max()}; }
  bool accepts(std::int64_t v) const { return v >= lo && v <= hi; }
  std::string describe() const;  // "an integer >= 0", "an integer in [1, 2147483647]"
};

// Allowed length of a vector [x, y]: a point's distance from the origin, a velocity's speed.
struct VectorRule {
  double max_norm = std::numeric_limits<double>::infinity();
  std::string what;     // the vector in the message: "a point", "a velocity"
  std::string measure;  // the bound in the message: "within {} m of the origin", "of at most {} m/s"
  std::string found;    // the length in `found`: "{} m from the origin", "speed {} m/s"

  static VectorRule any() { return {}; }
  // |[x, y]| <= max_norm (m): a point at most max_norm from the origin.
  static VectorRule point_within(double max_norm);
  // |[x, y]| <= max_norm (m/s): a velocity of at most that speed.
  static VectorRule speed_at_most(double max_norm);

  bool accepts(Vec2d v) const;  // the length is computed without overflow (std::hypot)
  // "a point [x, y] within 1e+07 m of the origin"
  std::string describe() const;
  // The length of v as shown after the value in `found`: "1.08e+08 m from the origin".
  std::string describe_found(Vec2d v) const;
};

class JsonReader {
 public:
  // Reader over `value` at JSON pointer `path` ("" for the document root); `file` names the scene
  // in errors. `value`, `file` and `out` are referenced, not copied: they must outlive the reader
  // and every reader derived from it. When `out` is not null, every value read (and every default
  // used) is written there.
  JsonReader(const nlohmann::json& value, const std::string& file, std::string path,
             nlohmann::json* out = nullptr);
  // Temporaries would dangle.
  JsonReader(const nlohmann::json& value, std::string&& file, std::string path, nlohmann::json* out = nullptr) = delete;
  JsonReader(nlohmann::json&& value, const std::string& file, std::string path, nlohmann::json* out = nullptr) = delete;

  using Keys = std::initializer_list<std::string_view>;

  const std::string& file() const { return *file_; }
  const std::string& path() const { return path_; }
  bool is_missing() const { return value_ == nullptr; }
  const nlohmann::json& value() const;  // must not be missing

  // Path of a member of this object: path() + "/" + key (escaped as a JSON pointer token).
  std::string key_path(std::string_view key) const;
  std::string index_path(std::size_t index) const;

  // ---- this value ----------------------------------------------------------------------------
  // Requires an object whose keys are all in `keys`; the first unknown key (in sorted order) is an
  // error listing the valid keys (sorted) and suggesting the nearest one (ties: first declared).
  // `what` describes the object in the type error, e.g. "an object {\"kn\", \"ks\", ...}".
  // The key strings are referenced: pass string literals (or strings that outlive the reader).
  void expect_object(Keys keys, std::string_view what = {});
  double as_number(const NumberRule& rule, std::string_view unit = {}) const;
  std::int64_t as_integer(const IntRule& rule) const;
  std::uint64_t as_uint64() const;  // any integer >= 0 up to 2^64-1
  bool as_bool() const;
  std::string as_string(bool non_empty = false) const;
  Vec2d as_vec2(std::string_view unit = {}) const;  // array of exactly 2 finite numbers
  // The same, then |[x, y]| checked against `rule` (its own error names the vector and its length).
  Vec2d as_vec2(const VectorRule& rule, std::string_view unit) const;
  // Requires an array of at least `min_size` elements; returns one reader per element.
  std::vector<JsonReader> as_array(std::size_t min_size = 0, std::string_view what = {}) const;

  // ---- members of this object (expect_object must have been called) ----------------------------
  bool has(std::string_view key) const;
  JsonReader child(std::string_view key) const;  // missing key -> is_missing() reader

  double number(std::string_view key, const NumberRule& rule, std::string_view unit = {}) const;
  double number_or(std::string_view key, double fallback, const NumberRule& rule,
                   std::string_view unit = {}) const;
  std::int64_t integer(std::string_view key, const IntRule& rule) const;
  std::int64_t integer_or(std::string_view key, std::int64_t fallback, const IntRule& rule) const;
  std::uint64_t uint64_or(std::string_view key, std::uint64_t fallback) const;
  bool boolean_or(std::string_view key, bool fallback) const;
  std::string string(std::string_view key, bool non_empty = false) const;
  std::string string_or(std::string_view key, const std::string& fallback, bool non_empty = false) const;
  Vec2d vec2(std::string_view key, std::string_view unit = {}) const;
  Vec2d vec2_or(std::string_view key, Vec2d fallback, std::string_view unit = {}) const;
  Vec2d vec2(std::string_view key, const VectorRule& rule, std::string_view unit) const;
  Vec2d vec2_or(std::string_view key, Vec2d fallback, const VectorRule& rule, std::string_view unit) const;
  std::vector<JsonReader> array(std::string_view key, std::size_t min_size = 0,
                                std::string_view what = {}) const;
  // Missing key -> empty array (written to the output).
  std::vector<JsonReader> array_or_empty(std::string_view key, std::size_t min_size = 0,
                                         std::string_view what = {}) const;
  // Required object member, already checked with expect_object(keys).
  JsonReader object(std::string_view key, Keys keys, std::string_view what = {}) const;
  // Optional object member whose fields all have defaults: a missing key reads as {} (and {} is
  // written to the output, to be filled by the defaults read from it).
  JsonReader object_or_empty(std::string_view key, Keys keys, std::string_view what = {}) const;
  // Writes `value` as the effective value of `key` in the output (for defaults computed by the
  // caller, e.g. a block copied from another one).
  void set_output(std::string_view key, const nlohmann::json& value) const;

  // ---- errors ----------------------------------------------------------------------------------
  [[noreturn]] void fail(std::string expected, std::string found) const;  // at path()
  [[noreturn]] void fail(std::string expected) const;  // found = this value (or "nothing")
  [[noreturn]] void fail_missing(std::string_view key, std::string expected) const;

  // The value as shown in `found`: compact JSON, cut to about 60 characters.
  static std::string show(const nlohmann::json& value);
  // JSON pointer escaping of one reference token ("~" -> "~0", "/" -> "~1").
  static std::string escape_token(std::string_view token);
  // Edit distance: insertions, deletions, substitutions and swaps of two adjacent characters, each
  // cost 1 (Levenshtein with transpositions, "optimal string alignment").
  static std::size_t edit_distance(std::string_view a, std::string_view b);
  // The closest of `candidates` to `word` when it is reasonably close, else nullopt.
  static std::optional<std::string> suggest(std::string_view word,
                                            const std::vector<std::string_view>& candidates);

 private:
  JsonReader(const nlohmann::json* value, const std::string* file, std::string path,
             nlohmann::json* out_parent, std::string_view out_key);
  // The output node of this value, created on first use (null when there is no output).
  nlohmann::json* slot() const;
  void write(const nlohmann::json& v) const;
  void check_declared(std::string_view key) const;

  const nlohmann::json* value_;  // null: missing
  const std::string* file_;
  std::string path_;
  nlohmann::json* out_ = nullptr;         // output node, or
  nlohmann::json* out_parent_ = nullptr;  // the output object that gets member out_key_
  std::string_view out_key_;             // a key of the input object: lives as long as the input
  std::vector<std::string_view> keys_;  // declared keys (objects only)
};

// A string as a JSON literal, quotes and escapes included: how messages show what was found.
std::string json_quote(std::string_view s);

}  // namespace debrisbox
