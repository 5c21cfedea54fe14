#include "observers/lesson_measure.h"

#include <stdexcept>

#include "common/format.h"
#include "io/atomic_file.h"

namespace debrisbox {

LessonMeasure::LessonMeasure(const Scene& scene, std::filesystem::path out_dir, std::string provenance,
                             std::vector<std::string> columns)
    : scene_(scene), out_dir_(std::move(out_dir)), provenance_(std::move(provenance)), columns_(std::move(columns)) {}

void LessonMeasure::add_row(const std::vector<double>& values) {
  if (values.size() != columns_.size()) throw std::logic_error("lesson.csv: a row of the wrong width");
  rows_.push_back(values);
}

void LessonMeasure::write_files(const Simulation&, Stage) {
  std::string csv = "# " + provenance_ + "\n";
  for (std::size_t c = 0; c < columns_.size(); ++c) csv += (c ? "," : "") + columns_[c];
  csv += "\n";
  for (const std::vector<double>& row : rows_) {
    for (std::size_t c = 0; c < row.size(); ++c) csv += (c ? "," : "") + format_double(row[c], "%.9g");
    csv += "\n";
  }
  write_file_atomically(out_dir_ / "lesson.csv", csv);
}

void LessonMeasure::summarise(const Simulation& sim, nlohmann::json& summary, nlohmann::json&) const {
  const LessonSettings& l = *scene_.lesson;
  summary["lesson"] = {{"page", l.page},         {"question", l.question}, {"expected", l.expected},
                       {"source", l.source},     {"measure", l.measure},   {"parameters", l.parameters},
                       {"measured", measured(sim, summary)}};
}

void LessonMeasure::save(BinaryWriter& out) const {
  save_json(out, {{"rows", rows_}, {"own", own_state()}});
}

void LessonMeasure::restore(BinaryReader& in) {
  const nlohmann::json state = restore_json(in);
  if (!state.is_object() || !state.contains("rows") || !state.contains("own")) {
    throw std::runtime_error("the lesson measure's state is not one this program wrote");
  }
  rows_ = state["rows"].get<std::vector<std::vector<double>>>();
  restore_own_state(state["own"]);
}

}  // namespace debrisbox
