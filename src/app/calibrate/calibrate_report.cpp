#include "app/calibrate/calibrate_report.h"

#include <cmath>
#include <iostream>

#include <nlohmann/json.hpp>

#include "app/chain/chain_overrides.h"
#include "app/chain/scene_plan.h"
#include "io/atomic_file.h"
#include "io/table_writer.h"
#include "plots/gnuplot.h"
#include "scene/scene_json.h"
#include "version.h"

namespace debrisbox {

namespace fs = std::filesystem;

namespace {

using gnuplot::number;
using gnuplot::quote;

TableWriter points_table(const CalibrationSpec& spec) {
  std::vector<TableColumn> c = {integer_column("round"), integer_column("point")};
  for (const CalibrationParameter& p : spec.parameters) c.push_back(text_column(p.name));
  for (const CalibrationTarget& t : spec.targets) {
    c.push_back(number_column(t.name + "_mean", "", "%.9g"));
    c.push_back(number_column(t.name + "_spread", "", "%.6g"));
    c.push_back(number_column(t.name + "_miss", "1", "%.6g"));
    c.push_back(integer_column(t.name + "_met"));
  }
  c.push_back(integer_column("targets_met"));
  c.push_back(number_column("loss", "1", "%.6g"));
  c.push_back(integer_column("failed_runs"));
  return TableWriter(c);
}

std::vector<std::string> points_comments(const CalibrationSpec& spec) {
  std::string scenes, targets;
  for (const std::string& s : spec.scenes) scenes += (scenes.empty() ? "" : ", ") + s;
  for (const CalibrationTarget& t : spec.targets) {
    targets += (targets.empty() ? "" : "; ") + t.name + " (" + t.scene + ": " + t.path + ") " + t.describe();
  }
  return {std::string("debrisbox ") + kVersion + ", calibrate " + spec.name + " (" + spec.file + "): scenes " + scenes,
          "targets: " + targets,
          "columns: round, point (within its round), each parameter's value (a choice: its option), per target the "
          "seed mean, the seed spread (sample standard deviation), the miss beyond the band (in the target's scale) "
          "and met (1/0), targets_met, loss (sum of squared misses; nan: a run failed or lacks a quantity), "
          "failed_runs"};
}

}  // namespace

std::string points_csv(const CalibrationSpec& spec, const std::vector<CampaignPoint>& points) {
  TableText csv(points_table(spec));
  for (const CampaignPoint& p : points) {
    std::vector<TableCell> row = {p.round, p.index};
    for (std::size_t k = 0; k < spec.parameters.size(); ++k) row.emplace_back(spec.parameters[k].text_at(p.u[k]));
    for (const TargetResult& r : p.results) {
      row.emplace_back(r.mean);
      row.emplace_back(r.spread);
      row.emplace_back(r.miss);
      row.emplace_back(r.met);
    }
    row.emplace_back(p.met);
    row.emplace_back(p.loss);
    row.emplace_back(p.failed_runs);
    csv.add(row);
  }
  return csv_comments(points_comments(spec)) + csv.text();
}

namespace {

nlohmann::json number_or_null(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(); }

}  // namespace

std::string best_json(const CalibrationSpec& spec, const std::vector<ScenePointers>& scenes,
                      const std::vector<CampaignPoint>& points, const CampaignSummary& summary) {
  nlohmann::json j;
  j["program"] = std::string("debrisbox ") + kVersion;
  j["spec"] = spec.file;
  j["campaign"] = {{"points", points.size()},        {"runs", summary.runs},
                   {"failed_runs", summary.failed_runs}, {"wall_time_s", summary.wall_s},
                   {"complete", summary.complete},   {"seeds_per_point", spec.seeds}};
  const CampaignPoint* best = best_point(points);
  if (!best) {
    j["best"] = nullptr;
    return j.dump(2) + "\n";
  }
  nlohmann::json b;
  b["round"] = best->round;
  b["point"] = best->index;
  for (std::size_t k = 0; k < spec.parameters.size(); ++k) {
    const CalibrationParameter& p = spec.parameters[k];
    b["parameters"][p.name] = p.is_choice() ? nlohmann::json(p.text_at(best->u[k])) : nlohmann::json(p.number_at(best->u[k]));
  }
  for (const ScenePointers& s : scenes) b["sets"][s.name] = point_sets(spec, s, best->u);
  for (std::size_t t = 0; t < spec.targets.size(); ++t) {
    const TargetResult& r = best->results[t];
    b["targets"][spec.targets[t].name] = {{"scene", spec.targets[t].scene}, {"path", spec.targets[t].path},
                                          {"asked", spec.targets[t].describe()}, {"mean", number_or_null(r.mean)},
                                          {"spread", number_or_null(r.spread)}, {"met", r.met}};
  }
  b["targets_met"] = best->met;
  b["of"] = spec.targets.size();
  j["best"] = b;
  return j.dump(2) + "\n";
}

std::vector<fs::path> write_best_scenes(const fs::path& dir, const CalibrationSpec& spec,
                                        const std::vector<ScenePointers>& scenes, const CampaignPoint& best) {
  std::vector<fs::path> written;
  fs::create_directories(dir / "best");
  for (const ScenePointers& s : scenes) {
    std::vector<Override> overrides;
    for (const std::string& text : point_sets(spec, s, best.u)) overrides.push_back(parse_chain_override(text));
    const std::vector<Scene> chain = load_chain(s.file, overrides);
    for (std::size_t i = 0; i < chain.size(); ++i) {
      const std::string& file = chain[i].file;
      nlohmann::json scene = parse_scene_json(read_file(file), file);
      const std::string name = scene_file_name(file);
      for (const Override& o : overrides_for(overrides, name, i + 1 == chain.size())) apply_override(scene, o, file);
      if (i > 0 && scene.contains("start") && scene["start"].contains("from")) {
        scene["start"]["from"] = fs::path(chain[i - 1].file).filename().string();
      }
      scene["description"] = scene.value("description", std::string()) + " [calibrated by debrisbox calibrate " +
                             spec.file + ": round " + std::to_string(best.round) + ", point " + std::to_string(best.index) + "]";
      const fs::path out = dir / "best" / fs::path(file).filename();
      write_file_atomically(out, scene.dump(2) + "\n");
      written.push_back(out);
    }
  }
  return written;
}

namespace {

// points' numeric coordinates: a range's number, a choice's option index.
double coordinate(const CalibrationParameter& p, double u) {
  return p.is_choice() ? static_cast<double>(p.option_at(u)) : p.number_at(u);
}

std::string axis(const CalibrationParameter& p, const char* which) {
  std::string b = std::string("set ") + which + "label " + quote(p.name) + "\n";
  if (p.log) b += std::string("set logscale ") + which + "\n";
  if (p.is_choice()) {
    b += std::string("set ") + which + "tics (";
    for (std::size_t i = 0; i < p.option_names.size(); ++i) b += (i ? ", " : "") + quote(p.option_names[i]) + " " + std::to_string(i);
    b += ")\nset " + std::string(which) + "range [-0.5:" + number(static_cast<double>(p.option_names.size()) - 0.5) + "]\n";
  }
  return b;
}

std::string band_lines(const CalibrationTarget& t) {
  switch (t.kind) {
    case TargetKind::value:
      return ", " + number(t.value - t.tolerance) + " with lines dt 2 lc rgb 'gray40' title 'target band', " +
             number(t.value + t.tolerance) + " with lines dt 2 lc rgb 'gray40' notitle";
    case TargetKind::below:
    case TargetKind::above:
      return ", " + number(t.value + (t.kind == TargetKind::below ? t.tolerance : -t.tolerance)) +
             " with lines dt 2 lc rgb 'gray40' title " + quote(t.describe());
    case TargetKind::less_than:
      return "";
  }
  return "";
}

GnuplotFigure target_figure(const CalibrationSpec& spec, const std::vector<CampaignPoint>& points, std::size_t t,
                            std::size_t k) {
  const CalibrationParameter& p = spec.parameters[k];
  const CalibrationTarget& target = spec.targets[t];
  std::string b = "$points << EOD\n# parameter, seed mean, seed spread, met\n";
  for (const CampaignPoint& c : points) {
    const TargetResult& r = c.results[t];
    if (!std::isfinite(r.mean)) continue;
    b += number(coordinate(p, c.u[k])) + "," + number(r.mean) + "," + number(r.spread) + "," + (r.met ? "1" : "0") + "\n";
  }
  b += "EOD\n";
  b += "set title " + quote(spec.name + ": " + target.name + " (" + target.scene + ": " + target.path + ") " + target.describe()) + "\n";
  b += axis(p, "x") + "set ylabel " + quote(target.path) + "\nset grid\nset key top left box opaque\n";
  b += "plot $points using 1:2:3 with yerrorbars pt 7 ps 0.8 lc rgb '#1f77b4' title 'seed mean ± spread', "
       "$points using 1:($4 > 0 ? $2 : NaN) with points pt 6 ps 1.8 lc rgb '#2ca02c' title 'met'" +
       band_lines(target) + "\n";
  return {"target_" + target.name + "_vs_" + p.name, b};
}

GnuplotFigure pair_figure(const CalibrationSpec& spec, const std::vector<CampaignPoint>& points, std::size_t a,
                          std::size_t c) {
  const CalibrationParameter& pa = spec.parameters[a];
  const CalibrationParameter& pc = spec.parameters[c];
  std::string b = "$points << EOD\n# parameter a, parameter b, targets met\n";
  for (const CampaignPoint& p : points) {
    b += number(coordinate(pa, p.u[a])) + "," + number(coordinate(pc, p.u[c])) + "," + std::to_string(p.met) + "\n";
  }
  b += "EOD\n";
  b += "set title " + quote(spec.name + ": the points, coloured by the targets they meet (of " + std::to_string(spec.targets.size()) + ")") + "\n";
  b += axis(pa, "x") + axis(pc, "y") + "set grid\nset cblabel 'targets met'\nset cbrange [0:" +
       std::to_string(spec.targets.size()) + "]\nset palette defined (0 '#d62728', 0.5 '#ff7f0e', 1 '#2ca02c')\n";
  b += "plot $points using 1:2:3 with points pt 7 ps 1.2 lc palette notitle\n";
  return {"pair_" + pa.name + "_" + pc.name, b};
}

}  // namespace

std::size_t plot_campaign(const fs::path& dir, const CalibrationSpec& spec, const std::vector<CampaignPoint>& points) {
  std::vector<GnuplotFigure> figures;
  for (std::size_t t = 0; t < spec.targets.size(); ++t) {
    for (std::size_t k = 0; k < spec.parameters.size(); ++k) figures.push_back(target_figure(spec, points, t, k));
  }
  for (std::size_t a = 0; a < spec.parameters.size(); ++a) {
    for (std::size_t c = a + 1; c < spec.parameters.size(); ++c) figures.push_back(pair_figure(spec, points, a, c));
  }
  try {
    fs::create_directories(dir / "plots");
    return render_gnuplot_all(dir / "plots", figures, 900, 600).size();
  } catch (const std::exception& e) {
    std::cerr << "warning: no plots: " << e.what() << "\n";
    return 0;
  }
}

}  // namespace debrisbox
