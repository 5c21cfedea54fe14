#include "observers/lessons/flow_speed.h"

#include <cmath>
#include <limits>

#include "common/scene_error.h"

namespace debrisbox {

namespace {

class FlowSpeed : public LessonMeasure {
 public:
  FlowSpeed(const LessonContext& c, double at)
      : LessonMeasure(c.scene, c.out_dir, c.provenance, {"time_s", "mean_velocity_m_per_s", "front_advance_m"}),
        at_(at), d_(c.scene.output.front_direction) {}

  void on_start(const Simulation& sim) override {
    if (std::isnan(front0_)) front0_ = front(sim.state());
  }

  void on_row(const Simulation& sim) override {
    const ParticleState& s = sim.state();
    double sum = 0.0;
    int n = 0;
    for (std::size_t i = 0; i < s.size(); ++i) {
      if (s.fixed[i] || !s.alive[i]) continue;
      sum += s.vx[i] * d_.x + s.vy[i] * d_.y;
      ++n;
    }
    const double v = n > 0 ? sum / n : 0.0;
    const double advance = front(s) - front0_;
    add_row({sim.time(), v, advance});
    // The first output time at or after the stated one (half a step of slack for the clock's round-off).
    if (std::isnan(t_) && sim.time() >= at_ - 0.5 * scene().time.dt) {
      t_ = sim.time();
      v_ = v;
      advance_ = advance;
    }
  }

 protected:
  nlohmann::json measured(const Simulation&, const nlohmann::json&) const override {
    nlohmann::json m = {{"quantity", "mean velocity of the mobile disks along the front direction at t = " +
                                         std::to_string(at_) + " s"},
                        {"unit", "m/s"},
                        {"expected_value", nullptr},
                        {"water", scene().water.has_value()}};
    if (std::isnan(t_)) {
      m["value"] = nullptr;
      m["why"] = "the run ended before /lesson/parameters/time";
    } else {
      m["value"] = v_;
      m["time_s"] = t_;
      m["front_advance_m"] = advance_;
    }
    m["plot"] = {{"x", "time t (s)"},
                 {"y", "mean velocity (m/s); front advance (m)"},
                 {"curves", {"mean velocity along the flow (m/s)", "front advance (m)"}}};
    return m;
  }
  nlohmann::json own_state() const override { return {front0_, t_, v_, advance_}; }
  void restore_own_state(const nlohmann::json& s) override {
    const auto get = [&](int k) {
      return s[k].is_null() ? std::numeric_limits<double>::quiet_NaN() : s[k].get<double>();
    };
    front0_ = get(0);
    t_ = get(1);
    v_ = get(2);
    advance_ = get(3);
  }

 private:
  double front(const ParticleState& s) const {
    double f = -std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < s.size(); ++i) {
      if (!s.fixed[i] && s.alive[i]) f = std::max(f, s.x[i] * d_.x + s.y[i] * d_.y);
    }
    return f;
  }

  double at_;
  Vec2d d_;
  double front0_ = std::numeric_limits<double>::quiet_NaN();
  double t_ = std::numeric_limits<double>::quiet_NaN();
  double v_ = 0.0, advance_ = 0.0;
};

}  // namespace

void check_flow_speed(const Scene& scene, JsonReader p) {
  p.expect_object({"time"}, "an object {\"time\": s}");
  const double t = p.number("time", NumberRule::interval(0.0, true, scene.time.end, false, {}, "time.end"), "s");
  (void)t;
}

std::unique_ptr<LessonMeasure> make_flow_speed(const LessonContext& c) {
  return std::make_unique<FlowSpeed>(c, c.scene.lesson->parameters["time"].get<double>());
}

}  // namespace debrisbox
