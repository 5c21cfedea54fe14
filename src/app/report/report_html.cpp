#include "app/report/report_html.h"

#include <algorithm>

#include "app/report/html_text.h"
#include "app/report/report_paper.h"
#include "common/format.h"

namespace debrisbox {

namespace {

using nlohmann::json;

// Large type for a projector, one column, no script.
constexpr const char* kStyle = R"(
body{font-family:"DejaVu Sans",Helvetica,Arial,sans-serif;font-size:22px;line-height:1.45;color:#1d2330;
background:#f6f7f9;margin:0;padding:32px 48px;max-width:1400px}
h1{font-size:48px;margin:0 0 8px}h2{font-size:32px;margin:40px 0 12px;border-bottom:3px solid #d5dae3;padding-bottom:4px}
.lead{font-size:26px;color:#3a4354;margin:0 0 12px}.meta{color:#5b6575;font-size:18px}
section{background:#fff;border-radius:10px;padding:8px 28px 20px;margin:24px 0;box-shadow:0 1px 3px #0002}
.lesson{border-left:12px solid #2a7ae2}.question{font-size:30px;font-weight:bold}
.number{font-size:88px;font-weight:bold;color:#1559b8;line-height:1.1;margin:12px 0 0}
.unit{font-size:36px;color:#3a4354}.quantity{font-size:24px;color:#3a4354}
table{border-collapse:collapse;margin:8px 0;font-size:20px}td,th{padding:4px 14px;border-bottom:1px solid #e3e6ec;
text-align:left;vertical-align:top}th{background:#eef1f5}td.n{text-align:right;font-variant-numeric:tabular-nums}
.tables{display:flex;flex-wrap:wrap;gap:8px 40px;align-items:flex-start}.wide{overflow-x:auto}
.wide table{font-size:17px}.on{color:#0b7a2b;font-weight:bold}.off{color:#8a93a3}
img.plot{max-width:100%;border:1px solid #d5dae3;background:#fff}video{max-width:100%;background:#000}
.strip{display:flex;flex-wrap:wrap;gap:8px}.strip figure{margin:0;width:calc(25% - 6px)}.strip img{width:100%}
figcaption{font-size:16px;color:#5b6575}pre{background:#1d2330;color:#e8ecf2;padding:14px;border-radius:8px;
font-size:19px;white-space:pre-wrap;word-break:break-all}details summary{cursor:pointer;font-size:22px}
.params td{font-size:16px;padding:2px 10px}
)";

std::string tag(const std::string& name, const std::string& body, const std::string& attrs = "") {
  return "<" + name + (attrs.empty() ? "" : " " + attrs) + ">" + body + "</" + name + ">";
}

const json& member(const json& v, const char* key) {
  static const json none;
  return v.is_object() && v.contains(key) ? v[key] : none;
}

std::string text(const json& v, const char* key) {
  const json& m = member(v, key);
  return m.is_string() ? html_escape(m.get<std::string>()) : std::string();
}

// A table of an object's leaves (pointer, value), or "" for an empty one.
std::string leaves_table(const std::string& caption, const json& v, const std::string& cls = "") {
  if (v.is_null() || (v.is_object() && v.empty())) return "";
  std::string rows;
  for (const auto& [at, value] : html_leaves(v)) rows += "<tr><td>" + at.substr(1) + "</td><td class=n>" + value + "</td></tr>";
  return tag("table", (caption.empty() ? "" : tag("caption", html_escape(caption))) + rows,
             cls.empty() ? "" : "class=" + cls);
}

// An array of flat objects as one table, its columns the union of their keys in first-seen order.
std::string records_table(const json& list) {
  std::vector<std::string> columns;
  for (const json& r : list) {
    for (auto it = r.begin(); it != r.end(); ++it) {
      if (std::find(columns.begin(), columns.end(), it.key()) == columns.end()) columns.push_back(it.key());
    }
  }
  std::string head, rows;
  for (const std::string& c : columns) head += tag("th", html_escape(c));
  for (const json& r : list) {
    std::string row;
    for (const std::string& c : columns) row += tag("td", r.contains(c) ? html_value(r[c]) : "", "class=n");
    rows += tag("tr", row);
  }
  return tag("table", tag("tr", head) + rows);
}

bool is_records(const json& v) {
  if (!v.is_array() || v.empty()) return false;
  for (const json& r : v) {
    if (!r.is_object()) return false;
  }
  return true;
}

std::string header(const RunReport& r) {
  const json& s = r.summary;
  const json& scene = s["scene"];
  const std::string name = text(scene, "name");
  std::string out = tag("h1", name.empty() ? "debrisbox run" : name);
  const std::string description = text(member(s, "settings"), "description");
  if (!description.empty()) out += tag("p", description, "class=lead");
  const json& time = member(s, "time");
  out += tag("p", "debrisbox " + text(s, "version") + " &middot; scene file " + text(scene, "file") + " &middot; hash " +
                      text(scene, "hash") + " &middot; t = " + html_value(member(time, "from")) + " to " +
                      html_value(member(time, "to")) + " s, " + html_value(member(s, "steps")) + " steps, stopped by " +
                      text(s, "stopped_by"),
             "class=meta");
  return out;
}

// The lesson's number, large, with what it is and what was expected.
std::string lesson_number(const json& m) {
  std::string unit = text(m, "unit");
  if (unit == "1") unit.clear();
  std::string out = tag("p", "Measured: " + text(m, "quantity"), "class=quantity");
  out += tag("p", html_value(member(m, "value")) + (unit.empty() ? "" : " " + tag("span", unit, "class=unit")),
             "class=number id=lesson-value");
  if (m.contains("why")) out += tag("p", "Not measured: " + html_value(m["why"]));
  if (m.contains("expected_value")) out += tag("p", "Expected value: <b>" + html_value(m["expected_value"]) + "</b>");
  return out;
}

// The measure's other findings: tables of records, then the remaining values.
std::string lesson_details(const json& m) {
  std::string tables;
  json rest = json::object();
  for (auto it = m.begin(); it != m.end(); ++it) {
    const std::string& k = it.key();
    if (k == "quantity" || k == "unit" || k == "value" || k == "expected_value" || k == "why" || k == "plot") continue;
    if (is_records(it.value())) {
      tables += tag("h3", html_escape(k)) + tag("div", records_table(it.value()), "class=wide");
    } else {
      rest[k] = it.value();
    }
  }
  return tables + leaves_table("", rest);
}

std::string lesson_section(const json& s) {
  const json& l = member(s, "lesson");
  if (!l.is_object()) return "";
  const json& m = member(l, "measured");
  std::string out = tag("h2", "Lesson") + tag("p", text(l, "question"), "class=question");
  if (m.is_object()) out += lesson_number(m);
  out += tag("p", "<b>Expected:</b> " + text(l, "expected"));
  out += tag("p", "<b>Source:</b> " + text(l, "source"));
  out += tag("p", "<b>Page:</b> " + text(l, "page"));
  if (m.is_object()) out += lesson_details(m);
  return tag("section", out, "class=lesson");
}

std::string paper_section(const json& s) {
  const std::vector<PaperValue> values = paper_values(s);
  if (values.empty()) return "";
  std::string rows = "<tr><th>quantity</th><th>ours</th><th>paper</th></tr>";
  for (const PaperValue& v : values) {
    rows += tag("tr", tag("td", html_escape(v.where.substr(1))) + tag("td", html_escape(format_number(v.ours)), "class=n") +
                          tag("td", html_escape(format_number(v.paper)), "class=n"));
  }
  return tag("section", tag("h2", "Beside the paper") + tag("table", rows) +
                            tag("p", "The paper's values as the run's analyses record them (summary.json, paper_*).", "class=meta"));
}

std::string terms_line(const json& terms) {
  std::string out;
  if (!terms.is_object()) return out;
  for (auto it = terms.begin(); it != terms.end(); ++it) {
    const bool on = it.value().is_boolean() && it.value().get<bool>();
    out += tag("span", html_escape(it.key()) + (on ? " on" : " off"), on ? "class=on" : "class=off") + " &nbsp; ";
  }
  return tag("p", "<b>Model terms:</b> " + out);
}

std::string numbers_section(const json& s) {
  json particles = member(s, "particles");
  if (particles.is_object() && particles.contains("departures")) particles["departures"].erase("first");
  const std::string tables = leaves_table("final", member(s, "final")) + leaves_table("energy", member(s, "energy")) +
                             leaves_table("particles", particles) + leaves_table("watchdog", member(s, "watchdog")) +
                             leaves_table("time", member(s, "time"));
  return tag("section", tag("h2", "Closing numbers") + terms_line(member(s, "terms")) + tag("div", tables, "class=tables"));
}

std::string media_section(const RunReport& r) {
  std::string out;
  for (const std::string& p : r.plots) {
    out += tag("figure", "<img class=plot src=\"" + html_escape(p) + "\" alt=\"" + html_escape(p) + "\">" +
                             tag("figcaption", html_escape(p)));
  }
  if (!out.empty()) out = tag("section", tag("h2", "Plots") + out);
  if (!r.video.empty()) {
    const std::string v = html_escape(r.video);
    out += tag("section", tag("h2", "Video") + "<video controls preload=metadata src=\"" + v + "\">" +
                              tag("a", v, "href=\"" + v + "\"") + "</video>" + tag("p", tag("a", v, "href=\"" + v + "\"")));
  }
  std::string strip;
  for (const std::string& f : r.frames) {
    strip += tag("figure", tag("a", "<img src=\"" + html_escape(f) + "\" alt=\"" + html_escape(f) + "\">",
                               "href=\"" + html_escape(f) + "\"") + tag("figcaption", html_escape(f)));
  }
  if (!strip.empty()) out += tag("section", tag("h2", "Frames") + tag("div", strip, "class=strip"));
  return out;
}

std::string parameters_section(const json& s) {
  json settings = member(s, "settings");
  if (!settings.is_object()) return "";
  for (const char* k : {"name", "description", "lesson"}) settings.erase(k);
  return tag("section", tag("h2", "Scene parameters") +
                            tag("details", tag("summary", "the effective scene (summary.json &ldquo;settings&rdquo;)") +
                                               leaves_table("", settings, "params")));
}

std::string commands_section(const RunReport& r) {
  std::string lines;
  for (const std::string& c : r.commands) lines += html_escape(c) + "\n";
  return tag("section", tag("h2", "Reproduce") + tag("pre", lines));
}

}  // namespace

std::string report_html(const RunReport& r) {
  const json& s = r.summary;
  const std::string name = text(s["scene"], "name");
  const std::string head = "<meta charset=utf-8><meta name=viewport content=\"width=device-width\">" +
                           tag("title", "debrisbox report: " + name) + tag("style", kStyle);
  const std::string body = header(r) + lesson_section(s) + paper_section(s) + numbers_section(s) + media_section(r) +
                           parameters_section(s) + commands_section(r);
  return "<!DOCTYPE html>\n" + tag("html", tag("head", head) + tag("body", body), "lang=en") + "\n";
}

}  // namespace debrisbox
