// A teaching demo's measure: the observer that computes the number its lesson is about (docs/demos/).
//
// Each measure is one file of src/observers/lessons/ and one entry of lesson_measures.cpp's table. A measure records what
// it needs while the run goes (on_row, or on_step for what happens between output times), keeps a table that
// becomes lesson.csv (its first column is the plot's x axis, every other a curve: plots/run_figures.cpp draws
// it as lesson.png) and, at the end, says what it found: summary.json's "lesson" block is the scene's words
// (scene.h: LessonSettings) with the measure's "measured" object beside them:
//   {"quantity": what the number is, "unit": SI unit or "1", "value": the number (null when it could not be
//    measured, with "why"), "expected_value": the lesson's number where the measure can compute it, ...}
// Its state (the table and its own) goes into checkpoints like every observer's.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "io/table_writer.h"
#include "observers/observer.h"
#include "scene/scene.h"

namespace debrisbox {

class LessonMeasure : public Observer {
 public:
  // `columns`: lesson.csv's header, SI units in the names (time_s, height_m, ...).
  LessonMeasure(const Scene& scene, std::filesystem::path out_dir, std::string provenance,
                const std::vector<std::string>& columns);

  std::string name() const final { return "lesson"; }
  void write_files(const Simulation&, Stage) final;
  void summarise(const Simulation& sim, nlohmann::json& summary, nlohmann::json& process) const final;
  void save(BinaryWriter& out) const final;
  void restore(BinaryReader& in) final;

 protected:
  // What the measure found at the end of the run (see above). `summary` is summary.json as far as it is
  // written when the lesson is summarised: the run's own blocks (time with dt over the critical step,
  // watchdog, ...) and those of the observers before it (wall probes, analyses), so that a measure reads a
  // number the program already computes instead of computing it twice.
  virtual nlohmann::json measured(const Simulation& sim, const nlohmann::json& summary) const = 0;
  // The measure's own state beyond the table, exactly (CBOR keeps every double).
  virtual nlohmann::json own_state() const = 0;
  virtual void restore_own_state(const nlohmann::json& state) = 0;
  // One row of lesson.csv, as many values as columns.
  void add_row(const std::vector<double>& values);
  // Empties lesson.csv's table (a measure whose table is a profile of the latest state, not a time series).
  void clear_rows() { rows_.clear(); }

  const Scene& scene() const { return scene_; }

 private:
  const Scene& scene_;
  std::filesystem::path out_dir_;
  std::string provenance_;
  TableWriter table_;
  std::vector<std::vector<double>> rows_;
};

}  // namespace debrisbox
