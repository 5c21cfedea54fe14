#include "observers/wall_probe.h"

#include <cmath>
#include <stdexcept>

#include "io/atomic_file.h"
#include "io/table_writer.h"

namespace debrisbox {

namespace {

// wall_<name>.csv: every output interval, the total over the wall's elements.
TableWriter wall_totals_table() {
  return TableWriter({number_column("time_s", "s", "%.6f"), number_column("normal_force_mean_N_per_m", "N/m", "%.9g"),
                      number_column("normal_force_peak_N_per_m", "N/m", "%.9g"),
                      number_column("moment_mean_Nm_per_m", "N m/m", "%.9g"),
                      number_column("moment_peak_Nm_per_m", "N m/m", "%.9g")});
}

// wall_<name>_elements.csv: every output interval, a row per element (its middle, its mean force).
TableWriter wall_elements_table() {
  return TableWriter({number_column("time_s", "s", "%.6f"), integer_column("element"),
                      number_column("x_m", "m", "%.6g"), number_column("y_m", "m", "%.6g"),
                      number_column("fx_mean_N_per_m", "N/m", "%.9g"), number_column("fy_mean_N_per_m", "N/m", "%.9g"),
                      number_column("normal_mean_N_per_m", "N/m", "%.9g")});
}

// wall_<name>_runup.csv: the band on the loaded face (observe_runup).
TableWriter wall_runup_table() {
  return TableWriter({number_column("time_s", "s", "%.6f"), integer_column("band_count"),
                      number_column("max_runup_m", "m", "%.6g"),
                      number_column("mean_along_wall_velocity_m_per_s", "m/s", "%.6g")});
}

}  // namespace

WallProbe::WallProbe(const Scene& scene, const Simulation& sim, std::size_t wall, Vec2d push, std::filesystem::path dir,
                     std::string provenance)
    : dir_(std::move(dir)),
      name_(scene.walls[wall].name),
      totals_csv_(wall_totals_table()),
      elements_csv_(wall_elements_table()),
      runup_csv_(wall_runup_table()) {
  head_ = csv_comments({provenance + ", wall " + name_});
  const std::vector<WallSegment>& segs = sim.segments();
  for (std::size_t k = 0; k < segs.size(); ++k) {
    if (static_cast<std::size_t>(segs[k].wall) != wall) continue;
    segments_.push_back(k);
    mid_x_.push_back(segs[k].ax + 0.5 * segs[k].length * segs[k].ux);
    mid_y_.push_back(segs[k].ay + 0.5 * segs[k].length * segs[k].uy);
  }
  const Wall& w = scene.walls[wall];
  base_ = w.points.front();
  const Vec2d tip = w.points.back();
  const double dx = tip.x - base_.x, dy = tip.y - base_.y;
  height_ = std::hypot(dx, dy);
  // Normal of the wall's base-to-tip direction, turned to face the way the flow pushes.
  normal_ = Vec2d{-dy / height_, dx / height_};
  if (normal_.x * push.x + normal_.y * push.y < 0.0) {
    normal_ = Vec2d{-normal_.x, -normal_.y};
    moment_sign_ = -1.0;  // so that a push along the normal gives a positive moment about the base
  }
  sum_fx_.assign(segments_.size(), 0.0);
  sum_fy_.assign(segments_.size(), 0.0);
  summary_.wall = name_;
  if (scene.analysis) estimate_ = std::make_unique<WallLoadEstimate>(scene, base_, normal_);
}

void WallProbe::on_row(const Simulation& sim) {
  row(sim.time());
  observe_runup(sim.state(), sim.time());
  if (estimate_ && summary_.impact_time >= 0.0) estimate_->observe(sim);
}

void WallProbe::accumulate(const Simulation& sim) {
  const std::vector<double>& fx = sim.segment_force_x();
  const std::vector<double>& fy = sim.segment_force_y();
  const std::vector<double>& mz = sim.segment_moment();
  double fn = 0.0, m = 0.0;
  for (std::size_t e = 0; e < segments_.size(); ++e) {
    const std::size_t k = segments_[e];
    sum_fx_[e] += fx[k];
    sum_fy_[e] += fy[k];
    fn += fx[k] * normal_.x + fy[k] * normal_.y;
    m += moment_sign_ * mz[k];
  }
  sum_normal_ += fn;
  sum_moment_ += m;
  max_normal_ = std::max(max_normal_, fn);
  max_moment_ = std::max(max_moment_, std::abs(m));
  ++steps_;
  const double t = sim.time();
  if (summary_.impact_time < 0.0 && (fn != 0.0 || m != 0.0)) summary_.impact_time = t;
  if (summary_.impact_time >= 0.0) {
    ++steps_after_impact_;
    total_normal_after_ += fn;
    total_moment_after_ += m;
  }
  if (fn > summary_.peak_normal_force) {
    summary_.peak_normal_force = fn;
    summary_.peak_time = t;
  }
  summary_.peak_moment = std::max(summary_.peak_moment, std::abs(m));
}

void WallProbe::row(double time) {
  const double n = steps_ > 0 ? static_cast<double>(steps_) : 1.0;
  totals_csv_.add({time, sum_normal_ / n, max_normal_, sum_moment_ / n, max_moment_});
  for (std::size_t e = 0; e < segments_.size(); ++e) {
    const double fx = sum_fx_[e] / n, fy = sum_fy_[e] / n;
    elements_csv_.add({time, e, mid_x_[e], mid_y_[e], fx, fy, fx * normal_.x + fy * normal_.y});
    sum_fx_[e] = sum_fy_[e] = 0.0;
  }
  sum_normal_ = sum_moment_ = max_normal_ = max_moment_ = 0.0;
  steps_ = 0;
}

// Particles in a band 3 m deep on the wall's loaded face: the highest top along the wall, and their mean
// velocity along it (up positive). Running up shows as a rising top with positive velocity; falling
// back as a negative velocity after the peak.
void WallProbe::observe_runup(const ParticleState& s, double time) {
  constexpr double kBand = 3.0;
  // Along the wall, oriented from the base towards the tip.
  double dirx = -normal_.y, diry = normal_.x;
  if (segments_.empty()) return;
  const double tipx = mid_x_.back() - base_.x, tipy = mid_y_.back() - base_.y;
  if (dirx * tipx + diry * tipy < 0) {
    dirx = -dirx;
    diry = -diry;
  }
  int count = 0;
  double top = 0.0, v_along = 0.0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (!s.mobile(i)) continue;
    const double rx = s.x[i] - base_.x, ry = s.y[i] - base_.y;
    const double along = rx * dirx + ry * diry;
    const double off = -(rx * normal_.x + ry * normal_.y);  // distance in front of the face (upstream)
    if (off < 0.0 || off > kBand + s.radius[i] || along < 0.0 || along > height_) continue;
    ++count;
    top = std::max(top, along + s.radius[i]);
    v_along += s.vx[i] * dirx + s.vy[i] * diry;
  }
  const double v = count ? v_along / count : 0.0;
  runup_csv_.add({time, count, top, v});
  if (top > summary_.max_runup) {
    summary_.max_runup = top;
    summary_.max_runup_time = time;
  }
  summary_.max_rising_speed = std::max(summary_.max_rising_speed, v);
  if (summary_.max_runup > 0.0 && time > summary_.max_runup_time) {
    summary_.max_falling_speed = std::max(summary_.max_falling_speed, -v);
    if (summary_.max_runup > height_ / 3.0 && -v > 0.5) summary_.ran_up_and_fell_back = true;
  }
}

