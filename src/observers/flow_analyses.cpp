#include "observers/flow_analyses.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "analysis/deposit.h"
#include "analysis/head_sample.h"
#include "analysis/scattering.h"
#include "analysis/segregation.h"
#include "analysis/velocity_roughness.h"
#include "common/format.h"
#include "io/atomic_file.h"

namespace debrisbox {

namespace {

// The paper's deposit (section 5, Fig. 25), printed beside ours.
constexpr double kPaperDepositLength = 86.8, kPaperDepositThickness = 10.7;

}  // namespace

FlowAnalyses::FlowAnalyses(const Scene& scene, ParticleState reference, std::filesystem::path dir,
                           std::string provenance)
    : settings_(*scene.analysis),
      bed_(bed_polyline(scene)),
      dt_(scene.time.dt),
      density_(scene.density),
      dir_(std::move(dir)),
      head_("# " + provenance + "\n"),
      reference_(std::move(reference)),
      overturn_(settings_.head_count) {
  mean_csv_ = "time_s,mean_speed_m_per_s,mean_flow_velocity_m_per_s";
  if (settings_.plain_start) mean_csv_ += ",head_sample_count,head_sample_mean_velocity_m_per_s";
  mean_csv_ += "\n";
  metrics_csv_ = "time_s,isolated,isolated_fraction,max_height_above_bed_m,velocity_roughness,"
                 "velocity_deviation_rms_m_per_s\n";
  profiles_csv_ = "time_s,s_center_m,layer,z_mid_m,u_mean_m_per_s,count,u_std_m_per_s,fitted,u_takahashi_m_per_s\n";
  fits_csv_ = "time_s,s_center_m,depth_m,count,surface_velocity_m_per_s,mean_velocity_m_per_s,mean_to_surface,"
              "takahashi_residual,solid_fraction,takahashi_depth_m,r_squared,fitted_layers,min_layer_count,flyers,"
              "max_top_m\n";
}

bool FlowAnalyses::due(const std::vector<double>& times, std::size_t next, double t) const {
  return next < times.size() && t >= times[next] - 0.5 * dt_;
}

namespace {

// The deposit as the summary reports it: at `time`, settled (head slower than deposit_velocity) or not.
nlohmann::json deposit_json(const Deposit& dep, double time, bool settled) {
  return {{"time", time},
          {"length_m", dep.length},
          {"central_length_m", dep.central_length},
          {"max_thickness_m", dep.max_thickness},
          {"count", dep.count},
          {"behind_plain", dep.behind},
          {"settled", settled},
          {"paper_length_m", kPaperDepositLength},
          {"paper_max_thickness_m", kPaperDepositThickness}};
}

}  // namespace

void FlowAnalyses::on_row(const Simulation& sim) {
  const ParticleState& s = sim.state();
  const double t = sim.time();
  const Vec2d d = settings_.flow_direction;
  double speed = 0.0;
  int mobile = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (!s.mobile(i)) continue;
    speed += std::hypot(s.vx[i], s.vy[i]);
    ++mobile;
  }
  const double mean_u = mean_flow_velocity(s, d);
  char line[256];
  std::snprintf(line, sizeof line, "%.6f,%.9g,%.9g", t, mobile ? speed / mobile : 0.0, mean_u);
  mean_csv_ += line;
  double deposit_velocity = mean_u;
  std::vector<int> head;  // the head sample, when there is a plain (also the profiles' section)
  if (settings_.plain_start) {
    head = head_sample(s, d, *settings_.plain_start);
    const double head_u = head.empty() ? 0.0 : mean_flow_velocity(s, d, head);
    std::snprintf(line, sizeof line, ",%zu,%.9g", head.size(), head_u);
    mean_csv_ += line;
    // The deposition is judged on the head sample once it exists (paper Fig. 24).
    if (!head.empty()) deposit_velocity = head_u;
  }
  mean_csv_ += "\n";
  last_mean_velocity_ = deposit_velocity;

