#include "observers/lessons/lesson_geometry.h"

#include <algorithm>

namespace debrisbox {

const Wall* find_wall(const Scene& scene, const std::string& name) {
  for (const Wall& w : scene.walls) {
    if (w.name == name) return &w;
  }
  return nullptr;
}

std::vector<double> column_tops(const ParticleState& s, double x_min, double bin_width, int bins, double base) {
  std::vector<double> top(static_cast<std::size_t>(bins), -1.0);
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (!s.alive[i] || s.fixed[i] || s.y[i] < base) continue;
    const int b = std::clamp(static_cast<int>((s.x[i] - x_min) / bin_width), 0, bins - 1);
    top[static_cast<std::size_t>(b)] = std::max(top[static_cast<std::size_t>(b)], s.y[i] + s.radius[i] - base);
  }
  return top;
}

double mean_top(const std::vector<double>& tops) {
  double sum = 0.0;
  int n = 0;
  for (double t : tops) {
    if (t > 0.0) sum += t, ++n;
  }
  return n ? sum / n : 0.0;
}

}  // namespace debrisbox
