#include "observers/lessons/incline_accelerations.h"

#include <cmath>

#include "common/format.h"
#include "common/line_fit.h"
#include "common/scene_error.h"
#include "observers/lessons/lesson_geometry.h"

namespace debrisbox {

namespace {

// The law between a disk of material row `disk` and the bed: its pair's, else the default wall class.
const InteractionClass& bed_law(const Scene& scene, MaterialRow disk, MaterialRow bed) {
  const InteractionClass* law = &scene.particle_wall;
  for (const MaterialPair& p : scene.pairs) {
    if (disk > 0 && bed > 0 && ((p.a == disk && p.b == bed) || (p.a == bed && p.b == disk))) law = &p.law;
  }
  return *law;
}

class InclineAccelerations : public LessonMeasure {
 public:
  InclineAccelerations(const LessonContext& c, const Wall& bed, double fit_from)
      : LessonMeasure(c.scene, c.out_dir, c.provenance, columns(c.scene)), bed_(bed), fit_from_(fit_from) {
    const Vec2d a = bed.points.front(), b = bed.points.back();
    const double len = std::hypot(b.x - a.x, b.y - a.y);
    tx_ = (b.x - a.x) / len;
    ty_ = (b.y - a.y) / len;
    const Vec2d g = c.scene.gravity;
    if (g.x * tx_ + g.y * ty_ < 0.0) {  // downhill positive
      tx_ = -tx_;
      ty_ = -ty_;
    }
    // The normal on the side the disks are, away from the bed: against gravity's normal part.
    nx_ = -ty_;
    ny_ = tx_;
    if (g.x * nx_ + g.y * ny_ > 0.0) {
      nx_ = -nx_;
      ny_ = -ny_;
    }
    gmag_ = std::hypot(g.x, g.y);
    sin_ = (g.x * tx_ + g.y * ty_) / gmag_;
    cos_ = -(g.x * nx_ + g.y * ny_) / gmag_;
  }

  void on_row(const Simulation& sim) override {
    const ParticleState& s = sim.state();
    if (samples_.empty()) samples_.resize(s.size());
    std::vector<double> row{sim.time()};
    for (std::size_t i = 0; i < s.size(); ++i) {
      const double v = s.vx[i] * tx_ + s.vy[i] * ty_;
      row.push_back(v);
      if (!s.mobile(i) || sim.time() < fit_from_) continue;
      const Vec2d p0 = bed_.points.front();
      const double gap = (s.x[i] - p0.x) * nx_ + (s.y[i] - p0.y) * ny_ - s.radius[i];
      if (gap <= 0.0) samples_[i].push_back({sim.time(), v});
    }
    add_row(row);
  }

