#include "observers/flow_analyses.h"

#include <cmath>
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

// The columns of the analyses' files (README, "Analyses"). mean_velocity.csv: with a plain, the head sample too.
TableWriter mean_velocity_table(bool head_sample) {
  std::vector<TableColumn> c = {number_column("time_s", "s", "%.6f"),
                                number_column("mean_speed_m_per_s", "m/s", "%.9g"),
                                number_column("mean_flow_velocity_m_per_s", "m/s", "%.9g")};
  if (head_sample) {
    c.push_back(integer_column("head_sample_count"));
    c.push_back(number_column("head_sample_mean_velocity_m_per_s", "m/s", "%.9g"));
  }
  return TableWriter(std::move(c));
}

TableWriter flow_metrics_table() {
  return TableWriter({number_column("time_s", "s", "%.6f"), integer_column("isolated"),
                      number_column("isolated_fraction", "1", "%.6g"),
                      number_column("max_height_above_bed_m", "m", "%.6g"),
                      number_column("velocity_roughness", "1", "%.6g"),
                      number_column("velocity_deviation_rms_m_per_s", "m/s", "%.6g")});
}

// velocity_profiles.csv, a row per layer; u_std is NaN for a layer of fewer than two, u_takahashi without a fit.
TableWriter velocity_profiles_table() {
  return TableWriter({number_column("time_s", "s", "%.6f"), number_column("s_center_m", "m", "%.6g"),
                      integer_column("layer"), number_column("z_mid_m", "m", "%.6g"),
                      number_column("u_mean_m_per_s", "m/s", "%.9g"), integer_column("count"),
                      number_column("u_std_m_per_s", "m/s", "%.6g"), integer_column("fitted"),
                      number_column("u_takahashi_m_per_s", "m/s", "%.9g")});
}

// profile_fits.csv, a row per profile; the fit's numbers are NaN when there is no fit.
TableWriter profile_fits_table() {
  return TableWriter(
      {number_column("time_s", "s", "%.6f"), number_column("s_center_m", "m", "%.6g"),
       number_column("depth_m", "m", "%.6g"), integer_column("count"),
       number_column("surface_velocity_m_per_s", "m/s", "%.9g"), number_column("mean_velocity_m_per_s", "m/s", "%.9g"),
       number_column("mean_to_surface", "1", "%.6g"), number_column("takahashi_residual", "1", "%.6g"),
       number_column("solid_fraction", "1", "%.6g"), number_column("takahashi_depth_m", "m", "%.6g"),
       number_column("r_squared", "1", "%.6g"), integer_column("fitted_layers"), integer_column("min_layer_count"),
       integer_column("flyers"), number_column("max_top_m", "m", "%.6g")});
}

TableWriter field_table() {
  return TableWriter({integer_column("id"), number_column("x_m", "m", "%.6f"), number_column("y_m", "m", "%.6f"),
                      number_column("vx_m_per_s", "m/s", "%.6f"), number_column("vy_m_per_s", "m/s", "%.6f"),
                      number_column("radius_m", "m", "%.4f")});
}

TableWriter passes_by_radius_table() {
  return TableWriter({number_column("radius_lo_m", "m", "%.4f"), number_column("radius_hi_m", "m", "%.4f"),
                      integer_column("count"), number_column("mean_passes", "1", "%.6g")});
}

// head_radii.csv: a rank beyond the shorter list (fewer mobile particles at one time) leaves its cell empty.
TableWriter head_radii_table() {
  return TableWriter({integer_column("rank"), number_column("radius_initial_m", "m", "%.4f"),
                      number_column("radius_final_m", "m", "%.4f")});
}

}  // namespace

FlowAnalyses::FlowAnalyses(const Scene& scene, ParticleState reference, std::filesystem::path dir,
                           std::string provenance)
    : settings_(*scene.analysis),
      bed_(bed_polyline(scene)),
      dt_(scene.time.dt),
      density_(scene.density),
      dir_(std::move(dir)),
      head_(csv_comments({provenance})),
      reference_(std::move(reference)),
      mean_csv_(mean_velocity_table(settings_.plain_start.has_value())),
      metrics_csv_(flow_metrics_table()),
      profiles_csv_(velocity_profiles_table()),
      fits_csv_(profile_fits_table()),
      overturn_(settings_.head_count) {}

bool FlowAnalyses::due(const std::vector<double>& times, std::size_t next, double t) const {
  return next < times.size() && t >= times[next] - 0.5 * dt_;
}

namespace {

// The deposit as the summary reports it: at `time`, settled (head slower than deposit_velocity) or not; beside the
// bulk on the plain, the mass at rest on it (the paper's deposit, analysis/deposit.h), at rest meaning slower than
// deposit_velocity too.
nlohmann::json deposit_json(const Deposit& dep, const RestingMass& rest, double rest_speed, double time, bool settled) {
  return {{"time", time},
          {"length_m", dep.length},
          {"central_length_m", dep.central_length},
          {"max_thickness_m", dep.max_thickness},
          {"count", dep.count},
          {"behind_plain", dep.behind},
          {"settled", settled},
          {"at_rest", {{"fraction", rest.fraction},
                       {"length_m", rest.length},
                       {"max_thickness_m", rest.max_thickness},
                       {"count", rest.count},
                       {"rest_speed_m_per_s", rest_speed}}},
          {"paper_length_m", kPaperDepositLength},
          {"paper_max_thickness_m", kPaperDepositThickness}};
}

}  // namespace

