#include "scene/json_reader.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <utility>

#include "common/scene_error.h"

namespace debrisbox {

namespace {

using nlohmann::json;

const json& empty_object() {
  static const json e = json::object();
  return e;
}

std::string bound_text(double v, const std::string& name) {
  return name.empty() ? format_number(v) : name + " = " + format_number(v);
}

std::string with_unit(std::string text, std::string_view unit) {
  if (!unit.empty()) {
    text += " (";
    text += unit;
    text += ")";
  }
  return text;
}

std::string lower(std::string_view s) {
  std::string r(s);
  for (char& c : r) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return r;
}

}  // namespace

std::string json_quote(std::string_view s) {
  return json(std::string(s)).dump(-1, ' ', false, json::error_handler_t::replace);
}


// ---- NumberRule -------------------------------------------------------------------------------

NumberRule NumberRule::greater_than(double lo, std::string name) {
  NumberRule r;
  r.lower = Bound::open;
  r.lo = lo;
  r.lo_name = std::move(name);
  return r;
}

NumberRule NumberRule::at_least(double lo, std::string name) {
  NumberRule r;
  r.lower = Bound::closed;
  r.lo = lo;
  r.lo_name = std::move(name);
  return r;
}

NumberRule NumberRule::interval(double lo, bool lo_open, double hi, bool hi_open, std::string lo_name,
                                std::string hi_name) {
  NumberRule r;
  r.lower = lo_open ? Bound::open : Bound::closed;
  r.lo = lo;
  r.lo_name = std::move(lo_name);
  r.upper = hi_open ? Bound::open : Bound::closed;
  r.hi = hi;
  r.hi_name = std::move(hi_name);
  return r;
}

bool NumberRule::accepts(double v) const {
  if (!std::isfinite(v)) return false;
  if (lower == Bound::open && !(v > lo)) return false;
  if (lower == Bound::closed && !(v >= lo)) return false;
  if (upper == Bound::open && !(v < hi)) return false;
  if (upper == Bound::closed && !(v <= hi)) return false;
  return true;
}

std::string NumberRule::describe(std::string_view unit) const {
  std::string text = "a number";
  const bool has_lo = lower != Bound::none;
  const bool has_hi = upper != Bound::none;
  if (has_lo && has_hi && lo_name.empty() && hi_name.empty()) {
    text += " in ";
    text += lower == Bound::open ? "(" : "[";
    text += format_number(lo) + ", " + format_number(hi);
    text += upper == Bound::open ? ")" : "]";
  } else {
    if (has_lo) text += std::string(lower == Bound::open ? " > " : " >= ") + bound_text(lo, lo_name);
    if (has_lo && has_hi) text += " and";
    if (has_hi) text += std::string(upper == Bound::open ? " < " : " <= ") + bound_text(hi, hi_name);
  }
  return with_unit(std::move(text), unit);
}

std::string IntRule::describe() const {
  constexpr auto min = std::numeric_limits<std::int64_t>::min();
  constexpr auto max = std::numeric_limits<std::int64_t>::max();
  if (lo == min && hi == max) return "an integer";
  if (hi == max) return "an integer >= " + std::to_string(lo);
  if (lo == min) return "an integer <= " + std::to_string(hi);
  return "an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
}

// ---- VectorRule -------------------------------------------------------------------------------

namespace {

// `text` with its "{}" replaced by the number.
std::string with_number(const std::string& text, double v) {
  const std::size_t at = text.find("{}");
  if (at == std::string::npos) return text;
  return text.substr(0, at) + format_number(v) + text.substr(at + 2);
}

}  // namespace

VectorRule VectorRule::point_within(double max_norm) {
  return VectorRule{max_norm, "a point", "within {} m of the origin", "{} m from the origin"};
}

VectorRule VectorRule::speed_at_most(double max_norm) {
  return VectorRule{max_norm, "a velocity", "of at most {} m/s", "speed {} m/s"};
}

bool VectorRule::accepts(Vec2d v) const { return std::hypot(v.x, v.y) <= max_norm; }

std::string VectorRule::describe() const {
  if (std::isinf(max_norm)) return (what.empty() ? std::string("an array") : what) + " [x, y]";
  return (what.empty() ? std::string("an array") : what) + " [x, y] " + with_number(measure, max_norm);
}

std::string VectorRule::describe_found(Vec2d v) const { return with_number(found, std::hypot(v.x, v.y)); }

// ---- JsonReader: construction, paths ----------------------------------------------------------

JsonReader::JsonReader(const json& value, const std::string& file, std::string path, json* out)
    : value_(&value), file_(&file), path_(std::move(path)), out_(out) {}

JsonReader::JsonReader(const json* value, const std::string* file, std::string path, json* out_parent,
                       std::string_view out_key)
    : value_(value), file_(file), path_(std::move(path)), out_parent_(out_parent), out_key_(out_key) {}

const json& JsonReader::value() const {
  if (value_ == nullptr) throw std::logic_error("JsonReader::value() on a missing value at " + path_);
  return *value_;
}

std::string JsonReader::escape_token(std::string_view token) {
  std::string r;
  r.reserve(token.size());
  for (char c : token) {
    if (c == '~') {
      r += "~0";
    } else if (c == '/') {
      r += "~1";
    } else {
      r += c;
    }
  }
  return r;
}

std::string JsonReader::key_path(std::string_view key) const { return path_ + "/" + escape_token(key); }

std::string JsonReader::index_path(std::size_t index) const { return path_ + "/" + std::to_string(index); }

json* JsonReader::slot() const {
  if (out_ != nullptr) return out_;
  if (out_parent_ != nullptr) return &(*out_parent_)[std::string(out_key_)];
  return nullptr;
}

void JsonReader::write(const json& v) const {
  if (json* s = slot()) *s = v;
}

void JsonReader::check_declared(std::string_view key) const {
  if (std::find(keys_.begin(), keys_.end(), key) == keys_.end()) {
    throw std::logic_error("JsonReader: key \"" + std::string(key) + "\" read at " + path_ +
                           " but not declared in expect_object()");
  }
}

// ---- errors -----------------------------------------------------------------------------------

void JsonReader::fail(std::string expected, std::string found) const {
  throw SceneError(*file_, path_, std::move(expected), std::move(found));
}

void JsonReader::fail(std::string expected) const {
  fail(std::move(expected), value_ == nullptr ? std::string("nothing") : show(*value_));
}

void JsonReader::fail_missing(std::string_view key, std::string expected) const {
  throw SceneError(*file_, key_path(key), std::move(expected), "nothing");
}

std::string JsonReader::show(const json& value) {
  std::string s = value.dump(-1, ' ', false, json::error_handler_t::replace);
  constexpr std::size_t limit = 60;
  if (s.size() > limit) {
    std::size_t cut = limit - 3;
    // do not split a UTF-8 sequence
    while (cut > 0 && (static_cast<unsigned char>(s[cut]) & 0xC0) == 0x80) --cut;
    s = s.substr(0, cut) + "...";
  }
  return s;
}

std::size_t JsonReader::edit_distance(std::string_view a, std::string_view b) {
  // Optimal string alignment distance: Levenshtein plus the swap of two adjacent characters as one
  // edit, the commonest typo ("edn" -> "end" is 1, not 2).
  const std::size_t n = a.size(), m = b.size();
  std::vector<std::size_t> d((n + 1) * (m + 1));
  const auto at = [m, &d](std::size_t i, std::size_t j) -> std::size_t& { return d[i * (m + 1) + j]; };
  for (std::size_t i = 0; i <= n; ++i) at(i, 0) = i;
  for (std::size_t j = 0; j <= m; ++j) at(0, j) = j;
  for (std::size_t i = 1; i <= n; ++i) {
    for (std::size_t j = 1; j <= m; ++j) {
      const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      std::size_t v = std::min({at(i - 1, j) + 1, at(i, j - 1) + 1, at(i - 1, j - 1) + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) v = std::min(v, at(i - 2, j - 2) + 1);
      at(i, j) = v;
    }
  }
  return at(n, m);
}

std::optional<std::string> JsonReader::suggest(std::string_view word, const std::vector<std::string_view>& candidates) {
  // Allowed distance grows with the length of the typo: 1 for up to 4 characters ("kn_" -> "kn"),
  // 2 for up to 8, else 3. Case differences are free ("Kn" -> "kn").
  const std::size_t limit = word.size() <= 4 ? 1 : word.size() <= 8 ? 2 : 3;
  const std::string w = lower(word);
  std::optional<std::string> best;
  std::size_t best_d = limit + 1;
  for (std::string_view c : candidates) {
    const std::size_t d = edit_distance(w, lower(c));
    if (d < best_d && d < std::max(c.size(), w.size())) {
      best_d = d;
      best = std::string(c);
    }
  }
  return best;
}

// ---- this value -------------------------------------------------------------------------------

void JsonReader::expect_object(Keys keys, std::string_view what) {
  keys_.assign(keys.begin(), keys.end());
  std::string expected = what.empty() ? std::string("an object") : std::string(what);
  if (value_ == nullptr) fail(expected, "nothing");
  if (!value_->is_object()) fail(expected);
  for (const auto& [k, v] : value_->items()) {
    if (std::find(keys_.begin(), keys_.end(), k) != keys_.end()) continue;
    std::vector<std::string_view> sorted = keys_;
    std::sort(sorted.begin(), sorted.end());
    std::string list;
    for (std::string_view key : sorted) {
      if (!list.empty()) list += ", ";
      list += key;
    }
    std::string found = "unknown key " + json_quote(k);
    if (auto s = suggest(k, keys_)) found += " (did you mean " + json_quote(*s) + "?)";
    throw SceneError(*file_, key_path(k), "one of the keys: " + list, found);
  }
  if (json* s = slot()) {
    *s = json::object();
    out_ = s;
    out_parent_ = nullptr;
  }
}

double JsonReader::as_number(const NumberRule& rule, std::string_view unit) const {
  if (value_ == nullptr) fail(rule.describe(unit), "nothing");
  if (!value_->is_number()) fail(rule.describe(unit));
  const double v = value_->get<double>();
  if (!rule.accepts(v)) fail(rule.describe(unit));
  write(v);
  return v;
}

std::int64_t JsonReader::as_integer(const IntRule& rule) const {
  const std::string lower_only = IntRule{rule.lo, std::numeric_limits<std::int64_t>::max()}.describe();
  if (value_ == nullptr) fail(lower_only, "nothing");
  if (value_->is_number_float()) fail(lower_only, show(*value_) + " (not an integer)");
  if (!value_->is_number_integer()) fail(lower_only);
  if (value_->is_number_unsigned() &&
      value_->get<std::uint64_t>() > static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max())) {
    fail(rule.describe());
  }
  const auto v = value_->get<std::int64_t>();
  if (v < rule.lo) fail(lower_only);
  if (v > rule.hi) fail(rule.describe());
  write(v);
  return v;
}

std::uint64_t JsonReader::as_uint64() const {
  const std::string expected = "an integer >= 0";
  if (value_ == nullptr) fail(expected, "nothing");
  if (value_->is_number_float()) fail(expected, show(*value_) + " (not an integer)");
  if (!value_->is_number_unsigned()) fail(expected);  // negative integers are number_integer
  const auto v = value_->get<std::uint64_t>();
  write(v);
  return v;
}

bool JsonReader::as_bool() const {
  if (value_ == nullptr) fail("true or false", "nothing");
  if (!value_->is_boolean()) fail("true or false");
  const bool v = value_->get<bool>();
  write(v);
  return v;
}

std::string JsonReader::as_string(bool non_empty) const {
  const std::string expected = non_empty ? "a non-empty string" : "a string";
  if (value_ == nullptr) fail(expected, "nothing");
  if (!value_->is_string()) fail(expected);
  std::string v = value_->get<std::string>();
  if (non_empty && v.empty()) fail(expected);
  write(v);
  return v;
}

Vec2d JsonReader::as_vec2(std::string_view unit) const {
  const std::string expected = with_unit("an array [x, y] of 2 numbers", unit);
  if (value_ == nullptr) fail(expected, "nothing");
  if (!value_->is_array()) fail(expected);
  if (value_->size() != 2) fail(expected, show(*value_) + " (" + std::to_string(value_->size()) + " elements)");
  double c[2];
  for (std::size_t i = 0; i < 2; ++i) {
    JsonReader e(&(*value_)[i], file_, index_path(i), nullptr, {});
    c[i] = e.as_number(NumberRule::any(), unit);
  }
  write(json::array({c[0], c[1]}));
  return Vec2d{c[0], c[1]};
}

Vec2d JsonReader::as_vec2(const VectorRule& rule, std::string_view unit) const {
  const Vec2d v = as_vec2(unit);
  if (!rule.accepts(v)) fail(rule.describe(), show(*value_) + " (" + rule.describe_found(v) + ")");
  return v;
}

std::vector<JsonReader> JsonReader::as_array(std::size_t min_size, std::string_view what) const {
  std::string expected;
  if (!what.empty()) {
    expected = what;
  } else if (min_size == 0) {
    expected = "an array";
  } else {
    expected = "an array of at least " + std::to_string(min_size) + (min_size == 1 ? " element" : " elements");
  }
  if (value_ == nullptr) fail(expected, "nothing");
  if (!value_->is_array()) fail(expected);
  if (value_->size() < min_size) {
    fail(expected, show(*value_) + " (" + std::to_string(value_->size()) +
                       (value_->size() == 1 ? " element)" : " elements)"));
  }
  json* out = slot();
  if (out != nullptr) *out = json::array();
  if (out != nullptr) out->get_ref<json::array_t&>().resize(value_->size());
  std::vector<JsonReader> elements;
  elements.reserve(value_->size());
  for (std::size_t i = 0; i < value_->size(); ++i) {
    JsonReader e(&(*value_)[i], file_, index_path(i), nullptr, {});
    if (out != nullptr) e.out_ = &(*out)[i];
    elements.push_back(std::move(e));
  }
  return elements;
}

// ---- members ----------------------------------------------------------------------------------

bool JsonReader::has(std::string_view key) const {
  check_declared(key);
  return value_ != nullptr && value_->is_object() && value_->contains(key);
}

JsonReader JsonReader::child(std::string_view key) const {
  check_declared(key);
  if (value_ != nullptr && value_->is_object()) {
    auto it = value_->find(key);
    // the output key must outlive the reader: use the input's own key string
    if (it != value_->end()) return JsonReader(&*it, file_, key_path(key), out_, it.key());
  }
  // missing: the declared key (a literal) is the output key
  return JsonReader(nullptr, file_, key_path(key), out_, *std::find(keys_.begin(), keys_.end(), key));
}

double JsonReader::number(std::string_view key, const NumberRule& rule, std::string_view unit) const {
  return child(key).as_number(rule, unit);
}

double JsonReader::number_or(std::string_view key, double fallback, const NumberRule& rule,
                             std::string_view unit) const {
  JsonReader c = child(key);
  if (c.is_missing()) {
    c.write(fallback);
    return fallback;
  }
  return c.as_number(rule, unit);
}

std::int64_t JsonReader::integer(std::string_view key, const IntRule& rule) const {
  return child(key).as_integer(rule);
}

std::int64_t JsonReader::integer_or(std::string_view key, std::int64_t fallback, const IntRule& rule) const {
  JsonReader c = child(key);
  if (c.is_missing()) {
    c.write(fallback);
    return fallback;
  }
  return c.as_integer(rule);
}

std::uint64_t JsonReader::uint64_or(std::string_view key, std::uint64_t fallback) const {
  JsonReader c = child(key);
  if (c.is_missing()) {
    c.write(fallback);
    return fallback;
  }
  return c.as_uint64();
}

bool JsonReader::boolean_or(std::string_view key, bool fallback) const {
  JsonReader c = child(key);
  if (c.is_missing()) {
    c.write(fallback);
    return fallback;
  }
  return c.as_bool();
}

std::string JsonReader::string(std::string_view key, bool non_empty) const {
  return child(key).as_string(non_empty);
}

std::string JsonReader::string_or(std::string_view key, const std::string& fallback, bool non_empty) const {
  JsonReader c = child(key);
  if (c.is_missing()) {
    c.write(fallback);
    return fallback;
  }
  return c.as_string(non_empty);
}

Vec2d JsonReader::vec2(std::string_view key, std::string_view unit) const { return child(key).as_vec2(unit); }

Vec2d JsonReader::vec2_or(std::string_view key, Vec2d fallback, std::string_view unit) const {
  JsonReader c = child(key);
  if (c.is_missing()) {
    c.write(json::array({fallback.x, fallback.y}));
    return fallback;
  }
  return c.as_vec2(unit);
}

Vec2d JsonReader::vec2(std::string_view key, const VectorRule& rule, std::string_view unit) const {
  return child(key).as_vec2(rule, unit);
}

Vec2d JsonReader::vec2_or(std::string_view key, Vec2d fallback, const VectorRule& rule, std::string_view unit) const {
  JsonReader c = child(key);
  if (c.is_missing()) {
    c.write(json::array({fallback.x, fallback.y}));
    return fallback;
  }
  return c.as_vec2(rule, unit);
}

std::vector<JsonReader> JsonReader::array(std::string_view key, std::size_t min_size, std::string_view what) const {
  return child(key).as_array(min_size, what);
}

std::vector<JsonReader> JsonReader::array_or_empty(std::string_view key, std::size_t min_size,
                                                   std::string_view what) const {
  JsonReader c = child(key);
  if (c.is_missing()) {
    c.write(json::array());
    return {};
  }
  return c.as_array(min_size, what);
}

JsonReader JsonReader::object(std::string_view key, Keys keys, std::string_view what) const {
  JsonReader c = child(key);
  c.expect_object(keys, what);
  return c;
}

JsonReader JsonReader::object_or_empty(std::string_view key, Keys keys, std::string_view what) const {
  JsonReader c = child(key);
  if (c.is_missing()) c.value_ = &empty_object();
  c.expect_object(keys, what);
  return c;
}

void JsonReader::set_output(std::string_view key, const json& value) const {
  check_declared(key);
  if (out_ != nullptr) (*out_)[std::string(key)] = value;
}

}  // namespace debrisbox
