#include "observers/lessons/runout.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "observers/lessons/lesson_geometry.h"

namespace debrisbox {

namespace {

struct Pile {
  double front = 0.0;   // m from the back wall
  double height = 0.0;  // m: the highest disk top of the pile
};

class Runout : public LessonMeasure {
 public:
  Runout(const LessonContext& c, double back, double gap)
      : LessonMeasure(c.scene, c.out_dir, c.provenance, {"time_s", "runout_over_L0", "height_over_L0"}),
        back_(back), gap_(gap) {}

  void on_start(const Simulation& sim) override {
    const Pile p = pile(sim.state());
    l0_ = p.front;
    // H0: the mean over bins of 2 gap along x of the highest top in each (the settled surface is rough by
    // about a grain; its single highest grain would overstate a short column's height).
    const ParticleState& s = sim.state();
    const int bins = std::max(1, static_cast<int>(std::ceil(l0_ / (2.0 * gap_))));
    h0_ = mean_top(column_tops(s, back_, 2.0 * gap_, bins, floor_));
    t0_ = sim.time();
  }

  void on_row(const Simulation& sim) override {
    const Pile p = pile(sim.state());
    last_ = p;
    if (l0_ > 0.0) add_row({sim.time() - t0_, (p.front - l0_) / l0_, p.height / l0_});
    // When the front last moved by more than a tenth of the gap: the pile has stopped if that is long ago.
    if (std::abs(p.front - still_front_) > 0.1 * gap_) still_front_ = p.front, still_since_ = sim.time() - t0_;
    end_ = sim.time() - t0_;
  }

 protected:
  nlohmann::json measured(const Simulation&, const nlohmann::json&) const override {
    const double a = l0_ > 0.0 ? h0_ / l0_ : std::nan("");
    const double staron = std::min(2.5 * a, 3.25 * std::pow(a, 0.7));
    const double lube = std::min(1.2 * a, 1.9 * std::pow(a, 2.0 / 3.0));
    nlohmann::json m = {
        {"quantity", "runout (L_inf - L0) / L0 of the pile's front"},
        {"unit", "1"},
        {"aspect_ratio", a},
        {"L0_m", l0_},
        {"H0_m", h0_},
        {"L_inf_m", last_.front},
        {"final_height_m", last_.height},
        {"expected_value", staron},
        {"expected_staron_hinch", staron},
        {"expected_lube", lube},
        {"front_still_since_s", still_since_},
        {"end_s", end_},
        {"plot",
         {{"x", "time since release t (s)"},
          {"y", "over L0"},
          {"curves", {"runout (L(t) - L0) / L0", "pile height H(t) / L0"}}}}};
    // At rest: the front has not moved by a tenth of the gap over the last 0.1 s of the run.
    const bool at_rest = end_ - still_since_ >= 0.1;
    m["at_rest"] = at_rest;
    if (l0_ <= 0.0) {
      m["value"] = nullptr;
      m["why"] = "no column against the back wall at the start (check /lesson/parameters/back_wall_x)";
    } else if (!at_rest) {
      m["value"] = nullptr;
      m["why"] = "the front was still moving at the end of the run: run longer (/time/end)";
    } else {
      m["value"] = (last_.front - l0_) / l0_;
    }
    return m;
  }

  nlohmann::json own_state() const override {
    return {l0_, h0_, t0_, last_.front, last_.height, still_front_, still_since_, end_};
  }
  void restore_own_state(const nlohmann::json& s) override {
    l0_ = s[0], h0_ = s[1], t0_ = s[2], last_.front = s[3], last_.height = s[4], still_front_ = s[5];
    still_since_ = s[6], end_ = s[7];
  }

 private:
  // The pile: disk extents joined from the back wall while the next starts within gap of the reach so far.
  Pile pile(const ParticleState& s) const {
    std::vector<std::pair<double, std::size_t>> order;
    for (std::size_t i = 0; i < s.size(); ++i) {
      if (s.alive[i] && !s.fixed[i]) order.emplace_back(s.x[i] - s.radius[i], i);
    }
    std::sort(order.begin(), order.end());
    double reach = back_;
    Pile p;
    for (const auto& [left, i] : order) {
      if (left > reach + gap_) break;
      reach = std::max(reach, s.x[i] + s.radius[i]);
      p.height = std::max(p.height, s.y[i] + s.radius[i] - floor_);
    }
    p.front = reach - back_;
    return p;
  }

  double back_, gap_;
  double floor_ = 0.0;  // the floor's height: y = 0 (the demo's)
  double l0_ = 0.0, h0_ = 0.0, t0_ = 0.0;
  Pile last_;
  double still_front_ = -1.0, still_since_ = 0.0, end_ = 0.0;
};

}  // namespace

void check_runout(const Scene&, JsonReader p) {
  p.expect_object({"back_wall_x", "gap"}, "an object {\"back_wall_x\": m, \"gap\": m}");
  p.number_or("back_wall_x", 0.0, NumberRule::any(), "m");
  p.number_or("gap", 0.01, NumberRule::positive(), "m");
}

std::unique_ptr<LessonMeasure> make_runout(const LessonContext& c) {
  const nlohmann::json& p = c.scene.lesson->parameters;
  return std::make_unique<Runout>(c, p.value("back_wall_x", 0.0), p.value("gap", 0.01));
}

}  // namespace debrisbox
