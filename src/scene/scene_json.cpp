#include "scene/scene_json.h"

#include <algorithm>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "common/scene_error.h"
#include "scene/json_reader.h"

namespace debrisbox {

namespace {

using nlohmann::json;

// "[json.exception.parse_error.101] parse error at ..." -> "parse error at ..."
std::string strip_exception_prefix(const std::string& what) {
  if (what.rfind("[json.exception.", 0) == 0) {
    const auto end = what.find("] ");
    if (end != std::string::npos) return what.substr(end + 2);
  }
  return what;
}

// Line and column (both from 1) of byte offset `pos` in `text`.
std::pair<std::size_t, std::size_t> line_column(const std::string& text, std::size_t pos) {
  pos = std::min(pos, text.size());
  std::size_t line = 1, line_start = 0;
  for (std::size_t i = 0; i < pos; ++i) {
    if (text[i] == '\n') {
      ++line;
      line_start = i + 1;
    }
  }
  return {line, pos - line_start + 1};
}

// Deeper nesting is refused (scenes nest 6 levels): nlohmann's dump() and copies recurse once per level, and
// 100 000 nested arrays overflowed the stack (tests/fuzz/regressions/fuzz_scene_loader/).
constexpr std::size_t kMaxDepth = 100;

// SAX pass over the text that builds nothing: it rejects duplicate keys (nlohmann's DOM parser
// silently keeps the last one) and nesting deeper than kMaxDepth, and reports syntax errors with their
// position. Linear time (the DOM parser with a callback would be quadratic in the length of arrays of objects).
class ValidatingSax : public json::json_sax_t {
 public:
  // `base` is the JSON pointer of the text's root in the scene (for an override value).
  ValidatingSax(const std::string& text, const std::string& file, std::string base = {})
      : text_(text), file_(file), base_(std::move(base)) {}

  bool null() override { return value(); }
  bool boolean(bool) override { return value(); }
  bool number_integer(json::number_integer_t) override { return value(); }
  bool number_unsigned(json::number_unsigned_t) override { return value(); }
  bool number_float(json::number_float_t, const json::string_t&) override { return value(); }
  bool string(json::string_t&) override { return value(); }
  bool binary(json::binary_t&) override { return value(); }
  bool start_object(std::size_t) override {
    check_depth();
    stack_.push_back(Frame{true, {}, {}, 0});
    return true;
  }
  bool key(json::string_t& k) override {
    Frame& f = stack_.back();
    if (!f.keys.insert(k).second) {
      throw SceneError(file_, path(stack_.size() - 1) + "/" + JsonReader::escape_token(k),
                       "each key at most once in an object", "a second " + json_quote(k));
    }
    f.key = k;
    return true;
  }
  bool end_object() override { return end(); }
  bool start_array(std::size_t) override {
    check_depth();
    stack_.push_back(Frame{false, {}, {}, 0});
    return true;
  }
  bool end_array() override { return end(); }
  bool parse_error(std::size_t position, const std::string& last_token, const json::exception& ex) override {
    std::string found = strip_exception_prefix(ex.what());
    if (found.find(" line ") == std::string::npos) {
      // e.g. "number overflow parsing '1e400'": nlohmann gives the position after the token
      const std::size_t start = position >= last_token.size() ? position - last_token.size() : 0;
      const auto [line, column] = line_column(text_, start);
      found += " at line " + std::to_string(line) + ", column " + std::to_string(column);
    }
    throw SceneError(file_, "", "valid JSON", found);
  }

