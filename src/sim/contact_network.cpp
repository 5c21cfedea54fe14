#include "sim/contact_network.h"

#include <algorithm>
#include <cmath>

namespace debrisbox {

namespace {

// The normal force of a touching pair as the law gives it for this state (model/contact_law.h): the spring
// and the normal dashpot at the relative normal velocity at the step as the scheme takes it (semi-implicit: the
// contact's own, from the velocity half a step on and its last force), clipped at zero (no tension).
double pair_normal_force(const Simulation& sim, const PairSlot& c, double overlap, double nx, double ny) {
  const ParticleState& s = sim.state();
  const auto i = static_cast<std::size_t>(c.i), j = static_cast<std::size_t>(c.j);
  const std::vector<double>&vx = sim.step_vx(), &vy = sim.step_vy();
  double vn = (vx[j] - vx[i]) * nx + (vy[j] - vy[i]) * ny;
  const double kn = sim.terms().pair_law(s.material[i], s.material[j]).law.kn;
  if (sim.semi_implicit()) {
    vn = semi_implicit_velocity(vn, c.contact.fn, kn * overlap, c.contact.eta_n, s.inv_mass[i] + s.inv_mass[j],
                                0.5 * sim.terms().dt);
  }
  return std::max(kn * overlap - c.contact.eta_n * vn, 0.0);
}

void add_pair_contacts(const Simulation& sim, bool with_links, ContactNetwork& net) {
  const ParticleState& s = sim.state();
  for (const PairSlot& c : sim.detector().pairs()) {
    const auto i = static_cast<std::size_t>(c.i), j = static_cast<std::size_t>(c.j);
    const double dx = s.x[j] - s.x[i], dy = s.y[j] - s.y[i];
    const double d = std::hypot(dx, dy);
    const double overlap = s.radius[i] + s.radius[j] - d;
    if (!(overlap > 0.0)) continue;
    ++net.touching[i];
    ++net.touching[j];
    if (!with_links) continue;
    const double nx = d > 0.0 ? dx / d : 1.0, ny = d > 0.0 ? dy / d : 0.0;
    net.links.push_back({c.i, c.j, pair_normal_force(sim, c, overlap, nx, ny)});
  }
}

// A wall contact touches as Simulation::measure_contacts counts it: the element owns the closest point and
// the disk reaches it (or its centre is behind a solid face).
void add_wall_contacts(const Simulation& sim, ContactNetwork& net) {
  const ParticleState& s = sim.state();
  const std::vector<WallSegment>& segs = sim.segments();
  for (const WallSlot& c : sim.detector().wall_pairs()) {
    const auto i = static_cast<std::size_t>(c.i);
    double overlap = 0.0;
    if (owned_overlap(segs[static_cast<std::size_t>(c.seg)], segs, s.x[i], s.y[i], s.radius[i], overlap) &&
        overlap > 0.0) {
      ++net.touching[i];
    }
  }
}

}  // namespace

ContactNetwork measure_contact_network(const Simulation& sim, bool with_links) {
  ContactNetwork net;
  net.touching.assign(sim.state().size(), 0);
  add_pair_contacts(sim, with_links, net);
  add_wall_contacts(sim, net);
  return net;
}

}  // namespace debrisbox
