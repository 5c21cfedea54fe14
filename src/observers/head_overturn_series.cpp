#include "observers/head_overturn_series.h"

#include <cmath>
#include <stdexcept>

#include "analysis/scattering.h"

namespace debrisbox {

namespace {

// A head slower than this is settling or at rest: its rotation is the jitter of grains in contact, not a
// flow's, so the means leave it out (the same threshold as the velocity roughness's average).
constexpr double kMovingSpeed = 1.0;  // m/s

// head_overturn.csv's columns: the head at the row's time, then its turnover counts since the start.
TableWriter head_overturn_table() {
  return TableWriter({number_column("time_s", "s", "%.6f"), integer_column("head_count"),
                      number_column("head_velocity_m_per_s", "m/s", "%.9g"),
                      number_column("forward_rotation", "1", "%.6g"), number_column("shear_rate_per_s", "1/s", "%.6g"),
                      integer_column("laid_down"), integer_column("lifted"), integer_column("through_down"),
                      integer_column("through_up")});
}

}  // namespace

HeadOverturnSeries::HeadOverturnSeries(int head_count) : head_count_(head_count), csv_(head_overturn_table()) {}

void HeadOverturnSeries::record(double time, const ParticleState& state, const Bed& bed, Vec2d d) {
  const std::vector<int> head = head_of_mass(state, d, head_count_, isolated_mask(state, bed));
  const HeadRotation rot = head_rotation(state, bed, d, head);
  // The bed layer: a grain whose lowest point is within a median radius of the bed leaves no room under it
  // for a median grain (which needs two median radii), nor, in the paper scenes, for the smallest (0.15 m
  // in radius: 0.3 m across, the median radius).
  bed_gap_ = median_mobile_radius(state);
  if (zones_.last.size() != state.size()) {
    zones_.entered.assign(state.size(), static_cast<std::uint8_t>(HeadZone::none));
    zones_.last = zones_.entered;
  }
  const HeadTurnover now = update_head_zones(state, bed, head, bed_gap_, zones_);
  turnover_.laid_down += now.laid_down;
  turnover_.lifted += now.lifted;
  turnover_.through_down += now.through_down;
  turnover_.through_up += now.through_up;
  if (std::abs(rot.mean_velocity) >= kMovingSpeed) {
    ++moving_rows_;
    if (rot.forward_rotation > 0.0) ++forward_rows_;
    rotation_sum_ += rot.forward_rotation;
    shear_sum_ += rot.shear_rate;
  }
  csv_.add({time, rot.count, rot.mean_velocity, rot.forward_rotation, rot.shear_rate, turnover_.laid_down,
            turnover_.lifted, turnover_.through_down, turnover_.through_up});
}

nlohmann::json HeadOverturnSeries::summary() const {
  const double rows = static_cast<double>(moving_rows_);
  return {{"head_count", head_count_},
          {"bed_layer_gap_m", bed_gap_},
          {"moving_rows", moving_rows_},
          {"forward_rotation_mean", moving_rows_ ? rotation_sum_ / rows : 0.0},
          {"forward_rotation_row_fraction", moving_rows_ ? static_cast<double>(forward_rows_) / rows : 0.0},
          {"shear_rate_mean_per_s", moving_rows_ ? shear_sum_ / rows : 0.0},
          {"laid_down", turnover_.laid_down},
          {"lifted", turnover_.lifted},
          {"caterpillar_index", caterpillar_index(turnover_)},
          {"through_down", turnover_.through_down},
          {"through_up", turnover_.through_up},
          {"through_index", through_index(turnover_)}};
}

void HeadOverturnSeries::save(BinaryWriter& out) const {
  out.str(csv_.text());
  out.vec(zones_.entered);
  out.vec(zones_.last);
  for (std::int64_t v : {turnover_.laid_down, turnover_.lifted, turnover_.through_down, turnover_.through_up,
                         moving_rows_, forward_rows_}) {
    out.u64(static_cast<std::uint64_t>(v));
  }
  for (double v : {rotation_sum_, shear_sum_, bed_gap_}) out.f64(v);
}

void HeadOverturnSeries::restore(BinaryReader& in) {
  csv_.restore(in.str());
  zones_.entered = in.vec<std::uint8_t>();
  zones_.last = in.vec<std::uint8_t>();
  if (zones_.entered.size() != zones_.last.size()) throw std::runtime_error("analyses: inconsistent head zones");
  for (const auto* zones : {&zones_.entered, &zones_.last}) {
    for (std::uint8_t z : *zones) {
      if (z > static_cast<std::uint8_t>(HeadZone::bed)) throw std::runtime_error("analyses: corrupt head zone");
    }
  }
  for (std::int64_t* v : {&turnover_.laid_down, &turnover_.lifted, &turnover_.through_down, &turnover_.through_up,
                          &moving_rows_, &forward_rows_}) {
    *v = static_cast<std::int64_t>(in.u64());
  }
  for (double* v : {&rotation_sum_, &shear_sum_, &bed_gap_}) *v = in.f64();
}

}  // namespace debrisbox