WallProbeSummary WallProbe::summary() const {
  WallProbeSummary s = summary_;
  if (steps_after_impact_ > 0) {
    s.mean_normal_force_after_impact = total_normal_after_ / static_cast<double>(steps_after_impact_);
    s.mean_moment_after_impact = total_moment_after_ / static_cast<double>(steps_after_impact_);
  }
  return s;
}

void WallProbe::write_files(const Simulation&, Stage) {
  write_file_atomically(dir_ / ("wall_" + name_ + ".csv"), head_ + totals_csv_.text());
  write_file_atomically(dir_ / ("wall_" + name_ + "_elements.csv"), head_ + elements_csv_.text());
  write_file_atomically(dir_ / ("wall_" + name_ + "_runup.csv"), head_ + runup_csv_.text());
}

void WallProbe::summarise(const Simulation&, nlohmann::json& out, nlohmann::json&) const {
  const WallProbeSummary w = summary();
  out["walls"][w.wall] = {{"impact_time", w.impact_time},
                          {"peak_normal_force_N_per_m", w.peak_normal_force},
                          {"peak_time", w.peak_time},
                          {"peak_moment_Nm_per_m", w.peak_moment},
                          {"mean_normal_force_after_impact_N_per_m", w.mean_normal_force_after_impact},
                          {"mean_moment_after_impact_Nm_per_m", w.mean_moment_after_impact},
                          {"max_runup_m", w.max_runup},
                          {"max_runup_time", w.max_runup_time},
                          {"max_rising_speed_m_per_s", w.max_rising_speed},
                          {"max_falling_speed_m_per_s", w.max_falling_speed},
                          {"ran_up_and_fell_back", w.ran_up_and_fell_back}};
  if (estimate_ && !estimate_->estimate().is_null()) {
    out["analysis"]["wall_design_estimates"][name_] =
        estimate_->with_measured(w.peak_normal_force, w.mean_normal_force_after_impact);
  }
}

