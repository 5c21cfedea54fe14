#include "plots/figure_inputs.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <system_error>
#include <vector>

#include "common/format.h"
#include "io/atomic_file.h"

namespace debrisbox {

namespace fs = std::filesystem;

namespace {

// The scene name in a provenance line "debrisbox 0.1.0, scene NAME (file, hash ...)".
std::string scene_from_provenance(const std::string& provenance) {
  const std::string key = ", scene ";
  const std::size_t at = provenance.find(key);
  if (at == std::string::npos) return {};
  const std::size_t begin = at + key.size();
  const std::size_t end = provenance.find_first_of(" (,", begin);
  return provenance.substr(begin, end == std::string::npos ? std::string::npos : end - begin);
}

// Without a summary (a run cut short), the provenance line every CSV starts with names the scene.
std::string scene_from_csvs(const fs::path& dir) {
  std::string scene;
  std::error_code ec;
  for (const char* f : {"mean_velocity.csv", "series.csv", "flow_metrics.csv", "head_radii.csv"}) {
    if (!scene.empty()) break;
    if (!fs::exists(dir / f, ec)) continue;
    std::istringstream in(read_file(dir / f));
    std::string line;
    std::getline(in, line);
    scene = scene_from_provenance(line);
  }
  return scene;
}

}  // namespace

RunFolder load_run_folder(const fs::path& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) {
    throw std::runtime_error("cannot plot " + dir.string() + ": not a run folder (no such directory)");
  }
  RunFolder run;
  run.dir = dir;
  const fs::path summary = dir / "summary.json";
  if (fs::exists(summary, ec)) {
    try {
      run.summary = nlohmann::json::parse(read_file(summary));
    } catch (const nlohmann::json::exception& e) {
      throw std::runtime_error(summary.string() + " is not valid JSON: " + e.what());
    }
    if (const nlohmann::json* n = json_at(run.summary, {"scene", "name"}); n && n->is_string()) {
      run.scene = n->get<std::string>();
    }
  }
  if (run.scene.empty()) run.scene = scene_from_csvs(dir);
  if (run.scene.empty()) run.scene = fs::absolute(dir).lexically_normal().filename().string();
  if (run.scene.empty()) run.scene = "run";
  run.deposition = json_at(run.summary, {"analysis", "deposit"}) != nullptr;
  return run;
}

std::optional<CsvTable> read_if_present(const fs::path& path) {
  std::error_code ec;
  if (!fs::exists(path, ec)) return std::nullopt;
  return read_csv_table(path);
}

const nlohmann::json* json_at(const nlohmann::json& j, std::initializer_list<const char*> path) {
  const nlohmann::json* p = &j;
  for (const char* k : path) {
    if (!p->is_object() || !p->contains(k)) return nullptr;
    p = &(*p)[k];
  }
  return p;
}

double number_at(const nlohmann::json& j, std::initializer_list<const char*> path) {
  const nlohmann::json* p = json_at(j, path);
  return p && p->is_number() ? p->get<double>() : NAN;
}

bool any_value(const CsvTable& t, const std::string& column, const std::string& count) {
  const std::vector<double> v = t.values(column);
  const std::vector<double> n = count.empty() ? std::vector<double>(v.size(), 1.0) : t.values(count);
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (std::isfinite(v[i]) && n[i] > 0) return true;
  }
  return false;
}

bool drawable(const LineFit& line) { return std::isfinite(line.intercept) && std::isfinite(line.slope); }

LineFit head_line(const RunFolder& run, const CsvTable& radii, const char* which, const std::string& column) {
  LineFit line;
  line.intercept = number_at(run.summary, {"analysis", "segregation", which, "intercept_m"});
  line.slope = number_at(run.summary, {"analysis", "segregation", which, "slope_m_per_rank"});
  if (drawable(line)) return line;
  return fit_line(radii.values("rank"), radii.values(column));
}

double max_rank(const CsvTable& radii) {
  double n = 0;
  for (double r : radii.values("rank")) {
    if (std::isfinite(r)) n = std::max(n, r);
  }
  return n;
}

std::string head_line_title(const std::string& what, const LineFit& line) {
  return what + ": r = " + format_double(line.intercept, "%.4f") + " m " + format_double(line.slope, "%+.2e") +
         " m x rank";
}

}  // namespace debrisbox
