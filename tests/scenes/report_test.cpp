// `debrisbox report RUN_DIR` as a reader meets it: the page of the restitution ladder demo (written by the run
// itself, since it has frames) opened in a real browser, headless Chromium. The screenshot is not blank, the
// DOM after load holds the title, the scene's name and the lesson's measured number, every string from the run
// is escaped, and every image and the video the page links to is a file of the run that decodes (PNG
// signature; ffprobe gives the MP4 a duration). A folder without summary.json is refused, exit 2, naming it.
// Chromium is part of the set-up (CI installs it): without it the test fails.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "cli_fixture.h"
#include "common/format.h"

namespace debrisbox {
namespace {

using testing::run_cli;
using testing::ScratchDir;
using testing::slurp;
namespace fs = std::filesystem;

const std::string kDescription = "A <script>alert(1)</script> & \"quoted\" description";

bool has_program(const std::string& name) { return std::system(("command -v " + name + " >/dev/null 2>&1").c_str()) == 0; }

int shell(const std::string& cmd) { return std::system(cmd.c_str()); }

// Headless Chromium on `page`: its screenshot (1200 x 3000) and its DOM after load, in `dir`.
void open_in_chromium(const ScratchDir& dir, const fs::path& page) {
  const std::string common = "timeout 180 chromium --headless=new --no-sandbox --disable-gpu --hide-scrollbars "
                             "--user-data-dir='" + (dir / "chromium-profile").string() + "' --window-size=1200,3000 ";
  const std::string url = "'file://" + fs::absolute(page).string() + "'";
  ASSERT_EQ(shell(common + "--screenshot='" + (dir / "shot.png").string() + "' " + url + " > /dev/null 2>&1"), 0);
  ASSERT_EQ(shell(common + "--dump-dom " + url + " > '" + (dir / "dom.html").string() + "' 2> /dev/null"), 0);
}

// How many distinct colours the PNG has (decoded to RGB by ffmpeg); 0 when it cannot be decoded.
std::size_t distinct_colours(const ScratchDir& dir, const fs::path& png, std::size_t expected_pixels) {
  const fs::path raw = dir / "shot.rgb";
  if (shell("ffmpeg -v error -y -i '" + png.string() + "' -f rawvideo -pix_fmt rgb24 '" + raw.string() + "'") != 0) return 0;
  const std::string bytes = slurp(raw);
  EXPECT_EQ(bytes.size(), 3 * expected_pixels);
  std::set<unsigned> colours;
  for (std::size_t i = 0; i + 2 < bytes.size(); i += 3) {
    colours.insert(static_cast<unsigned char>(bytes[i]) << 16 | static_cast<unsigned char>(bytes[i + 1]) << 8 |
                   static_cast<unsigned char>(bytes[i + 2]));
  }
  return colours.size();
}

// The src of every `element` in the DOM. (A plain scan: GCC 12's <regex> trips -Wmaybe-uninitialized in the
// sanitizer build.)
std::vector<std::string> sources(const std::string& dom, const std::string& element) {
  std::vector<std::string> out;
  const std::string open = "<" + element;
  for (std::size_t at = dom.find(open); at != std::string::npos; at = dom.find(open, at + 1)) {
    const std::size_t after = at + open.size();
    if (after >= dom.size() || !(dom[after] == ' ' || dom[after] == '>' || dom[after] == '/')) continue;
    const std::size_t end = dom.find('>', after);
    const std::size_t src = dom.find(" src=\"", after);
    if (src == std::string::npos || src > end) continue;
    const std::size_t first = src + 6, last = dom.find('"', first);
    if (last == std::string::npos) break;
    out.push_back(dom.substr(first, last - first));
  }
  return out;
}

double video_duration(const fs::path& mp4) {
  const fs::path out = mp4.parent_path() / ".duration";
  shell("ffprobe -v error -show_entries format=duration -of csv=p=0 '" + mp4.string() + "' > '" + out.string() + "'");
  return std::atof(slurp(out).c_str());
}

TEST(Report, LadderDemoPageOpensInChromiumWithItsLessonEveryImageAndTheVideo) {
  ASSERT_TRUE(has_program("chromium")) << "headless Chromium is needed (apt-get install chromium)";
  ASSERT_TRUE(has_program("ffprobe"));
  ScratchDir dir("report");
  const auto run = run_cli(dir, "'" + testing::source_path("scenes/demos/restitution_ladder.json") +
                                    "' -o run --set '/description=" + kDescription + "'");
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_NE(run.out.find("report: run/report.html"), std::string::npos) << run.out;
  const auto again = run_cli(dir, "report run");
  ASSERT_EQ(again.status, 0) << again.err;
  EXPECT_EQ(again.out, "report: run/report.html\n");
  const auto summary = nlohmann::json::parse(slurp(dir / "run/summary.json"));

  open_in_chromium(dir, dir / "run/report.html");
  EXPECT_GT(distinct_colours(dir, dir / "shot.png", 1200 * 3000), 200u) << "a blank screenshot";
  const std::string dom = slurp(dir / "dom.html");
  EXPECT_NE(dom.find("<title>debrisbox report: restitution_ladder</title>"), std::string::npos);
  EXPECT_NE(dom.find("<h1>restitution_ladder</h1>"), std::string::npos);
  const std::string value = format_number(summary["lesson"]["measured"]["value"].get<double>());
  EXPECT_NE(dom.find("id=\"lesson-value\">" + value), std::string::npos) << value;
  EXPECT_NE(dom.find(summary["lesson"]["question"].get<std::string>()), std::string::npos);
  EXPECT_EQ(dom.find("<script"), std::string::npos) << "a string of the run was not escaped";
  EXPECT_NE(dom.find("&lt;script&gt;alert(1)&lt;/script&gt; &amp;"), std::string::npos);
  EXPECT_NE(dom.find("--set '/description=A &lt;script&gt;"), std::string::npos) << "the reproducing command";

  const std::vector<std::string> images = sources(dom, "img");
  EXPECT_GE(images.size(), 9u) << "plots/lesson.png and a strip of eight frames";
  EXPECT_NE(std::find(images.begin(), images.end(), "plots/lesson.png"), images.end());
  for (const std::string& src : images) {
    EXPECT_EQ(slurp(dir / "run" / src).substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8)) << src << " does not load";
  }
  const std::vector<std::string> videos = sources(dom, "video");
  ASSERT_EQ(videos.size(), 1u);
  EXPECT_EQ(videos[0], "restitution_ladder.mp4");
  EXPECT_NE(dom.find("<video controls"), std::string::npos);
  EXPECT_GT(video_duration(dir / "run" / videos[0]), 0.5);
}

TEST(Report, AFolderThatIsNotARunIsRefusedNamingIt) {
  ScratchDir dir("report-none");
  fs::create_directories(dir / "empty");
  const auto r = run_cli(dir, "report empty");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("empty is not a finished run: it holds no summary.json"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "empty/report.html"));
}

}  // namespace
}  // namespace debrisbox