  const Scattering sc = measure_scattering(s, bed_);
  const VelocityRoughness vr = measure_velocity_roughness(s);
  std::snprintf(line, sizeof line, "%.6f,%d,%.6g,%.6g,%.6g,%.6g\n", t, sc.isolated, sc.isolated_fraction,
                sc.max_height, vr.roughness, vr.rms_deviation);
  metrics_csv_ += line;
  max_isolated_ = std::max<std::int64_t>(max_isolated_, sc.isolated);
  max_height_ = std::max(max_height_, sc.max_height);
  // Averaged only while the flow moves (>= 1 m/s): at rest the ratio is noise over nothing.
  if (vr.count > 0 && vr.mean_speed >= 1.0) {
    roughness_sum_ += vr.roughness;
    deviation_sum_ += vr.rms_deviation;
    ++roughness_rows_;
  }

  overturn_.record(t, s, bed_, d);

  while (due(settings_.profile_times, next_profile_, t)) {
    record_profile(sim, settings_.plain_start ? &head : nullptr);
    ++next_profile_;
  }
  while (due(settings_.field_times, next_field_, t)) {
    record_field(sim);
    ++next_field_;
  }
  if (deposit_.is_null() && t > sim.time_origin() + 0.5 && std::abs(deposit_velocity) < settings_.deposit_velocity) {
    deposit_ = deposit_json(measure_deposit(s, bed_, d, settings_.plain_start), t, true);
  }
}

namespace {

// A number for a CSV cell: empty when not a number (no fit, no spread), which CsvTable reads back as NaN.
std::string csv_number(double v, const char* printf_format) {
  return std::isfinite(v) ? format_double(v, printf_format) : std::string();
}

// The same for the summary: null.
nlohmann::json json_number(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(); }

}  // namespace

void FlowAnalyses::record_profile(const Simulation& sim, const std::vector<int>* head) {
  const ParticleState& s = sim.state();
  const Vec2d d = settings_.flow_direction;
  double center = 0.0;
  if (settings_.profile_section) {
    center = *settings_.profile_section;
  } else if (head) {
    center = head->empty() ? flow_centroid_s(s, d, nullptr) : flow_centroid_s(s, d, head);
  } else {
    center = flow_centroid_s(s, d, nullptr);
  }
  VelocityProfile p = velocity_profile(s, bed_, d, center, settings_.profile_half_width, settings_.profile_layers,
                                       settings_.profile_min_layer_count);
  p.time = sim.time();
  const TakahashiFit& fit = p.fit;
  char line[320];
  for (std::size_t k = 0; k < p.layers.size(); ++k) {
    const Layer& l = p.layers[k];
    const double u_fit = fit.surface_velocity * takahashi_shape(l.z_mid / fit.depth);  // NaN without a fit
    std::snprintf(line, sizeof line, "%.6f,%.6g,%zu,%.6g,%.9g,%d,%s,%d,%s\n", p.time, center, k, l.z_mid, l.u_mean,
                  l.count, csv_number(l.u_std, "%.6g").c_str(), l.fitted ? 1 : 0, csv_number(u_fit, "%.9g").c_str());
    profiles_csv_ += line;
  }
  std::snprintf(line, sizeof line, "%.6f,%.6g,%.6g,%d,%s,%.9g,%s,%s,%.6g,%s,%s,%d,%d,%d,%.6g\n", p.time, center,
                p.depth, p.count, csv_number(fit.surface_velocity, "%.9g").c_str(), p.mean_velocity,
                csv_number(p.mean_to_surface, "%.6g").c_str(), csv_number(fit.residual, "%.6g").c_str(),
                p.solid_fraction, csv_number(fit.depth, "%.6g").c_str(), csv_number(fit.r_squared, "%.6g").c_str(),
                p.fitted_layers, p.min_layer_count, p.flyers, p.max_top);
  fits_csv_ += line;
  profiles_.push_back({{"time", p.time}, {"depth_m", p.depth}, {"surface_velocity_m_per_s", json_number(fit.surface_velocity)},
                       {"takahashi_depth_m", json_number(fit.depth)}, {"r_squared", json_number(fit.r_squared)},
                       {"mean_to_surface", json_number(p.mean_to_surface)}, {"takahashi_residual", json_number(fit.residual)},
                       {"fitted_layers", p.fitted_layers}, {"min_layer_count", p.min_layer_count},
                       {"count", p.count}, {"flyers", p.flyers}});
}

