#include "model/scene_domain.h"

#include <algorithm>
#include <limits>

namespace debrisbox {

Domain scene_domain(const Scene& scene, const ParticleState& root) {
  if (scene.domain) return *scene.domain;
  double lx = std::numeric_limits<double>::infinity(), ly = lx, hx = -lx, hy = -lx;
  const auto take = [&](double x, double y, double r) {
    lx = std::min(lx, x - r);
    ly = std::min(ly, y - r);
    hx = std::max(hx, x + r);
    hy = std::max(hy, y + r);
  };
  for (const Wall& w : scene.walls) {
    for (const Vec2d& p : w.points) take(p.x, p.y, 0.0);
  }
  for (std::size_t i = 0; i < root.size(); ++i) take(root.x[i], root.y[i], root.radius[i]);
  const double margin = std::max(10.0, 0.5 * std::max(hx - lx, hy - ly));
  return Domain{{lx - margin, ly - margin}, {hx + margin, hy + margin}};
}

}  // namespace debrisbox
