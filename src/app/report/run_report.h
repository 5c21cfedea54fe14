// `debrisbox report RUN_DIR`: one HTML page of a finished run (report.html in the run folder), for reading
// offline or showing on a projector: the scene, its parameters and terms, the closing numbers, the paper's
// values beside ours, a demo's lesson, the plots, the video and a strip of frames (relative links to the
// run's own files), and the commands that reproduce it. This file gathers what the page shows; report_html.h
// writes it.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

namespace debrisbox {

// A folder that holds no summary.json (not a finished run); what() names the folder.
class NotARunError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// What the page of a run shows; file names are relative to the run folder.
struct RunReport {
  std::filesystem::path dir;
  nlohmann::json summary;
  std::vector<std::string> plots;     // plots/*.png, sorted
  std::string video;                  // the run's MP4, empty without one
  std::vector<std::string> frames;    // about eight frames/*.png, first to last
  std::vector<std::string> commands;  // the shell commands that reproduce the run and this page
};

// Reads the run in `dir`; NotARunError without summary.json, std::runtime_error when it cannot be parsed.
RunReport gather_run_report(const std::filesystem::path& dir);

// Writes `dir`/report.html atomically and returns its path.
std::filesystem::path write_run_report(const std::filesystem::path& dir);

// The command: writes the page, prints "report: PATH"; exit 2 for a folder that is not a run.
int report_command(const std::string& run_dir);

}  // namespace debrisbox
