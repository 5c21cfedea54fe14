// The progress line of a sweep on stderr: runs done of the total, failures, runs going, elapsed time and an
// estimate of the time left (the elapsed time per finished run times the runs left, which accounts for the
// runs going at once). On a terminal the line is redrawn in place; otherwise (a log file) one line is written
// as each run ends, naming it and its exit status. Silent with --quiet.
#pragma once

#include <chrono>
#include <cstddef>
#include <string>

namespace debrisbox {

class SweepProgress {
 public:
  SweepProgress(std::size_t total, bool enabled);

  // The run in `folder` ended with exit status `status`; `failed` unless it finished and its summary was read.
  void finished(const std::string& folder, int status, bool failed, std::size_t running);
  // Redraws the terminal line (at most 4 times a second).
  void tick(std::size_t running);
  // Ends the terminal line.
  void close();
  std::size_t failures() const { return failed_; }

 private:
  std::string line(std::size_t running) const;
  std::size_t total_, done_ = 0, failed_ = 0;
  bool enabled_, terminal_, drawn_ = false;
  std::chrono::steady_clock::time_point start_, last_;
};

// "42 s", "3 min 05 s", "2 h 07 min".
std::string format_duration(double seconds);

}  // namespace debrisbox
