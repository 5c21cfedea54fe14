#include "observers/lessons/size_segregation.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/scene_error.h"
#include "observers/lessons/lesson_geometry.h"

namespace debrisbox {

namespace {

class SizeSegregation : public LessonMeasure {
 public:
  SizeSegregation(const LessonContext& c, double bed_y, double split, double from, double middle)
      : LessonMeasure(c.scene, c.out_dir, c.provenance,
                      {"time_s", "height_difference_over_small_diameter", "window_mean_velocity_m_per_s",
                       "window_mean_height_over_small_diameter"}),
        bed_y_(bed_y), split_(split), from_(from), middle_(middle) {}

  void on_row(const Simulation& sim) override {
    const ParticleState& s = sim.state();
    // The window: the middle `middle_` of the mobile disks by position along x (the slope frame's flow
    // direction), leaving out the front and the tail, where the layer spreads.
    std::vector<double> xs;
    for (std::size_t i = 0; i < s.size(); ++i) {
      if (!s.fixed[i] && s.alive[i]) xs.push_back(s.x[i]);
    }
    if (xs.empty()) return;
    std::sort(xs.begin(), xs.end());
    const std::size_t n = xs.size();
    const double lo = xs[std::min(n - 1, static_cast<std::size_t>(0.5 * (1.0 - middle_) * static_cast<double>(n)))];
    const double hi = xs[std::min(n - 1, static_cast<std::size_t>(0.5 * (1.0 + middle_) * static_cast<double>(n)))];
    double hl = 0.0, hs = 0.0, ds = 0.0, vx = 0.0;
    int nl = 0, ns = 0;
    for (std::size_t i = 0; i < s.size(); ++i) {
      if (s.fixed[i] || !s.alive[i] || s.x[i] < lo || s.x[i] > hi) continue;
      vx += s.vx[i];
      const double h = s.y[i] - bed_y_;
      if (s.radius[i] >= split_) {
        hl += h;
        ++nl;
      } else {
        hs += h;
        ds += 2.0 * s.radius[i];
        ++ns;
      }
    }
    if (nl == 0 || ns == 0) return;  // every large (or small) disk has left the domain: nothing to compare
    const double value = (hl / nl - hs / ns) / (ds / ns);
    add_row({sim.time(), value, vx / (nl + ns), (hl + hs) / (nl + ns) / (ds / ns)});
    if (first_.empty()) first_ = {sim.time(), value};
    last_ = value;
    if (sim.time() >= from_ - 0.5 * scene().time.dt) {
      late_sum_ += value;
      ++late_n_;
    }
    small_diameter_ = ds / ns;
  }

 protected:
  nlohmann::json measured(const Simulation&, const nlohmann::json&) const override {
    nlohmann::json m = {{"quantity", "(mean height of the large disks - of the small ones) / small diameter, "
                                     "averaged from t = " + std::to_string(from_) + " s, over the middle " +
                                     std::to_string(middle_) + " of the mobile disks along the flow"},
                        {"unit", "1"},
                        {"expected_value", nullptr},
                        {"small_diameter_m", small_diameter_},
                        {"initial", first_.empty() ? nlohmann::json(nullptr) : nlohmann::json(first_[1])},
                        {"final", last_},
                        {"rows_averaged", late_n_}};
    if (late_n_ == 0) {
      m["value"] = nullptr;
      m["why"] = "no output time at or after /lesson/parameters/average_from";
    } else {
      m["value"] = late_sum_ / late_n_;
    }
    m["plot"] = {{"x", "time t (s)"},
                 {"y", "(h_large - h_small) / d_small"},
                 {"curves", {"large minus small mean height, in small diameters", "window's mean velocity (m/s)",
                             "window's mean height, in small diameters"}}};
    return m;
  }
  nlohmann::json own_state() const override { return {first_, last_, late_sum_, late_n_, small_diameter_}; }
  void restore_own_state(const nlohmann::json& s) override {
    first_ = s[0].get<std::vector<double>>();
    last_ = s[1].get<double>();
    late_sum_ = s[2].get<double>();
    late_n_ = s[3].get<int>();
    small_diameter_ = s[4].get<double>();
  }

 private:
  double bed_y_, split_, from_, middle_;
  std::vector<double> first_;
  double last_ = 0.0, late_sum_ = 0.0, small_diameter_ = 0.0;
  int late_n_ = 0;
};

}  // namespace

void check_size_segregation(const Scene& scene, JsonReader p) {
  p.expect_object({"bed", "split_radius", "average_from", "middle_fraction"},
                  "an object {\"bed\": a level wall, \"split_radius\": m, \"average_from\": s, "
                  "\"middle_fraction\": share of the disks (optional, default 1)}");
  const JsonReader bed = p.child("bed");
  const Wall* w = find_wall(scene, p.string("bed", true));
  if (!w) bed.fail("the name of a wall of /geometry/walls");
  for (const Vec2d& q : w->points) {
    if (q.y != w->points.front().y) bed.fail("a level wall (every point at one height)", "a wall that is not level");
  }
  p.number("split_radius", NumberRule::positive(), "m");
  p.number_or("middle_fraction", 1.0, NumberRule::interval(0.0, true, 1.0, false), "1");
  p.number("average_from", NumberRule::interval(0.0, false, scene.time.end, false, {}, "time.end"), "s");
}

std::unique_ptr<LessonMeasure> make_size_segregation(const LessonContext& c) {
  const nlohmann::json& p = c.scene.lesson->parameters;
  const Wall* w = find_wall(c.scene, p["bed"].get<std::string>());
  return std::make_unique<SizeSegregation>(c, w->points.front().y, p["split_radius"].get<double>(),
                                           p["average_from"].get<double>(), p.value("middle_fraction", 1.0));
}

}  // namespace debrisbox