nlohmann::json FlowAnalyses::deposit_at(const ParticleState& s, double t, bool settled) const {
  const Vec2d d = settings_.flow_direction;
  const double rest = settings_.deposit_velocity;
  return deposit_json(measure_deposit(s, bed_, d, settings_.plain_start),
                      measure_resting_mass(s, bed_, d, rest, settings_.plain_start), rest, t, settled);
}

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
  std::vector<TableCell> mean_row = {t, mobile ? speed / mobile : 0.0, mean_u};
  double deposit_velocity = mean_u;
  std::vector<int> head;  // the head sample, when there is a plain (also the profiles' section)
  if (settings_.plain_start) {
    head = head_sample(s, d, *settings_.plain_start);
    const double head_u = head.empty() ? 0.0 : mean_flow_velocity(s, d, head);
    mean_row.insert(mean_row.end(), {head.size(), head_u});
    // The deposition is judged on the head sample once it exists (paper Fig. 24).
    if (!head.empty()) deposit_velocity = head_u;
  }
  mean_csv_.add(mean_row);
  last_mean_velocity_ = deposit_velocity;

  const Scattering sc = measure_scattering(s, bed_);
  const VelocityRoughness vr = measure_velocity_roughness(s);
  metrics_csv_.add({t, sc.isolated, sc.isolated_fraction, sc.max_height, vr.roughness, vr.rms_deviation});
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
    deposit_ = deposit_at(s, t, true);
  }
}

namespace {

// A number for the summary: null when it is not one (no fit, no spread), as the CSVs leave its cell empty.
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
  for (std::size_t k = 0; k < p.layers.size(); ++k) {
    const Layer& l = p.layers[k];
    const double u_fit = fit.surface_velocity * takahashi_shape(l.z_mid / fit.depth);  // NaN without a fit
    profiles_csv_.add({p.time, center, k, l.z_mid, l.u_mean, l.count, l.u_std, l.fitted, u_fit});
  }
  fits_csv_.add({p.time, center, p.depth, p.count, fit.surface_velocity, p.mean_velocity, p.mean_to_surface,
                 fit.residual, p.solid_fraction, fit.depth, fit.r_squared, p.fitted_layers, p.min_layer_count, p.flyers,
                 p.max_top});
  profiles_.push_back({{"time", p.time}, {"depth_m", p.depth}, {"surface_velocity_m_per_s", json_number(fit.surface_velocity)},
                       {"takahashi_depth_m", json_number(fit.depth)}, {"r_squared", json_number(fit.r_squared)},
                       {"mean_to_surface", json_number(p.mean_to_surface)}, {"takahashi_residual", json_number(fit.residual)},
                       {"fitted_layers", p.fitted_layers}, {"min_layer_count", p.min_layer_count},
                       {"count", p.count}, {"flyers", p.flyers}});
}

void FlowAnalyses::record_field(const Simulation& sim) {
  const ParticleState& s = sim.state();
  TableText csv(field_table());
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.alive[i]) csv.add({i, s.x[i], s.y[i], s.vx[i], s.vy[i], s.radius[i]});
  }
  fields_.emplace_back(sim.time(), csv.text());
}

void FlowAnalyses::write_files(const Simulation& sim, Stage stage) {
  write_file_atomically(dir_ / "mean_velocity.csv", head_ + mean_csv_.text());
  write_file_atomically(dir_ / "flow_metrics.csv", head_ + metrics_csv_.text());
  write_file_atomically(dir_ / "head_overturn.csv", head_ + overturn_.csv());
  if (!settings_.profile_times.empty()) {
    write_file_atomically(dir_ / "velocity_profiles.csv", head_ + profiles_csv_.text());
    write_file_atomically(dir_ / "profile_fits.csv", head_ + fits_csv_.text());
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
  TableText passes(passes_by_radius_table());
  for (const RadiusClassPasses& c : passes_by_radius(reference_, now, d, settings_.radius_class_width)) {
    passes.add({c.r_lo, c.r_hi, c.count, c.mean_passes});
  }
  write_file_atomically(dir_ / "passes_by_radius.csv", head_ + passes.text());
  const HeadRadii before = head_radii(reference_, d, settings_.head_count);
  const HeadRadii after = head_radii(now, d, settings_.head_count);
  const auto radius = [](const HeadRadii& h, std::size_t k) {
    return k < h.radius.size() ? TableCell(h.radius[k]) : TableCell();
  };
  TableText ranks(head_radii_table());
  for (std::size_t k = 0; k < std::max(before.rank.size(), after.rank.size()); ++k) {
    ranks.add({k + 1, radius(before, k), radius(after, k)});
  }
  write_file_atomically(dir_ / "head_radii.csv", head_ + ranks.text());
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
    a["deposit"] = deposit_at(sim.state(), sim.time(), false);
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
  for (const TableText* csv : {&mean_csv_, &metrics_csv_, &profiles_csv_, &fits_csv_}) out.str(csv->text());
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
  for (TableText* csv : {&mean_csv_, &metrics_csv_, &profiles_csv_, &fits_csv_}) csv->restore(in.str());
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
