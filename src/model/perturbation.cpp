#include "model/perturbation.h"

#include <cmath>
#include <random>

namespace debrisbox {

namespace {

// Unit vectors, uniformly distributed in angle (a uniform point of the unit disk, scaled to length 1).
class DirectionSource {
 public:
  explicit DirectionSource(std::uint64_t seed) : engine_(seed) {}

  Vec2d next() {
    while (true) {
      const double u = 2.0 * uniform() - 1.0, v = 2.0 * uniform() - 1.0;
      const double s = u * u + v * v;
      if (s > 0.0 && s <= 1.0) {
        const double length = std::sqrt(s);
        return Vec2d{u / length, v / length};
      }
    }
  }

 private:
  double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }  // [0, 1), 53 bits

  std::mt19937_64 engine_;
};

}  // namespace

void perturb_particles(const Perturbation& p, ParticleState& state) {
  DirectionSource directions(p.seed);
  for (std::size_t i = 0; i < state.size(); ++i) {
    if (!state.mobile(i)) continue;
    const Vec2d d = directions.next();
    state.x[i] += p.displacement * d.x;
    state.y[i] += p.displacement * d.y;
  }
}

Vec2d perturbation_direction(std::uint64_t seed, std::size_t k) {
  DirectionSource directions(seed);
  Vec2d d = directions.next();
  for (std::size_t i = 0; i < k; ++i) d = directions.next();
  return d;
}

}  // namespace debrisbox
