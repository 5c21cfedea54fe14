#include "app/report/html_text.h"

#include "common/format.h"

namespace debrisbox {

namespace {

void add_leaves(const nlohmann::json& v, const std::string& at, std::size_t max_array,
                std::vector<std::pair<std::string, std::string>>& out) {
  if (v.is_object() && !v.empty()) {
    for (auto it = v.begin(); it != v.end(); ++it) add_leaves(it.value(), at + "/" + it.key(), max_array, out);
  } else if (v.is_array() && v.size() > max_array) {
    out.emplace_back(html_escape(at), std::to_string(v.size()) + " values");
  } else if (v.is_array() && !v.empty() && (v[0].is_object() || v[0].is_array())) {
    for (std::size_t i = 0; i < v.size(); ++i) add_leaves(v[i], at + "/" + std::to_string(i), max_array, out);
  } else {
    out.emplace_back(html_escape(at), html_value(v));
  }
}

}  // namespace

std::string html_escape(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&#39;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string html_value(const nlohmann::json& value) {
  if (value.is_null()) return "&ndash;";
  if (value.is_boolean()) return value.get<bool>() ? "yes" : "no";
  if (value.is_number_integer() || value.is_number_unsigned()) return value.dump();
  if (value.is_number()) return html_escape(format_number(value.get<double>()));
  if (value.is_string()) return html_escape(value.get<std::string>());
  return html_escape(value.dump());
}

std::vector<std::pair<std::string, std::string>> html_leaves(const nlohmann::json& value, std::size_t max_array) {
  std::vector<std::pair<std::string, std::string>> out;
  add_leaves(value, "", max_array, out);
  return out;
}

}  // namespace debrisbox
