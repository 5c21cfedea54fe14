// The authoritative state of every disk, in double precision, structure-of-arrays.
// Velocities are leapfrog half-step values v(t - dt/2) between steps (Cundall's central differences).
// A particle's id is its index and never changes; removed particles stay in the arrays with alive = 0.
#pragma once

#include <cstdint>
#include <vector>

namespace debrisbox {

struct ParticleState {
  std::vector<double> x, y;        // m
  std::vector<double> vx, vy;      // m/s
  std::vector<double> angle;       // rad
  std::vector<double> omega;       // rad/s
  std::vector<double> radius;      // m
  std::vector<double> mass;        // kg (per metre of depth)
  std::vector<double> inv_mass;    // 1/kg, 0 for fixed disks
  std::vector<double> inv_inertia; // 1/(kg m^2), 0 for fixed disks
  std::vector<std::uint8_t> fixed; // 1: immobile disk
  std::vector<std::uint8_t> alive; // 0: removed (left the domain)
  // Its material's row in the material table of the scene being run (scene.h: MaterialRow; 0: none). Like the
  // radius it never changes, but it is not in checkpoints: a chain's particles carry the materials its root
  // gave them, which ScenePlan translates into each scene's rows (app/chain/scene_plan.h).
  std::vector<std::uint8_t> material;

  std::size_t size() const { return x.size(); }

  void resize(std::size_t n) {
    for (auto* v : {&x, &y, &vx, &vy, &angle, &omega, &radius, &mass, &inv_mass, &inv_inertia}) {
      v->resize(n, 0.0);
    }
    fixed.resize(n, 0);
    alive.resize(n, 1);
    material.resize(n, 0);
  }

  // Sets mass and inverse mass/inertia of disk i from its radius (unit thickness, I = m r^2 / 2).
  void set_mass_properties(std::size_t i, double density) {
    constexpr double kPi = 3.14159265358979323846;
    const double r = radius[i];
    mass[i] = density * kPi * r * r;
    inv_mass[i] = fixed[i] ? 0.0 : 1.0 / mass[i];
    inv_inertia[i] = fixed[i] ? 0.0 : 2.0 / (mass[i] * r * r);
  }

  bool mobile(std::size_t i) const { return alive[i] && !fixed[i]; }

  // Translational + rotational kinetic energy of disk i, J/m (I = m r^2 / 2).
  double kinetic_energy(std::size_t i) const {
    const double inertia = 0.5 * mass[i] * radius[i] * radius[i];
    return 0.5 * mass[i] * (vx[i] * vx[i] + vy[i] * vy[i]) + 0.5 * inertia * omega[i] * omega[i];
  }
};

}  // namespace debrisbox
