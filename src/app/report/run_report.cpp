#include "app/report/run_report.h"

#include <algorithm>
#include <cmath>
#include <iostream>

#include "app/exit_status.h"
#include "app/report/report_html.h"
#include "common/format.h"
#include "io/atomic_file.h"

namespace debrisbox {

namespace fs = std::filesystem;

namespace {

constexpr std::size_t kFrameStrip = 8;  // frames shown in the strip

// The names of the files in `dir`/`sub` ending in `ext`, as `sub`/NAME, sorted.
std::vector<std::string> files_in(const fs::path& dir, const std::string& sub, const std::string& ext) {
  std::vector<std::string> out;
  std::error_code ec;
  for (const fs::directory_entry& e : fs::directory_iterator(dir / sub, ec)) {
    const std::string name = e.path().filename().string();
    if (e.is_regular_file() && e.path().extension() == ext && name[0] != '.') out.push_back(sub + "/" + name);
  }
  std::sort(out.begin(), out.end());
  return out;
}

// About kFrameStrip frames spread evenly from the first to the last.
std::vector<std::string> frame_strip(const std::vector<std::string>& frames) {
  if (frames.size() <= kFrameStrip) return frames;
  std::vector<std::string> out;
  for (std::size_t k = 0; k < kFrameStrip; ++k) out.push_back(frames[k * (frames.size() - 1) / (kFrameStrip - 1)]);
  return out;
}

// The MP4 the summary names, inside the run folder (it was written there under the scene's name).
std::string video_of(const fs::path& dir, const nlohmann::json& summary) {
  const nlohmann::json frames = summary.value("frames", nlohmann::json::object());
  const std::string named = frames.is_object() ? frames.value("video", std::string()) : std::string();
  if (named.empty()) return {};
  const std::string file = fs::path(named).filename().string();
  std::error_code ec;
  return fs::is_regular_file(dir / file, ec) ? file : std::string();
}

// `text` as one shell word.
std::string shell_word(const std::string& text) {
  if (!text.empty() && text.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_-./=:+,") ==
                           std::string::npos) {
    return text;
  }
  std::string out = "'";
  for (char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

// `debrisbox SCENE [--set ...] [--until T]`, from what the summary records. Into the default folder, so that
// the page does not depend on where the run was written (a run resumed elsewhere writes the same page).
std::string run_command_line(const nlohmann::json& s) {
  std::string cmd = "debrisbox " + shell_word(s.at("scene").value("file", std::string("SCENE.json")));
  for (const nlohmann::json& o : s.at("scene").value("overrides", nlohmann::json::array())) {
    cmd += " --set " + shell_word(o.get<std::string>());
  }
  const double to = s.value("time", nlohmann::json::object()).value("to", 0.0);
  const nlohmann::json end = s.value("settings", nlohmann::json::object()).value("time", nlohmann::json::object());
  if (s.value("stopped_by", std::string()) == "end time" && end.contains("end") && end["end"].is_number() &&
      std::abs(end["end"].get<double>() - to) > 1e-9 * std::max(1.0, std::abs(to))) {
    cmd += " --until " + format_double(to, "%.9g");
  }
  return cmd;
}

}  // namespace

RunReport gather_run_report(const fs::path& dir) {
  std::error_code ec;
  if (!fs::is_regular_file(dir / "summary.json", ec)) {
    throw NotARunError(dir.string() + " is not a finished run: it holds no summary.json");
  }
  RunReport r;
  r.dir = dir;
  r.summary = nlohmann::json::parse(read_file(dir / "summary.json"));
  if (!r.summary.is_object() || !r.summary.contains("scene") || !r.summary["scene"].is_object()) {
    throw std::runtime_error((dir / "summary.json").string() + " is not a debrisbox run summary (no \"scene\")");
  }
  r.plots = files_in(dir, "plots", ".png");
  r.video = video_of(dir, r.summary);
  r.frames = frame_strip(files_in(dir, "frames", ".png"));
  const std::string name = r.summary["scene"].value("name", std::string("SCENE"));
  r.commands = {run_command_line(r.summary), "debrisbox report " + shell_word("out/" + name)};
  return r;
}

fs::path write_run_report(const fs::path& dir) {
  const fs::path path = dir / "report.html";
  write_file_atomically(path, report_html(gather_run_report(dir)));
  return path;
}

int report_command(const std::string& run_dir) {
  try {
    const fs::path path = write_run_report(run_dir);
    std::cout << "report: " << path.string() << "\n";
  } catch (const NotARunError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitBadInput;
  }
  return kExitDone;
}

}  // namespace debrisbox
