#include "observers/lessons/bounce_heights.h"

#include <cmath>

#include "common/format.h"
#include "common/scene_error.h"
#include "model/contact_law.h"
#include "observers/lessons/lesson_geometry.h"

namespace debrisbox {

namespace {

// The restitution of a disk of material row `disk` against the bed: its pair's, else the default class's.
double bed_restitution(const Scene& scene, MaterialRow disk, MaterialRow bed) {
  const InteractionClass* law = &scene.particle_wall;
  for (const MaterialPair& p : scene.pairs) {
    if ((p.a == disk && p.b == bed) || (p.a == bed && p.b == disk)) law = &p.law;
  }
  return law->damping == InteractionClass::Damping::restitution ? law->restitution : std::nan("");
}

// Per disk: its height above the bed (centre minus radius), and where it is in its first bounce.
struct Bounce {
  enum Phase { falling, in_contact, rising, done };
  int phase = falling;
  double h0 = 0.0, h1 = 0.0;  // m
};

class BounceHeights : public LessonMeasure {
 public:
  BounceHeights(const LessonContext& c, const Wall& bed)
      : LessonMeasure(c.scene, c.out_dir, c.provenance, columns(c.scene)), bed_y_(bed.points.front().y),
        bed_material_(bed.material) {}

  bool every_step() const override { return true; }

  void on_start(const Simulation& sim) override {
    const ParticleState& s = sim.state();
    bounces_.assign(s.size(), Bounce{});
    for (std::size_t i = 0; i < s.size(); ++i) bounces_[i].h0 = height(s, i);
  }

  void on_step(const Simulation& sim) override {
    const ParticleState& s = sim.state();
    for (std::size_t i = 0; i < s.size(); ++i) {
      Bounce& b = bounces_[i];
      if (s.fixed[i] || b.phase == Bounce::done) continue;
      const double h = height(s, i);
      if (b.phase == Bounce::falling && h <= 0.0) b.phase = Bounce::in_contact;
      if (b.phase == Bounce::in_contact && s.vy[i] > 0.0) b.phase = Bounce::rising;
      if (b.phase == Bounce::rising) {
        b.h1 = std::max(b.h1, h);
        if (s.vy[i] < 0.0) b.phase = Bounce::done;
      }
    }
  }

  void on_row(const Simulation& sim) override {
    const ParticleState& s = sim.state();
    std::vector<double> row{sim.time()};
    for (std::size_t i = 0; i < s.size(); ++i) row.push_back(height(s, i));
    add_row(row);
  }

 protected:
  nlohmann::json measured(const Simulation& sim, const nlohmann::json&) const override {
    const ParticleState& s = sim.state();
    nlohmann::json disks = nlohmann::json::array();
    double worst = 0.0;
    bool all = true;
    for (std::size_t i = 0; i < s.size(); ++i) {
      if (s.fixed[i]) continue;
      const Bounce& b = bounces_[i];
      const double e = bed_restitution(scene(), s.material[i], bed_material_);
      const double expected = std::pow(clipped_restitution(e), 2);
      const double ratio = b.h1 / b.h0;
      nlohmann::json d = {{"particle", i}, {"restitution", e}, {"drop_height_m", b.h0},
                          {"rebound_height_m", b.h1}, {"ratio", ratio}, {"e_clip_squared", expected},
                          {"e_squared", e * e}};
      if (s.material[i] > 0) d["material"] = scene().materials[s.material[i] - 1];
      if (b.phase != Bounce::done) {
        all = false;
        d["why"] = "its first rebound had not reached its top by the end of the run";
      } else {
        worst = std::max(worst, std::abs(ratio / expected - 1.0));
      }
      disks.push_back(d);
    }
    nlohmann::json m = {{"quantity", "largest |h1/h0 / e_clip^2 - 1| over the disks"}, {"unit", "1"},
                        {"expected_value", 0.0}, {"disks", disks}};
    nlohmann::json curves = nlohmann::json::array();
    for (const nlohmann::json& d : disks) {
      curves.push_back("e = " + format_double(d["restitution"].get<double>(), "%.2g") +
                       (d.contains("material") ? "" : " (default class)"));
    }
    m["plot"] = {{"x", "time t (s)"}, {"y", "height of the disk's bottom above the bed (m)"}, {"curves", curves}};
    m["value"] = all ? nlohmann::json(worst) : nlohmann::json(nullptr);
    if (!all) m["why"] = "a disk's first rebound did not finish: run longer (/time/end)";
    return m;
  }

  nlohmann::json own_state() const override {
    nlohmann::json list = nlohmann::json::array();
    for (const Bounce& b : bounces_) list.push_back({b.phase, b.h0, b.h1});
    return list;
  }
  void restore_own_state(const nlohmann::json& state) override {
    bounces_.clear();
    for (const nlohmann::json& b : state) bounces_.push_back({b[0].get<int>(), b[1].get<double>(), b[2].get<double>()});
  }

 private:
  static std::vector<std::string> columns(const Scene& scene) {
    std::vector<std::string> c{"time_s"};
    for (std::size_t i = 0; i < scene.particles.list.size(); ++i) c.push_back("height_" + std::to_string(i) + "_m");
    return c;
  }
  double height(const ParticleState& s, std::size_t i) const { return s.y[i] - s.radius[i] - bed_y_; }

  double bed_y_;
  MaterialRow bed_material_;
  std::vector<Bounce> bounces_;
};

}  // namespace

void check_bounce_heights(const Scene& scene, JsonReader p) {
  p.expect_object({"bed"}, "an object {\"bed\": the name of a level wall}");
  const JsonReader bed = p.child("bed");
  const Wall* w = find_wall(scene, p.string("bed", true));
  if (!w) bed.fail("the name of a wall of /geometry/walls");
  for (const Vec2d& q : w->points) {
    if (q.y != w->points.front().y) bed.fail("a level wall (every point at one height)", "a wall that is not level");
  }
  if (scene.particles.generator) {
    throw SceneError(scene.file, "/particles/generator", "only listed disks (the measure names them by their rows)",
                     "a generator");
  }
}

std::unique_ptr<LessonMeasure> make_bounce_heights(const LessonContext& c) {
  return std::make_unique<BounceHeights>(c, *find_wall(c.scene, c.scene.lesson->parameters["bed"].get<std::string>()));
}

}  // namespace debrisbox
