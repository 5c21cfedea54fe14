// The HTML page of a run (src/app/report/report_html.h) from a hand-made RunReport: one self-contained document,
// the header's numbers, the lesson and the paper's values when the run has them, the closing numbers, the media as
// relative links, the parameters and the commands, and every string from the run escaped.
#include "app/report/report_html.h"

#include <gtest/gtest.h>

#include <string>

#include "app/report/run_report.h"
#include "unit/support/expect.h"

namespace debrisbox {
namespace {

RunReport report(const std::string& extra = "") {
  RunReport r;
  r.summary = nlohmann::json::parse(R"({"version": "0.5.0", "scene": {"name": "dam <break>", "file": "dam.json",
      "hash": "0123456789abcdef"}, "time": {"from": 0, "to": 12.5}, "steps": 50000, "stopped_by": "end time",
      "settings": {"description": "a \"dam\" & a flow", "density": 2500, "name": "dam"},
      "terms": {"water_drag": true, "global_damping": false},
      "final": {"mean_speed": 1.5}, "particles": {"count": 3, "departures": {"count": 1, "first": [{"particle": 2}]}})" +
                                    extra + "}");
  r.plots = {"plots/velocity.png"};
  r.video = "dam.mp4";
  r.frames = {"frames/frame_00000.png"};
  r.commands = {"debrisbox dam.json --set '/description=a<b'"};
  return r;
}

TEST(ReportHtml, ItIsOneDocumentWithTheRunsHeader) {
  const std::string html = report_html(report());
  EXPECT_EQ(html.rfind("<!DOCTYPE html>\n<html lang=en><head><meta charset=utf-8>", 0), 0u);
  EXPECT_EQ(html.substr(html.size() - 15), "</body></html>\n");
  EXPECT_CONTAINS(html, "<title>debrisbox report: dam &lt;break&gt;</title>");
  EXPECT_CONTAINS(html, "<h1>dam &lt;break&gt;</h1>");
  EXPECT_CONTAINS(html, "<p class=lead>a &quot;dam&quot; &amp; a flow</p>");
  EXPECT_CONTAINS(html, "debrisbox 0.5.0 &middot; scene file dam.json &middot; hash 0123456789abcdef &middot; t = 0 to "
                        "12.5 s, 50000 steps, stopped by end time");
  EXPECT_EQ(html.find("<script"), std::string::npos);
  EXPECT_EQ(html.find("http"), std::string::npos) << "nothing from the network";
}

TEST(ReportHtml, TheClosingNumbersAndTermsAreTables) {
  const std::string html = report_html(report());
  EXPECT_CONTAINS(html, "<b>Model terms:</b> <span class=");
  EXPECT_CONTAINS(html, "<span class=on>water_drag on</span>");
  EXPECT_CONTAINS(html, "<span class=off>global_damping off</span>");
  EXPECT_CONTAINS(html, "<caption>final</caption><tr><td>mean_speed</td><td class=n>1.5</td></tr>");
  EXPECT_CONTAINS(html, "<tr><td>departures/count</td><td class=n>1</td></tr>");
  EXPECT_EQ(html.find("departures/first"), std::string::npos) << "the list of departures left out";
}

TEST(ReportHtml, MediaAreRelativeLinksAndTheCommandsAreEscaped) {
  const std::string html = report_html(report());
  EXPECT_CONTAINS(html, "<img class=plot src=\"plots/velocity.png\"");
  EXPECT_CONTAINS(html, "<video controls preload=metadata src=\"dam.mp4\">");
  EXPECT_CONTAINS(html, "<a href=\"frames/frame_00000.png\"><img src=\"frames/frame_00000.png\"");
  EXPECT_CONTAINS(html, "<h2>Reproduce</h2><pre>debrisbox dam.json --set &#39;/description=a&lt;b&#39;\n</pre>");
  EXPECT_CONTAINS(html, "<tr><td>density</td><td class=n>2500</td></tr>") << "the parameters";
  EXPECT_EQ(html.find("<td>name</td>"), std::string::npos) << "the name is the header's";
  RunReport bare = report();
  bare.plots.clear();
  bare.video.clear();
  bare.frames.clear();
  const std::string plain = report_html(bare);
  for (const char* h : {"<h2>Plots</h2>", "<h2>Video</h2>", "<h2>Frames</h2>", "<h2>Lesson</h2>", "<h2>Beside the paper</h2>"}) {
    EXPECT_EQ(plain.find(h), std::string::npos) << h;
  }
}

TEST(ReportHtml, ALessonShowsItsNumberAndWhatWasExpected) {
  const std::string html = report_html(report(R"(, "lesson": {"question": "How far?", "expected": "about 3 m",
      "source": "a closed form", "page": "docs/demos/far.md",
      "measured": {"quantity": "run-out", "unit": "m", "value": 2.9, "expected_value": 3,
                   "steps": [{"t": 1, "x": 2}, {"t": 2, "y": 4}], "spread": 0.1}})"));
  EXPECT_CONTAINS(html, "<h2>Lesson</h2><p class=question>How far?</p><p class=quantity>Measured: run-out</p>");
  EXPECT_CONTAINS(html, "<p class=number id=lesson-value>2.9 <span class=unit>m</span></p><p>Expected value: <b>3</b></p>"
                        "<p><b>Expected:</b> about 3 m</p><p><b>Source:</b> a closed form</p><p><b>Page:</b> "
                        "docs/demos/far.md</p>");
  // A list of records is one table, its columns the union of their keys; the other findings a table of leaves.
  EXPECT_CONTAINS(html, "<h3>steps</h3><div class=wide><table><tr><th>t</th><th>x</th><th>y</th></tr><tr><td class=n>1"
                        "</td><td class=n>2</td><td class=n></td></tr>");
  EXPECT_CONTAINS(html, "<table><tr><td>spread</td><td class=n>0.1</td></tr></table></section>");
}

}  // namespace
}  // namespace debrisbox
