#include "observers/lessons/wall_load.h"

#include <algorithm>
#include <cmath>

#include "common/scene_error.h"
#include "observers/lessons/lesson_geometry.h"

namespace debrisbox {

namespace {

// The index of the wall named `name` in /geometry/walls, -1 when there is none.
std::ptrdiff_t wall_index(const Scene& scene, const std::string& name) {
  const Wall* w = find_wall(scene, name);
  return w ? w - scene.walls.data() : -1;
}

class WallLoad : public LessonMeasure {
 public:
  WallLoad(const LessonContext& c, std::size_t wall)
      : LessonMeasure(c.scene, c.out_dir, c.provenance,
                      {"time_s", "normal_force_mean_N_per_m", "normal_force_peak_N_per_m"}),
        wall_(wall), name_(c.scene.walls[wall].name) {
    // The wall probe's normal (observers/wall_probe.cpp): of the base-to-tip direction, facing the flow's push.
    const Wall& w = c.scene.walls[wall];
    const Vec2d base = w.points.front(), tip = w.points.back();
    const double dx = tip.x - base.x, dy = tip.y - base.y, h = std::hypot(dx, dy);
    normal_ = Vec2d{-dy / h, dx / h};
    const Vec2d push = c.scene.analysis->flow_direction;
    if (normal_.x * push.x + normal_.y * push.y < 0.0) normal_ = Vec2d{-normal_.x, -normal_.y};
  }

  bool every_step() const override { return true; }
  void on_step(const Simulation& sim) override {
    const std::vector<WallSegment>& segs = sim.segments();
    const std::vector<double>& fx = sim.segment_force_x();
    const std::vector<double>& fy = sim.segment_force_y();
    double fn = 0.0;
    for (std::size_t k = 0; k < segs.size(); ++k) {
      if (static_cast<std::size_t>(segs[k].wall) == wall_) fn += fx[k] * normal_.x + fy[k] * normal_.y;
    }
    sum_ += fn;
    peak_ = std::max(peak_, fn);
    ++steps_;
  }
  void on_row(const Simulation& sim) override {
    add_row({sim.time(), steps_ > 0 ? sum_ / static_cast<double>(steps_) : 0.0, peak_});
    sum_ = peak_ = 0.0;
    steps_ = 0;
  }

 protected:
  nlohmann::json measured(const Simulation&, const nlohmann::json& summary) const override {
    nlohmann::json m = {{"quantity", "peak normal force on wall " + name_ +
                                         " over the design estimate F = alpha rho v^2 h of the flow 15 m upstream"},
                        {"unit", "1"},
                        {"expected_value", nullptr},
                        {"wall", name_}};
    const nlohmann::json* e = nullptr;
    if (summary.contains("analysis") && summary["analysis"].contains("wall_design_estimates") &&
        summary["analysis"]["wall_design_estimates"].contains(name_)) {
      e = &summary["analysis"]["wall_design_estimates"][name_];
    }
    if (summary.contains("walls") && summary["walls"].contains(name_)) {
      const nlohmann::json& w = summary["walls"][name_];
      m["peak_normal_force_N_per_m"] = w.at("peak_normal_force_N_per_m");
      m["peak_time_s"] = w.at("peak_time");
      m["impact_time_s"] = w.at("impact_time");
      m["mean_normal_force_after_impact_N_per_m"] = w.at("mean_normal_force_after_impact_N_per_m");
    }
    if (e == nullptr || e->is_null()) {
      m["value"] = nullptr;
      m["mean_after_impact_to_design"] = nullptr;
      m["why"] = "no design estimate: the flow never reached the wall";
    } else if (!(*e)["peak_to_design"].is_number()) {
      m["value"] = nullptr;
      m["mean_after_impact_to_design"] = nullptr;
      m["why"] = "the design estimate is 0: no dense core (solid fraction >= the threshold) passed the section "
                 "15 m upstream in the 3 s after the impact";
    } else {
      m["value"] = (*e)["peak_to_design"];
      m["mean_after_impact_to_design"] = (*e)["mean_after_impact_to_design"];
    }
    if (e != nullptr && !e->is_null()) {
      for (const char* k : {"design_force_N_per_m", "upstream_velocity_m_per_s", "velocity_normal_to_wall_m_per_s",
                            "upstream_depth_m", "solid_fraction", "bulk_density_kg_per_m3", "alpha", "time"}) {
        m["design_estimate"][k] = (*e)[k];
      }
    }
    m["source"] = "summary.json analysis.wall_design_estimates." + name_ + " (the wall probe's design estimate)";
    m["plot"] = {{"x", "time t (s)"},
                 {"y", "normal force on the wall (N/m)"},
                 {"curves", {"mean over the output interval", "largest per-step value in the interval"}}};
    return m;
  }
  nlohmann::json own_state() const override { return {sum_, peak_, steps_}; }
  void restore_own_state(const nlohmann::json& s) override {
    sum_ = s[0].get<double>();
    peak_ = s[1].get<double>();
    steps_ = s[2].get<std::int64_t>();
  }

 private:
  std::size_t wall_;
  std::string name_;
  Vec2d normal_;
  double sum_ = 0.0, peak_ = 0.0;
  std::int64_t steps_ = 0;
};

}  // namespace

void check_wall_load(const Scene& scene, JsonReader p) {
  p.expect_object({"wall"}, "an object {\"wall\": the name of a wall that records forces}");
  const JsonReader wall = p.child("wall");
  const std::ptrdiff_t w = wall_index(scene, p.string("wall", true));
  if (w < 0) wall.fail("the name of a wall of /geometry/walls");
  if (!scene.walls[static_cast<std::size_t>(w)].record_forces) {
    wall.fail("a wall with \"record_forces\": true", "a wall that does not record its forces");
  }
  if (!scene.analysis) p.fail("a scene with an analysis block (the design estimate's bed and flow direction)");
}

std::unique_ptr<LessonMeasure> make_wall_load(const LessonContext& c) {
  return std::make_unique<WallLoad>(
      c, static_cast<std::size_t>(wall_index(c.scene, c.scene.lesson->parameters["wall"].get<std::string>())));
}

}  // namespace debrisbox
