#include "observers/lessons/discharge_rate.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "common/scene_error.h"
#include "observers/lessons/lesson_geometry.h"

namespace debrisbox {

namespace {

class DischargeRate : public LessonMeasure {
 public:
  DischargeRate(const LessonContext& c, const Wall& left, const Wall& right, double skip, double to_fraction)
      : LessonMeasure(c.scene, c.out_dir, c.provenance, {"time_s", "mass_passed_kg_per_m"}),
        x_left_(left.points.back().x), x_right_(right.points.front().x), y_out_(left.points.back().y),
        silo_min_(left.points.front().x), silo_max_(right.points.back().x), skip_(skip), to_fraction_(to_fraction) {}

  void on_start(const Simulation& sim) override {
    const ParticleState& s = sim.state();
    t0_ = sim.time();
    double diameters = 0.0;
    int n = 0;
    m0_ = 0.0;
    for (std::size_t i = 0; i < s.size(); ++i) {
      if (!s.alive[i] || s.fixed[i] || s.y[i] < y_out_) continue;
      m0_ += s.mass[i];
      diameters += 2.0 * s.radius[i];
      ++n;
    }
    d_ = n ? diameters / n : 0.0;
    // The fill's height: the mean over bins of 2 d of the highest disk top in each.
    const double width = silo_max_ - silo_min_;
    const int bins = d_ > 0.0 ? std::max(1, static_cast<int>(width / (2.0 * d_))) : 1;
    fill_height_ = mean_top(column_tops(s, silo_min_, width / bins, bins, y_out_));
    rho_b_ = fill_height_ > 0.0 ? m0_ / (width * fill_height_) : 0.0;
  }

  void on_row(const Simulation& sim) override {
    const ParticleState& s = sim.state();
    double passed = 0.0;
    for (std::size_t i = 0; i < s.size(); ++i) {
      if (s.fixed[i]) continue;
      if (!s.alive[i] || s.y[i] < y_out_) passed += s.mass[i];
    }
    add_row({sim.time() - t0_, passed});
    times_.push_back(sim.time() - t0_);
    passed_.push_back(passed);
  }

 protected:
  nlohmann::json measured(const Simulation& sim, const nlohmann::json&) const override {
    const double g = std::hypot(scene().gravity.x, scene().gravity.y);
    const double D = x_right_ - x_left_;
    const double expected = D > 2.2 * d_ ? 1.2 * rho_b_ * std::sqrt(g) * std::pow(D - 2.2 * d_, 1.5) : 0.0;
    // Least squares over the steady window.
    double n = 0, st = 0, sm = 0, stt = 0, stm = 0, first = -1, last = -1;
    for (std::size_t j = 0; j < times_.size(); ++j) {
      if (times_[j] < skip_ || passed_[j] > to_fraction_ * m0_) continue;
      if (first < 0) first = times_[j];
      last = times_[j];
      n += 1, st += times_[j], sm += passed_[j], stt += times_[j] * times_[j], stm += times_[j] * passed_[j];
    }
    nlohmann::json m = {{"quantity", "discharge rate W, the slope of mass passed against time"},
                        {"unit", "kg/(m s)"},
                        {"expected_value", expected},
                        {"outlet_width_m", D},
                        {"grain_diameter_m", d_},
                        {"outlet_over_d", d_ > 0 ? D / d_ : 0.0},
                        {"bulk_density_kg_per_m3", rho_b_},
                        {"fill_height_m", fill_height_},
                        {"silo_width_m", silo_max_ - silo_min_},
                        {"silo_mass_kg_per_m", m0_},
                        {"mass_passed_at_end_kg_per_m", passed_.empty() ? 0.0 : passed_.back()},
                        {"plot", {{"x", "time since the outlet opened t (s)"},
                                  {"y", "mass passed below the outlet (kg per m of depth)"},
                                  {"curves", {"mass passed"}}}}};
    (void)sim;
    if (n < 5 || last - first <= 0.0) {
      m["value"] = nullptr;
      m["why"] = "fewer than 5 output rows in the steady window (after /lesson/parameters/skip, before "
                 "to_fraction of the silo's mass passed): run longer (/time/end) or output more often";
      return m;
    }
    const double slope = (n * stm - st * sm) / (n * stt - st * st);
    const double intercept = (sm - slope * st) / n;
    double ss = 0.0;
    for (std::size_t j = 0; j < times_.size(); ++j) {
      if (times_[j] < skip_ || passed_[j] > to_fraction_ * m0_) continue;
      ss += std::pow(passed_[j] - (intercept + slope * times_[j]), 2);
    }
    // Steadiness: the rate in each quarter of the window. A clog stops the flow (the last quarter passes
    // almost nothing); an intermittent flow (arches that form and break) makes the quarters differ widely.
    std::vector<double> quarters;
    for (int q = 0; q < 4; ++q) {
      const double a = first + (last - first) * q / 4.0, b = first + (last - first) * (q + 1) / 4.0;
      double qn = 0, qt = 0, qm = 0, qtt = 0, qtm = 0;
      for (std::size_t j = 0; j < times_.size(); ++j) {
        if (times_[j] < a - 1e-9 || times_[j] > b + 1e-9 || times_[j] < skip_ || passed_[j] > to_fraction_ * m0_)
          continue;
        qn += 1, qt += times_[j], qm += passed_[j], qtt += times_[j] * times_[j], qtm += times_[j] * passed_[j];
      }
      quarters.push_back(qn >= 2 ? (qn * qtm - qt * qm) / (qn * qtt - qt * qt) : std::nan(""));
    }
    double qmin = INFINITY, qmax = -INFINITY, qsum = 0, qss = 0;
    for (double r : quarters) qmin = std::min(qmin, r), qmax = std::max(qmax, r), qsum += r, qss += r * r;
    const double qmean = qsum / 4.0, qsd = std::sqrt(std::max(0.0, qss / 4.0 - qmean * qmean));
    std::string flow = "steady";
    if (!(slope > 0.0) || !(quarters.back() > 0.1 * slope)) {
      flow = "clogged";
    } else if (!(qmin > 0.6 * slope) || !(qmax < 1.4 * slope)) {
      flow = "intermittent";
    }
    m["value"] = slope;
    m["flow"] = flow;
    m["quarter_rates"] = quarters;
    m["rate_standard_error"] = qsd / std::sqrt(3.0);
    m["window_s"] = {first, last};
    m["fit_rms_kg_per_m"] = std::sqrt(ss / n);
    m["beverloo_C_with_k_2.2"] = d_ > 0 && D > 2.2 * d_ ? slope / (rho_b_ * std::sqrt(g) * std::pow(D - 2.2 * d_, 1.5))
                                                        : std::nan("");
    return m;
  }

