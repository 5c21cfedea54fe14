#include "observers/lessons/heap_angle.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/format.h"
#include "common/line_fit.h"
#include "common/scene_error.h"

namespace debrisbox {

namespace {

constexpr double lower_fraction = 0.25, upper_fraction = 0.75;

struct Flank {
  LineFit fit;
  double angle_deg = NAN;
  double x_min = NAN, x_max = NAN;  // of the bins fitted
};

struct Profile {
  std::vector<double> x, h;  // bin centres and surface heights above the base (NaN: empty bin)
  std::size_t apex = 0;
  double height = 0.0;  // H
  Flank left, right;
};

class HeapAngle : public LessonMeasure {
 public:
  HeapAngle(const LessonContext& c, double bin_width, double base)
      : LessonMeasure(c.scene, c.out_dir, c.provenance, {"x_m", "surface_height_m", "left_fit_m", "right_fit_m"}),
        bin_width_(bin_width), base_(base) {}

  void on_row(const Simulation& sim) override {
    const Profile p = profile(sim.state());
    clear_rows();
    for (std::size_t b = 0; b < p.x.size(); ++b) {
      add_row({p.x[b], p.h[b], line_at(p.left, p.x[b]), line_at(p.right, p.x[b])});
    }
  }

 protected:
  nlohmann::json measured(const Simulation& sim, const nlohmann::json&) const override {
    const ParticleState& s = sim.state();
    const Profile p = profile(s);
    double vmax = 0.0;
    std::size_t mobile = 0;
    for (std::size_t i = 0; i < s.size(); ++i) {
      if (!s.mobile(i)) continue;
      ++mobile;
      vmax = std::max(vmax, std::hypot(s.vx[i], s.vy[i]));
    }
    auto flank = [](const Flank& f) {
      return nlohmann::json{{"angle_deg", std::isfinite(f.angle_deg) ? nlohmann::json(f.angle_deg) : nlohmann::json()},
                            {"slope", std::isfinite(f.fit.slope) ? nlohmann::json(f.fit.slope) : nlohmann::json()},
                            {"bins", f.fit.points},
                            {"x_from_m", std::isfinite(f.x_min) ? nlohmann::json(f.x_min) : nlohmann::json()},
                            {"x_to_m", std::isfinite(f.x_max) ? nlohmann::json(f.x_max) : nlohmann::json()}};
    };
    const double mu = scene().particle_particle.mu;
    nlohmann::json m = {
        {"quantity", "angle of repose: mean of the two flanks' atan |slope| of the free surface between 25 % and 75 % "
                     "of the heap's height"},
        {"unit", "deg"},
        {"mu", mu},
        {"heap_height_m", p.height},
        {"apex_x_m", p.x.empty() ? nlohmann::json() : nlohmann::json(p.x[p.apex])},
        {"base_height_m", base_},
        {"bin_width_m", bin_width_},
        {"left", flank(p.left)},
        {"right", flank(p.right)},
        {"mobile_disks", mobile},
        {"max_speed_m_per_s", vmax},
        {"atan_mu_deg", std::atan(mu) * 180.0 / M_PI}};
    m["plot"] = {{"x", "x (m)"},
                 {"y", "height above the base (m)"},
                 {"curves", {"free surface (top of the highest disk per bin)", "left flank fit", "right flank fit"}}};
    if (std::isfinite(p.left.angle_deg) && std::isfinite(p.right.angle_deg)) {
      m["value"] = 0.5 * (p.left.angle_deg + p.right.angle_deg);
    } else {
      m["value"] = nullptr;
      m["why"] = "a flank had fewer than 3 bins between 25 % and 75 % of the heap's height: a smaller bin_width, or "
                 "more disks";
    }
    return m;
  }

  nlohmann::json own_state() const override { return nlohmann::json::object(); }
  void restore_own_state(const nlohmann::json&) override {}

 private:
  static double line_at(const Flank& f, double x) {
    if (!std::isfinite(f.x_min) || x < f.x_min - 1e-12 || x > f.x_max + 1e-12) return NAN;
    return f.fit.intercept + f.fit.slope * x;  // LineFit: y = intercept + slope x
  }

  Profile profile(const ParticleState& s) const {
    Profile p;
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (std::size_t i = 0; i < s.size(); ++i) {
      if (!s.mobile(i)) continue;
      lo = std::min(lo, s.x[i]);
      hi = std::max(hi, s.x[i]);
    }
    if (!(hi >= lo)) return p;
    const std::size_t n = static_cast<std::size_t>(std::floor((hi - lo) / bin_width_)) + 1;
    p.h.assign(n, NAN);
    for (std::size_t b = 0; b < n; ++b) p.x.push_back(lo + (static_cast<double>(b) + 0.5) * bin_width_);
    for (std::size_t i = 0; i < s.size(); ++i) {
      if (!s.mobile(i)) continue;
      const std::size_t b = std::min(n - 1, static_cast<std::size_t>((s.x[i] - lo) / bin_width_));
      const double top = s.y[i] + s.radius[i] - base_;
      if (!(p.h[b] >= top)) p.h[b] = top;
    }
    for (std::size_t b = 0; b < n; ++b) {
      if (p.h[b] > p.height) {
        p.height = p.h[b];
        p.apex = b;
      }
    }
    auto fit = [&](std::size_t from, std::size_t to, Flank& f) {  // bins [from, to)
      std::vector<double> xs, hs;
      for (std::size_t b = from; b < to; ++b) {
        if (p.h[b] >= lower_fraction * p.height && p.h[b] <= upper_fraction * p.height) {
          xs.push_back(p.x[b]);
          hs.push_back(p.h[b]);
        }
      }
      if (xs.size() < 3) return;
      f.fit = fit_line(xs, hs);
      f.angle_deg = std::atan(std::abs(f.fit.slope)) * 180.0 / M_PI;
      f.x_min = xs.front();
      f.x_max = xs.back();
    };
    fit(0, p.apex, p.left);
    fit(p.apex + 1, n, p.right);
    return p;
  }

  double bin_width_, base_;
};

double fixed_top(const Scene& scene) {
  double top = -std::numeric_limits<double>::infinity();
  for (const ParticleSpec& d : scene.particles.list) {
    if (d.fixed) top = std::max(top, d.position.y + d.radius);
  }
  return top;
}

}  // namespace

void check_heap_angle(const Scene& scene, JsonReader p) {
  p.expect_object({"bin_width", "base_height"},
                  "an object {\"bin_width\": m, \"base_height\": m (default: the top of the fixed disks)}");
  p.number("bin_width", NumberRule::positive(), "m");
  if (p.has("base_height")) {
    p.number("base_height", NumberRule::any(), "m");
  } else if (!std::isfinite(fixed_top(scene))) {
    p.fail_missing("base_height", "the height of the heap's base (m): the scene has no fixed disks to take it from");
  }
}

std::unique_ptr<LessonMeasure> make_heap_angle(const LessonContext& c) {
  const nlohmann::json& p = c.scene.lesson->parameters;
  const double base = p.contains("base_height") ? p["base_height"].get<double>() : fixed_top(c.scene);
  return std::make_unique<HeapAngle>(c, p["bin_width"].get<double>(), base);
}

}  // namespace debrisbox
