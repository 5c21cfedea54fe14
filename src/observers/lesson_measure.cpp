#include "observers/lesson_measure.h"

#include <stdexcept>

#include "io/atomic_file.h"
#include "io/table_writer.h"

namespace debrisbox {

namespace {

// The measure names the columns, their units in the names; every value is a number.
TableWriter lesson_table(const std::vector<std::string>& names) {
  std::vector<TableColumn> columns;
  for (const std::string& name : names) columns.push_back(number_column(name, "", "%.9g"));
  return TableWriter(std::move(columns));
}

}  // namespace

LessonMeasure::LessonMeasure(const Scene& scene, std::filesystem::path out_dir, std::string provenance,
                             const std::vector<std::string>& columns)
    : scene_(scene), out_dir_(std::move(out_dir)), provenance_(std::move(provenance)), table_(lesson_table(columns)) {}

void LessonMeasure::add_row(const std::vector<double>& values) {
  // Refused here rather than when the file is written, so that the error points at the measure's step.
  if (values.size() != table_.columns().size()) throw std::logic_error("lesson.csv: a row of the wrong width");
  rows_.push_back(values);
}

void LessonMeasure::write_files(const Simulation&, Stage) {
  TableText csv(table_);
  for (const std::vector<double>& row : rows_) csv.add(std::vector<TableCell>(row.begin(), row.end()));
  write_file_atomically(out_dir_ / "lesson.csv", csv_comments({provenance_}) + csv.text());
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