 protected:
  nlohmann::json measured(const Simulation& sim, const nlohmann::json&) const override {
    const ParticleState& s = sim.state();
    const double theta = std::atan2(sin_, cos_);
    nlohmann::json disks = nlohmann::json::array();
    nlohmann::json curves = nlohmann::json::array();
    double worst = 0.0;
    bool all = true;
    for (std::size_t i = 0; i < s.size(); ++i) {
      if (s.fixed[i]) continue;
      const InteractionClass& law = bed_law(scene(), s.material[i], bed_.material);
      const double mu = law.mu, mur = law.rolling_resistance;
      const double threshold = (sin_ / cos_ + 2.0 * mur) / 3.0;
      const bool rolls = mu >= threshold;
      const double expected = rolls ? (2.0 / 3.0) * gmag_ * (sin_ - mur * cos_) : gmag_ * (sin_ - mu * cos_);
      nlohmann::json d = {{"particle", i},  {"mu", mu},
                          {"rolling_resistance", mur},
                          {"mu_threshold", threshold},
                          {"expected_motion", rolls ? "rolls" : "slides"},
                          {"expected_acceleration_m_per_s2", expected}};
      if (s.material[i] > 0) d["material"] = scene().materials[s.material[i] - 1];
      std::vector<double> t, v;
      if (i < samples_.size()) {
        for (const auto& [ti, vi] : samples_[i]) {
          t.push_back(ti);
          v.push_back(vi);
        }
      }
      if (t.size() < 3) {
        all = false;
        d["why"] = "fewer than 3 output times on the bed after fit_from";
        d["acceleration_m_per_s2"] = nullptr;
      } else {
        const LineFit f = fit_line(t, v);
        const double err = f.slope / expected - 1.0;
        d["acceleration_m_per_s2"] = f.slope;
        d["relative_error"] = err;
        d["fit_points"] = f.points;
        d["fit_r_squared"] = f.r_squared;
        // Slip at the contact: v - omega r (omega counter-clockwise; rolling downhill along t turns clockwise
        // when the bed's outward normal is t rotated +90 degrees).
        const double sign = (tx_ * ny_ - ty_ * nx_) > 0 ? 1.0 : -1.0;
        d["final_slip_speed_m_per_s"] = (s.vx[i] * tx_ + s.vy[i] * ty_) + sign * s.omega[i] * s.radius[i];
        worst = std::max(worst, std::abs(err));
      }
      disks.push_back(d);
      curves.push_back("mu = " + format_double(mu, "%.3g") + (rolls ? " (rolls" : " (slides") + ", expected a = " +
                       format_double(expected, "%.3g") + " m/s^2)");
    }
    nlohmann::json m = {{"quantity", "largest |a / a_expected - 1| over the disks"},
                        {"unit", "1"},
                        {"expected_value", 0.0},
                        {"incline_deg", theta * 180.0 / M_PI},
                        {"g_m_per_s2", gmag_},
                        {"disks", disks}};
    m["plot"] = {{"x", "time t (s)"}, {"y", "velocity along the incline, downhill (m/s)"}, {"curves", curves}};
    m["value"] = all ? nlohmann::json(worst) : nlohmann::json(nullptr);
    if (!all) m["why"] = "a disk was not on the bed long enough to fit its acceleration";
    return m;
  }

  nlohmann::json own_state() const override { return samples_; }
  void restore_own_state(const nlohmann::json& state) override {
    samples_ = state.get<std::vector<std::vector<std::pair<double, double>>>>();
  }

 private:
  static std::vector<std::string> columns(const Scene& scene) {
    std::vector<std::string> c{"time_s"};
    for (std::size_t i = 0; i < scene.particles.list.size(); ++i) {
      c.push_back("velocity_" + std::to_string(i) + "_m_per_s");
    }
    return c;
  }

  const Wall& bed_;
  double fit_from_;
  double tx_ = 1, ty_ = 0, nx_ = 0, ny_ = 1, gmag_ = 0, sin_ = 0, cos_ = 1;
  std::vector<std::vector<std::pair<double, double>>> samples_;
};

}  // namespace

void check_incline_accelerations(const Scene& scene, JsonReader p) {
  p.expect_object({"bed", "fit_from"}, "an object {\"bed\": the name of a straight wall, \"fit_from\": s}");
  const JsonReader bed = p.child("bed");
  const Wall* w = find_wall(scene, p.string("bed", true));
  if (!w) bed.fail("the name of a wall of /geometry/walls");
  if (w->points.size() != 2 || w->closed) bed.fail("a straight wall (two points, not closed)", "a polyline");
  const double from = p.number_or("fit_from", 0.05, NumberRule::non_negative(), "s");
  if (from >= scene.time.end) p.child("fit_from").fail("a time before /time/end");
  const Vec2d a = w->points.front(), b = w->points.back();
  const double len = std::hypot(b.x - a.x, b.y - a.y);
  const double along = std::abs(scene.gravity.x * (b.x - a.x) + scene.gravity.y * (b.y - a.y)) / len;
  const double across = std::abs(scene.gravity.x * (b.y - a.y) - scene.gravity.y * (b.x - a.x)) / len;
  if (!(along > 0.0) || !(across > 0.0)) {
    bed.fail("a bed inclined to gravity (neither level nor vertical)", "a wall at 0 or 90 degrees to gravity");
  }
  if (scene.particles.generator) {
    throw SceneError(scene.file, "/particles/generator", "only listed disks (the measure names them by their rows)",
                     "a generator");
  }
}

std::unique_ptr<LessonMeasure> make_incline_accelerations(const LessonContext& c) {
  const nlohmann::json& p = c.scene.lesson->parameters;
  const double from = p.contains("fit_from") ? p["fit_from"].get<double>() : 0.05;
  return std::make_unique<InclineAccelerations>(c, *find_wall(c.scene, p["bed"].get<std::string>()), from);
}

}  // namespace debrisbox
