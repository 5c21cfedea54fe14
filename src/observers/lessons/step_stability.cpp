#include "observers/lessons/step_stability.h"

#include <algorithm>

namespace debrisbox {

namespace {

class StepStability : public LessonMeasure {
 public:
  explicit StepStability(const LessonContext& c)
      : LessonMeasure(c.scene, c.out_dir, c.provenance, {"time_s", "max_overlap_ratio", "watchdog_limit"}) {}

  void on_row(const Simulation& sim) override {
    const double ratio = sim.measure_contacts().max_overlap_ratio;
    largest_ = std::max(largest_, ratio);
    add_row({sim.time(), ratio, scene().watchdog.max_overlap_ratio});
  }

 protected:
  nlohmann::json measured(const Simulation&, const nlohmann::json& summary) const override {
    const nlohmann::json& t = summary.at("time");
    const nlohmann::json& w = summary.at("watchdog");
    nlohmann::json m = {{"quantity", "time step over the critical step, dt / dt_c"},
                        {"unit", "1"},
                        {"value", t.at("dt_ratio")},
                        {"expected_value", nullptr},
                        {"dt_s", t.at("dt")},
                        {"critical_dt_s", t.at("critical_dt")},
                        {"largest_overlap_ratio_at_output_times", largest_},
                        {"watchdog_state", w.at("state")}};
    if (w.at("state") == "tripped") {
      m["stopped_at_s"] = w.at("time");
      m["watchdog_reason"] = w.at("reason");
      m["watchdog_particle"] = w.at("particle");
      m["watchdog_message"] = w.at("message");
    }
    m["plot"] = {{"x", "time t (s)"},
                 {"y", "largest overlap / smaller radius"},
                 {"curves", {"largest overlap ratio (at output times)", "watchdog limit"}}};
    return m;
  }
  nlohmann::json own_state() const override { return largest_; }
  void restore_own_state(const nlohmann::json& state) override { largest_ = state.get<double>(); }

 private:
  double largest_ = 0.0;
};

}  // namespace

void check_step_stability(const Scene&, JsonReader p) {
  if (!p.is_missing()) p.expect_object({}, "an empty object (the measure has no parameters)");
}

std::unique_ptr<LessonMeasure> make_step_stability(const LessonContext& c) { return std::make_unique<StepStability>(c); }

}  // namespace debrisbox
