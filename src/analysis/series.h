// series.csv: one row per output interval with the flow's bulk numbers.
#pragma once

#include <string>
#include <vector>

#include "scene/scene.h"
#include "sim/simulation.h"

namespace debrisbox {

struct SeriesRow {
  double time = 0.0;              // s
  double kinetic_energy = 0.0;    // J per metre of depth
  double mean_speed = 0.0;        // m/s over mobile, alive particles
  double max_speed = 0.0;         // m/s
  double front = 0.0;             // m, max over mobile particles of x·front_direction
  std::int64_t contacts = 0;      // touching contacts (pairs and walls)
  double max_overlap_ratio = 0.0; // overlap / smaller radius
  std::int64_t alive = 0;         // particles still in the domain
};

SeriesRow measure_series_row(const Simulation& sim, Vec2d front_direction);

class Series {
 public:
  static std::string header();
  void add(const SeriesRow& row);
  // The CSV text: a provenance comment line, the header, then every row.
  std::string csv(const std::string& provenance) const;
  // Rows are kept as text so that a resumed run reproduces the file byte for byte.
  const std::vector<std::string>& lines() const { return lines_; }
  void set_lines(std::vector<std::string> lines) { lines_ = std::move(lines); }
  const SeriesRow& last() const { return last_; }

 private:
  std::vector<std::string> lines_;
  SeriesRow last_;
};

}  // namespace debrisbox
