#include "plots/lesson_figure.h"

#include <string>
#include <vector>

namespace debrisbox {

namespace {

std::string label_at(const nlohmann::json* plot, const char* key, const std::string& fallback) {
  if (plot && plot->contains(key) && (*plot)[key].is_string()) return (*plot)[key].get<std::string>();
  return fallback;
}

}  // namespace

std::optional<GnuplotFigure> lesson_figure(const RunFolder& run, int height) {
  const std::optional<CsvTable> t = read_if_present(run.dir / "lesson.csv");
  if (!t || t->rows.empty() || t->columns.size() < 2) return std::nullopt;
  const nlohmann::json* plot = json_at(run.summary, {"lesson", "measured", "plot"});
  const nlohmann::json* question = json_at(run.summary, {"lesson", "question"});
  const nlohmann::json* curves = plot && plot->contains("curves") ? &(*plot)["curves"] : nullptr;
  const std::size_t n = t->columns.size() - 1;
  std::string b = "# The lesson's figure, from lesson.csv\n";
  b += "data = " + gnuplot::quote("../lesson.csv") + "\n";
  const std::string title = question && question->is_string() ? question->get<std::string>() : "lesson";
  b += "set title " + gnuplot::quote(title + " (" + run.scene + ")") + " noenhanced\n";
  b += "set xlabel " + gnuplot::quote(label_at(plot, "x", t->columns[0])) + " noenhanced\n";
  b += "set ylabel " + gnuplot::quote(label_at(plot, "y", n == 1 ? t->columns[1] : "")) + " noenhanced\n";
  b += gnuplot::top_left_key(static_cast<int>(n), height);
  b += "plot ";
  for (std::size_t c = 1; c <= n; ++c) {
    const std::string name = curves && curves->is_array() && c - 1 < curves->size() && (*curves)[c - 1].is_string()
                                 ? (*curves)[c - 1].get<std::string>()
                                 : t->columns[c];
    b += (c > 1 ? ", \\\n     " : "") + std::string("data using ") + gnuplot::quote(t->columns[0]) + ":" +
         gnuplot::quote(t->columns[c]) + " with lines lw 2 title " + gnuplot::quote(name) + " noenhanced";
  }
  b += "\n";
  return GnuplotFigure{"lesson", b};
}

}  // namespace debrisbox
