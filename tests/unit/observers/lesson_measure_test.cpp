// The lesson measure's base (src/observers/lesson_measure.h): lesson.csv as a provenance line, the columns and
// one line per row (%.9g), written whole; summary.json's lesson block as the scene's words with the measure's
// "measured" beside them, computed with the summary written so far; the table and the measure's own state
// through a checkpoint exactly; a row of the wrong width and a state it did not write refused.
#include "observers/lesson_measure.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "model/scene_particles.h"
#include "scene/load_scene.h"
#include "unit/observers/lesson_feed.h"
#include "unit/support/temp_dir.h"

namespace debrisbox {
namespace {

using test_support::TempDir;

// A measure that counts its rows: lesson.csv is (time, rows so far); measured is the count and what it saw of
// the summary written before it.
class RowCount : public LessonMeasure {
 public:
  RowCount(const Scene& scene, std::filesystem::path out_dir)
      : LessonMeasure(scene, std::move(out_dir), "debrisbox test, scene lesson.json", {"time_s", "rows_1"}) {}

  void on_row(const Simulation& sim) override {
    ++rows_;
    add_row({sim.time(), static_cast<double>(rows_)});
  }
  void add(const std::vector<double>& values) { add_row(values); }
  void clear() { clear_rows(); }

 protected:
  nlohmann::json measured(const Simulation& sim, const nlohmann::json& summary) const override {
    return {{"value", rows_}, {"time_s", sim.time()}, {"dt_ratio_seen", summary.at("time").at("dt_ratio")}};
  }
  nlohmann::json own_state() const override { return rows_; }
  void restore_own_state(const nlohmann::json& state) override { rows_ = state.get<int>(); }

 private:
  int rows_ = 0;
};

Scene one_disk_scene() {
  return test_support::load_lesson_scene(R"(
    "particles": {"list": [{"position": [0, 1], "radius": 0.1}]},
    "contact": {"particle_particle": {"kn": 1e6, "ks": 5e5, "mu": 0.5, "restitution": 0.5}},
    "time": {"dt": 1e-4, "end": 1})",
                                         "step_stability", R"({"threshold": [1, 2]})");
}

std::string read_text(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(LessonMeasure, WritesLessonCsvAsProvenanceColumnsAndRows) {
  const Scene scene = one_disk_scene();
  const TempDir dir("lesson_measure");
  RowCount m(scene, dir.path());
  const ParticleState s = initial_state(scene);
  m.on_row(*make_simulation(scene, s, 0.0));
  m.on_row(*make_simulation(scene, s, 0.05));
  m.add({1.0 / 3.0, 1e-12});
  m.write_files(*make_simulation(scene, s, 0.05), Observer::Stage::checkpoint);
  EXPECT_EQ(read_text(dir / "lesson.csv"),
            "# debrisbox test, scene lesson.json\ntime_s,rows_1\n0,1\n0.05,2\n0.333333333,1e-12\n");
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir.path()), std::filesystem::directory_iterator()), 1)
      << "the file is written whole: no temporary file is left beside it";
}

TEST(LessonMeasure, TheEndRewritesTheFileAndAClearedTableKeepsOnlyTheHeader) {
  const Scene scene = one_disk_scene();
  const TempDir dir("lesson_measure");
  RowCount m(scene, dir.path());
  const auto sim = make_simulation(scene, initial_state(scene), 0.5);
  m.on_row(*sim);
  m.write_files(*sim, Observer::Stage::checkpoint);
  m.clear();
  m.write_files(*sim, Observer::Stage::end);
  EXPECT_EQ(read_text(dir / "lesson.csv"), "# debrisbox test, scene lesson.json\ntime_s,rows_1\n");
}

TEST(LessonMeasure, ARowOfTheWrongWidthIsRefusedAndNotKept) {
  const Scene scene = one_disk_scene();
  const TempDir dir("lesson_measure");
  RowCount m(scene, dir.path());
  EXPECT_THROW(m.add({1.0}), std::logic_error);
  EXPECT_THROW(m.add({1.0, 2.0, 3.0}), std::logic_error);
  m.write_files(*make_simulation(scene, initial_state(scene), 0.0), Observer::Stage::end);
  EXPECT_EQ(read_text(dir / "lesson.csv"), "# debrisbox test, scene lesson.json\ntime_s,rows_1\n");
}

TEST(LessonMeasure, SummaryHoldsTheScenesWordsAndWhatTheMeasureFound) {
  const Scene scene = one_disk_scene();
  RowCount m(scene, {});
  const auto sim = make_simulation(scene, initial_state(scene), 0.25);
  m.on_row(*sim);
  m.on_row(*sim);
  nlohmann::json summary = {{"time", {{"dt_ratio", 0.125}}}};
  nlohmann::json process = nlohmann::json::object();
  EXPECT_EQ(m.name(), "lesson");
  m.summarise(*sim, summary, process);
  const nlohmann::json& l = summary.at("lesson");
  EXPECT_EQ(l.at("page"), "docs/demos/x.md");
  EXPECT_EQ(l.at("question"), "q?");
  EXPECT_EQ(l.at("expected"), "e");
  EXPECT_EQ(l.at("source"), "s");
  EXPECT_EQ(l.at("measure"), "step_stability");
  EXPECT_EQ(l.at("parameters"), nlohmann::json::parse(R"({"threshold": [1, 2]})"));
  EXPECT_EQ(l.at("measured"), nlohmann::json::parse(R"({"value": 2, "time_s": 0.25, "dt_ratio_seen": 0.125})"));
  EXPECT_TRUE(process.empty()) << "a lesson describes the run, not the process";
}

TEST(LessonMeasure, TheTableAndItsOwnStateGoThroughACheckpointExactly) {
  const Scene scene = one_disk_scene();
  const TempDir dir("lesson_measure"), resumed_dir("lesson_measure_resumed");
  RowCount m(scene, dir.path()), resumed(scene, resumed_dir.path());
  const ParticleState s = initial_state(scene);
  m.on_row(*make_simulation(scene, s, 0.1));
  m.add({0.1 + 0.2, 1.0 / 7.0});  // doubles that %.9g and a text state would round
  BinaryWriter out;
  m.save(out);
  BinaryReader in(out.bytes(), "checkpoint");
  resumed.restore(in);
  const auto later = make_simulation(scene, s, 0.2);
  m.on_row(*later);
  resumed.on_row(*later);
  m.write_files(*later, Observer::Stage::end);
  resumed.write_files(*later, Observer::Stage::end);
  EXPECT_EQ(read_text(resumed_dir / "lesson.csv"), read_text(dir / "lesson.csv"));
  BinaryWriter again, again_resumed;
  m.save(again);
  resumed.save(again_resumed);
  EXPECT_EQ(again_resumed.bytes(), again.bytes()) << "every double's bits, the count of rows too";
}

TEST(LessonMeasure, AStateItDidNotWriteIsRefused) {
  const Scene scene = one_disk_scene();
  RowCount m(scene, {});
  using nlohmann::json;
  const json foreign_states[] = {json::array({1, 2}), json{{"rows", json::array()}}, json{{"own", 3}}};
  for (const json& foreign : foreign_states) {
    BinaryWriter out;
    save_json(out, foreign);
    BinaryReader in(out.bytes(), "checkpoint");
    EXPECT_THROW(m.restore(in), std::runtime_error) << foreign.dump();
  }
}

}  // namespace
}  // namespace debrisbox