void FlowAnalyses::record_field(const Simulation& sim) {
  const ParticleState& s = sim.state();
  std::string csv = "id,x_m,y_m,vx_m_per_s,vy_m_per_s,radius_m\n";
  char line[192];
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (!s.alive[i]) continue;
    std::snprintf(line, sizeof line, "%zu,%.6f,%.6f,%.6f,%.6f,%.4f\n", i, s.x[i], s.y[i], s.vx[i], s.vy[i],
                  s.radius[i]);
    csv += line;
  }
  fields_.emplace_back(sim.time(), std::move(csv));
}

void FlowAnalyses::write_files(const Simulation& sim, Stage stage) {
  write_file_atomically(dir_ / "mean_velocity.csv", head_ + mean_csv_);
  write_file_atomically(dir_ / "flow_metrics.csv", head_ + metrics_csv_);
  write_file_atomically(dir_ / "head_overturn.csv", head_ + overturn_.csv());
  if (!settings_.profile_times.empty()) {
    write_file_atomically(dir_ / "velocity_profiles.csv", head_ + profiles_csv_);
    write_file_atomically(dir_ / "profile_fits.csv", head_ + fits_csv_);
  }
  for (const auto& [t, csv] : fields_) {
    write_file_atomically(dir_ / "fields" / ("t" + format_double(t, "%.6g") + ".csv"), head_ + csv);
  }
  if (stage == Stage::end) write_segregation(sim);
}

// Boulder concentration (section 6): passes per radius class, radii by rank from the head.
void FlowAnalyses::write_segregation(const Simulation& sim) const {
  const Vec2d d = settings_.flow_direction;
  const ParticleState& now = sim.state();
  std::string passes_csv = head_ + "radius_lo_m,radius_hi_m,count,mean_passes\n";
  char line[192];
  for (const RadiusClassPasses& c : passes_by_radius(reference_, now, d, settings_.radius_class_width)) {
    std::snprintf(line, sizeof line, "%.4f,%.4f,%d,%.6g\n", c.r_lo, c.r_hi, c.count, c.mean_passes);
    passes_csv += line;
  }
  write_file_atomically(dir_ / "passes_by_radius.csv", passes_csv);
  const HeadRadii before = head_radii(reference_, d, settings_.head_count);
  const HeadRadii after = head_radii(now, d, settings_.head_count);
  std::string ranks_csv = head_ + "rank,radius_initial_m,radius_final_m\n";
  for (std::size_t k = 0; k < std::max(before.rank.size(), after.rank.size()); ++k) {
    std::snprintf(line, sizeof line, "%zu,%s,%s\n", k + 1,
                  k < before.radius.size() ? format_double(before.radius[k], "%.4f").c_str() : "",
                  k < after.radius.size() ? format_double(after.radius[k], "%.4f").c_str() : "");
    ranks_csv += line;
  }
  write_file_atomically(dir_ / "head_radii.csv", ranks_csv);
}