  nlohmann::json own_state() const override { return {t0_, m0_, d_, rho_b_, fill_height_, times_, passed_}; }
  void restore_own_state(const nlohmann::json& s) override {
    t0_ = s[0], m0_ = s[1], d_ = s[2], rho_b_ = s[3], fill_height_ = s[4];
    times_ = s[5].get<std::vector<double>>();
    passed_ = s[6].get<std::vector<double>>();
  }

 private:
  double x_left_, x_right_, y_out_, silo_min_, silo_max_, skip_, to_fraction_;
  double t0_ = 0.0, m0_ = 0.0, d_ = 0.0, rho_b_ = 0.0, fill_height_ = 0.0;
  std::vector<double> times_, passed_;
};

}  // namespace

void check_discharge_rate(const Scene& scene, JsonReader p) {
  p.expect_object({"left", "right", "skip", "to_fraction"},
                  "an object {\"left\": wall, \"right\": wall, \"skip\": s, \"to_fraction\": number}");
  const Wall* walls[2] = {nullptr, nullptr};
  const char* keys[2] = {"left", "right"};
  for (int k = 0; k < 2; ++k) {
    walls[k] = find_wall(scene, p.string(keys[k], true));
    if (!walls[k]) p.child(keys[k]).fail("the name of a wall of /geometry/walls");
  }
  const Vec2d a = walls[0]->points.back(), b = walls[1]->points.front();
  if (a.y != b.y || !(b.x > a.x)) {
    throw SceneError(scene.file, p.key_path("right"),
                     "a wall whose first point is level with the left wall's last point and to its right (the outlet)",
                     "an outlet from [" + std::to_string(a.x) + ", " + std::to_string(a.y) + "] to [" +
                         std::to_string(b.x) + ", " + std::to_string(b.y) + "]");
  }
  p.number_or("skip", 0.15, NumberRule::non_negative(), "s");
  p.number_or("to_fraction", 0.5, NumberRule::interval(0.0, true, 1.0, false));
}

std::unique_ptr<LessonMeasure> make_discharge_rate(const LessonContext& c) {
  const nlohmann::json& p = c.scene.lesson->parameters;
  return std::make_unique<DischargeRate>(c, *find_wall(c.scene, p["left"].get<std::string>()),
                                         *find_wall(c.scene, p["right"].get<std::string>()), p.value("skip", 0.15),
                                         p.value("to_fraction", 0.5));
}

}  // namespace debrisbox
