// The touching contacts of a state, disk by disk: how many each disk has (its coordination number, walls
// included), and on request the particle-particle contacts themselves with the normal force each carries
// (force chains). Measured on demand from the exact geometry, as Simulation::measure_contacts is; the step
// never pays for it.
#pragma once

#include <cstdint>
#include <vector>

#include "sim/simulation.h"

namespace debrisbox {

struct ContactLink {
  std::int32_t i = 0, j = 0;  // the two disks, i < j
  double normal_force = 0.0;  // N per metre of depth: the contact law's max(kn overlap - eta_n vn, 0), no drag
};

struct ContactNetwork {
  std::vector<std::int32_t> touching;  // per disk (every index of the state; 0 for removed disks)
  std::vector<ContactLink> links;      // only when asked for, in the detector's canonical order
};

ContactNetwork measure_contact_network(const Simulation& sim, bool with_links);

}  // namespace debrisbox