void WallProbe::save(BinaryWriter& out) const {
  out.vec(sum_fx_);
  out.vec(sum_fy_);
  for (double v : {sum_normal_, sum_moment_, max_normal_, max_moment_, total_normal_after_, total_moment_after_}) {
    out.f64(v);
  }
  out.u64(static_cast<std::uint64_t>(steps_));
  out.u64(static_cast<std::uint64_t>(steps_after_impact_));
  const WallProbeSummary& s = summary_;
  for (double v : {s.impact_time, s.peak_normal_force, s.peak_time, s.peak_moment, s.max_runup, s.max_runup_time,
                   s.max_rising_speed, s.max_falling_speed}) {
    out.f64(v);
  }
  out.u8(s.ran_up_and_fell_back ? 1 : 0);
  for (const TableText* csv : {&totals_csv_, &elements_csv_, &runup_csv_}) out.str(csv->text());
  out.u8(estimate_ ? 1 : 0);
  if (estimate_) estimate_->save(out);
}

void WallProbe::restore(BinaryReader& in) {
  std::vector<double> fx = in.vec<double>(), fy = in.vec<double>();
  if (fx.size() != segments_.size() || fy.size() != segments_.size()) {
    throw std::runtime_error("wall " + name_ + ": " + std::to_string(fx.size()) + " elements in the checkpoint, " +
                             std::to_string(segments_.size()) + " in the scene");
  }
  sum_fx_ = std::move(fx);
  sum_fy_ = std::move(fy);
  for (double* v : {&sum_normal_, &sum_moment_, &max_normal_, &max_moment_, &total_normal_after_, &total_moment_after_}) {
    *v = in.f64();
  }
  steps_ = static_cast<std::int64_t>(in.u64());
  steps_after_impact_ = static_cast<std::int64_t>(in.u64());
  WallProbeSummary& s = summary_;
  for (double* v : {&s.impact_time, &s.peak_normal_force, &s.peak_time, &s.peak_moment, &s.max_runup,
                    &s.max_runup_time, &s.max_rising_speed, &s.max_falling_speed}) {
    *v = in.f64();
  }
  s.ran_up_and_fell_back = in.u8() != 0;
  for (TableText* csv : {&totals_csv_, &elements_csv_, &runup_csv_}) csv->restore(in.str());
  const bool has_estimate = in.u8() != 0;
  if (has_estimate != static_cast<bool>(estimate_)) throw std::runtime_error("wall " + name_ + ": design estimate mismatch");
  if (estimate_) estimate_->restore(in);
}

}  // namespace debrisbox
