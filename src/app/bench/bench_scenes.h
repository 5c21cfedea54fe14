// The scenes `debrisbox bench` times, built as JSON text and loaded like any scene file, so that the bench and
// `bench --vs-lammps` (which exports them to LAMMPS) time the same physics: the Table 1 law and log-normal disks
// (median radius 0.3 m, sigma 0.25, clipped to 0.15..0.6 m) throughout, Δt = 2.5·10⁻⁴ s.
#pragma once

#include <string>

#include "model/particle_state.h"
#include "scene/scene.h"

namespace debrisbox {

constexpr double kBenchDt = 2.5e-4;  // s

// A box of `n` generated disks in [0, width] x [0, height] between a left wall, a floor `floor_length` long
// (the collapse's run-out) and a gate at x = width, with the paper's water drag when `water`.
struct BoxScene {
  int n = 0;
  double width = 0.0, height = 0.0;  // m
  double floor_length = 0.0;         // m
  bool water = false;
};
std::string box_scene_json(const BoxScene& box);

// A box of disks generated loose over a floor 12 box widths long and settled under gravity (not timed): the
// "pile". Releasing its gate under gravity tilted by 30 degrees gives the "collapse", a dense flow down a slope.
struct BenchSetup {
  Scene scene;
  ParticleState settled;  // at rest: velocities and spins zeroed
  double width = 0.0;     // m, the box (the gate's x)
  double height = 0.0;    // m, the loose block's height (the walls' top)
};
BenchSetup settle_box(int n);

// The settled pile's box for timing, as three straight walls (left, floor, gate) that run past the scene's domain
// (the box and 1 m around it), run until `end`: walls LAMMPS holds exactly, as planes (src/interop). Their law
// is the disks' dashpots (not the bench's restitution of 0.05): one law for every contact in both programs.
std::string pile_box_json(const BenchSetup& pile, double end);

// `n` disks released on a 30 degree slope (gravity tilted, the slope along +x) over a bed of fixed disks of
// radius 0.25 m, long enough that the front stays on it for `seconds` of flow after the release: no wall
// polylines at all, so that LAMMPS runs the scene exactly. Generated loose in a block 10 m deep.
std::string bed_flow_json(int n, double seconds, double end);

}  // namespace debrisbox
