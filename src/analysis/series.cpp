#include "analysis/series.h"

#include <cmath>
#include <cstdio>
#include <limits>

namespace debrisbox {

SeriesRow measure_series_row(const Simulation& sim, Vec2d dir) {
  SeriesRow row;
  const ParticleState& s = sim.state();
  row.time = sim.time();
  double speed_sum = 0.0;
  double front = -std::numeric_limits<double>::infinity();
  std::int64_t mobile = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (!s.alive[i]) continue;
    ++row.alive;
    if (s.fixed[i]) continue;
    ++mobile;
    const double v2 = s.vx[i] * s.vx[i] + s.vy[i] * s.vy[i];
    const double inertia = 0.5 * s.mass[i] * s.radius[i] * s.radius[i];
    row.kinetic_energy += 0.5 * s.mass[i] * v2 + 0.5 * inertia * s.omega[i] * s.omega[i];
    const double speed = std::sqrt(v2);
    speed_sum += speed;
    row.max_speed = std::max(row.max_speed, speed);
    front = std::max(front, s.x[i] * dir.x + s.y[i] * dir.y);
  }
  row.mean_speed = mobile ? speed_sum / static_cast<double>(mobile) : 0.0;
  row.front = mobile ? front : 0.0;
  const ContactMeasure c = sim.measure_contacts();
  row.contacts = c.touching;
  row.max_overlap_ratio = c.max_overlap_ratio;
  return row;
}

std::string Series::header() {
  return "time_s,kinetic_energy_J_per_m,mean_speed_m_per_s,max_speed_m_per_s,front_m,contacts,"
         "max_overlap_ratio,alive";
}

void Series::add(const SeriesRow& r) {
  char buf[256];
  std::snprintf(buf, sizeof buf, "%.6f,%.9g,%.9g,%.9g,%.9g,%lld,%.6g,%lld", r.time, r.kinetic_energy,
                r.mean_speed, r.max_speed, r.front, static_cast<long long>(r.contacts), r.max_overlap_ratio,
                static_cast<long long>(r.alive));
  lines_.emplace_back(buf);
  last_ = r;
}

std::string Series::csv(const std::string& provenance) const {
  std::string out = "# " + provenance + "\n" + header() + "\n";
  for (const std::string& l : lines_) out += l + "\n";
  return out;
}

}  // namespace debrisbox