void FlowAnalyses::summarise(const Simulation& sim, nlohmann::json& summary, nlohmann::json&) const {
  const Vec2d d = settings_.flow_direction;
  const HeadRadii before = head_radii(reference_, d, settings_.head_count);
  const HeadRadii after = head_radii(sim.state(), d, settings_.head_count);
  nlohmann::json& a = summary["analysis"];  // shared with the wall probes' design estimates
  a["mean_flow_velocity_end_m_per_s"] = last_mean_velocity_;
  a["scattering"] = {{"max_isolated", max_isolated_}, {"max_height_above_bed_m", max_height_}};
  const double rows = static_cast<double>(roughness_rows_);
  a["velocity_roughness_mean"] = roughness_rows_ ? roughness_sum_ / rows : 0.0;
  a["velocity_deviation_rms_mean_m_per_s"] = roughness_rows_ ? deviation_sum_ / rows : 0.0;
  a["segregation"] = {{"head_count", settings_.head_count},
                      {"initial", {{"slope_m_per_rank", before.slope}, {"intercept_m", before.intercept},
                                   {"mean_radius_m", before.mean_radius}}},
                      {"final", {{"slope_m_per_rank", after.slope}, {"intercept_m", after.intercept},
                                 {"mean_radius_m", after.mean_radius}}}};
  a["profiles"] = profiles_;
  a["head_overturn"] = overturn_.summary();
  if (!deposit_.is_null()) {
    a["deposit"] = deposit_;
  } else if (settings_.plain_start) {
    a["deposit"] = deposit_json(measure_deposit(sim.state(), bed_, d, settings_.plain_start), sim.time(), false);
  }
}

namespace {

// The reference state's arrays that the segregation analysis reads (masses follow from the density).
void save_particles(BinaryWriter& out, const ParticleState& s) {
  for (const auto* v : {&s.x, &s.y, &s.vx, &s.vy, &s.radius}) out.vec(*v);
  out.vec(s.fixed);
  out.vec(s.alive);
}

ParticleState restore_particles(BinaryReader& in, double density) {
  ParticleState s;
  std::vector<double> x = in.vec<double>();
  s.resize(x.size());
  s.x = std::move(x);
  for (auto* v : {&s.y, &s.vx, &s.vy, &s.radius}) *v = in.vec<double>();
  s.fixed = in.vec<std::uint8_t>();
  s.alive = in.vec<std::uint8_t>();
  for (const auto* v : {&s.y, &s.vx, &s.vy, &s.radius}) {
    if (v->size() != s.size()) throw std::runtime_error("analyses: inconsistent reference state");
  }
  if (s.fixed.size() != s.size() || s.alive.size() != s.size()) {
    throw std::runtime_error("analyses: inconsistent reference state");
  }
  for (std::size_t i = 0; i < s.size(); ++i) s.set_mass_properties(i, density);
  return s;
}

}  // namespace

void FlowAnalyses::save(BinaryWriter& out) const {
  save_particles(out, reference_);
  out.u64(next_profile_);
  out.u64(next_field_);
  for (const std::string* csv : {&mean_csv_, &metrics_csv_, &profiles_csv_, &fits_csv_}) out.str(*csv);
  out.u64(fields_.size());
  for (const auto& [t, csv] : fields_) {
    out.f64(t);
    out.str(csv);
  }
  save_json(out, profiles_);
  save_json(out, deposit_);
  for (double v : {roughness_sum_, deviation_sum_, max_height_, last_mean_velocity_}) out.f64(v);
  out.u64(static_cast<std::uint64_t>(roughness_rows_));
  out.u64(static_cast<std::uint64_t>(max_isolated_));
  overturn_.save(out);
}

void FlowAnalyses::restore(BinaryReader& in) {
  reference_ = restore_particles(in, density_);
  next_profile_ = in.u64();
  next_field_ = in.u64();
  for (std::string* csv : {&mean_csv_, &metrics_csv_, &profiles_csv_, &fits_csv_}) *csv = in.str();
  const std::uint64_t fields = in.u64();
  if (fields > in.remaining() / 16) throw std::runtime_error("analyses: corrupt field count");
  fields_.resize(static_cast<std::size_t>(fields));
  for (auto& [t, csv] : fields_) {
    t = in.f64();
    csv = in.str();
  }
  profiles_ = restore_json(in);
  deposit_ = restore_json(in);
  for (double* v : {&roughness_sum_, &deviation_sum_, &max_height_, &last_mean_velocity_}) *v = in.f64();
  roughness_rows_ = static_cast<std::int64_t>(in.u64());
  max_isolated_ = static_cast<std::int64_t>(in.u64());
  overturn_.restore(in);
}

}  // namespace debrisbox
