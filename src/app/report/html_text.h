// Text from a run, made safe and readable inside an HTML page (app/report/report_html.h).
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

namespace debrisbox {

// `text` with &, <, >, " and ' replaced by their entities: safe as element content and as a quoted attribute.
std::string html_escape(const std::string& text);

// A JSON value as a person reads it (escaped): numbers through %.6g, true/false as yes/no, null as "–",
// strings as they are, arrays and objects compactly as JSON.
std::string html_value(const nlohmann::json& value);

// Every leaf of `value` as (JSON pointer, escaped value text); an array of more than `max_array` elements is
// one row saying how many it holds.
std::vector<std::pair<std::string, std::string>> html_leaves(const nlohmann::json& value, std::size_t max_array = 8);

}  // namespace debrisbox