 private:
  struct Frame {
    bool is_object = false;
    std::set<std::string> keys;
    std::string key;        // current member (objects)
    std::size_t index = 0;  // current element (arrays)
  };
  bool value() {
    if (!stack_.empty() && !stack_.back().is_object) ++stack_.back().index;
    return true;
  }
  void check_depth() const {
    if (stack_.size() >= kMaxDepth) {
      throw SceneError(file_, path(stack_.size()),
                       "at most " + std::to_string(kMaxDepth) + " levels of nested arrays and objects", "deeper nesting");
    }
  }
  bool end() {
    stack_.pop_back();
    return value();
  }
  std::string path(std::size_t depth) const {
    std::string p = base_;
    for (std::size_t i = 0; i < depth; ++i) {
      p += "/" + (stack_[i].is_object ? JsonReader::escape_token(stack_[i].key) : std::to_string(stack_[i].index));
    }
    return p;
  }
  const std::string& text_;
  const std::string& file_;
  std::string base_;
  std::vector<Frame> stack_;
};

}  // namespace

json parse_scene_json(const std::string& text, const std::string& file) {
  ValidatingSax sax(text, file);
  json::sax_parse(text, &sax);  // throws SceneError on any problem
  try {
    return json::parse(text);
  } catch (const json::exception& e) {  // not expected after the SAX pass
    throw SceneError(file, "", "valid JSON", strip_exception_prefix(e.what()));
  }
}

namespace {

// ---- overrides ---------------------------------------------------------------------------------

// Splits a JSON pointer into unescaped reference tokens; nullopt when malformed.
std::optional<std::vector<std::string>> pointer_tokens(const std::string& pointer) {
  if (pointer.empty() || pointer[0] != '/') return std::nullopt;
  std::vector<std::string> tokens;
  std::string cur;
  for (std::size_t i = 1; i <= pointer.size(); ++i) {
    if (i == pointer.size() || pointer[i] == '/') {
      tokens.push_back(cur);
      cur.clear();
    } else if (pointer[i] == '~') {
      if (i + 1 >= pointer.size() || (pointer[i + 1] != '0' && pointer[i + 1] != '1')) return std::nullopt;
      cur += pointer[i + 1] == '0' ? '~' : '/';
      ++i;
    } else {
      cur += pointer[i];
    }
  }
  return tokens;
}

std::optional<std::size_t> array_index(const std::string& token) {
  if (token.empty() || token.size() > 18) return std::nullopt;
  if (token.size() > 1 && token[0] == '0') return std::nullopt;
  for (char c : token) {
    if (c < '0' || c > '9') return std::nullopt;
  }
  return static_cast<std::size_t>(std::stoull(token));
}

std::string type_phrase(const json& v) {
  switch (v.type()) {
    case json::value_t::null:
      return "null";
    case json::value_t::boolean:
      return "a boolean";
    case json::value_t::string:
      return "a string";
    case json::value_t::array:
      return "an array";
    case json::value_t::object:
      return "an object";
    default:
      return "a number";
  }
}

}  // namespace

void apply_override(json& root, const Override& o, const std::string& file) {
  const auto tokens = pointer_tokens(o.pointer);
  if (!tokens) throw SceneError("", "--set", "/json/pointer=value", json_quote(o.pointer + "=" + o.value));
  if (tokens->size() > kMaxDepth) {  // each token may create a nested object
    throw SceneError("", "--set", "a JSON pointer of at most " + std::to_string(kMaxDepth) + " tokens",
                     std::to_string(tokens->size()) + " tokens");
  }

  json value;
  try {
    value = json::parse(o.value);
    ValidatingSax sax(o.value, file, o.pointer);  // duplicate keys in an object value
    json::sax_parse(o.value, &sax);
  } catch (const json::parse_error&) {
    value = o.value;  // not JSON: a plain string
  } catch (const json::out_of_range&) {
    throw SceneError(file, o.pointer, "a finite number", json_quote(o.value) + " (out of range)");
  }

  const auto fail = [&](const std::string& prefix, const std::string& why) {
    throw SceneError(file, o.pointer, "an existing path",
                     "--set " + o.pointer + ": " + (prefix.empty() ? std::string("/") : prefix) + " " + why);
  };
  json* node = &root;
  std::string prefix;
  for (std::size_t i = 0; i < tokens->size(); ++i) {
    const std::string& tok = (*tokens)[i];
    const bool last = i + 1 == tokens->size();
    json* next = nullptr;
    if (node->is_object()) {
      if (last) {
        // null removes the key (JSON merge patch, RFC 7386): `--set /water=null` is the scene without its
        // water block, the one way an override can take an optional block or a default back out.
        if (value.is_null()) {
          node->erase(tok);
        } else {
          (*node)[tok] = value;
        }
        return;
      }
      auto it = node->find(tok);
      if (it == node->end()) it = node->emplace(tok, json::object()).first;  // create a missing block
      next = &*it;
    } else if (node->is_array()) {
      const auto idx = array_index(tok);
      if (!idx || *idx >= node->size()) {
        fail(prefix, "is an array of " + std::to_string(node->size()) +
                         (node->size() == 1 ? " element" : " elements") + ", it has no element " + json_quote(tok));
      }
      if (last) {
        (*node)[*idx] = value;
        return;
      }
      next = &(*node)[*idx];
    } else {
      fail(prefix, "is " + type_phrase(*node) + " (" + JsonReader::show(*node) + "), not an object or array");
    }
    prefix += "/" + JsonReader::escape_token(tok);
    node = next;
  }
}

Override parse_override(const std::string& text) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0 || text[0] != '/') {
    throw SceneError("", "--set", "/json/pointer=value", json_quote(text));
  }
  Override o{text.substr(0, eq), text.substr(eq + 1)};
  if (!pointer_tokens(o.pointer)) {
    throw SceneError("", "--set", "/json/pointer=value (in the pointer, \"~\" must be followed by 0 or 1)",
                     json_quote(text));
  }
  return o;
}

}  // namespace debrisbox
