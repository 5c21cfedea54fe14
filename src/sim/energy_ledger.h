// The energy ledger of a run: where the energy went, term by term, so that what it does not explain (the
// residual) measures the integration error of this very run, without a reference run (docs/verification.md).
//
// Balance, in J per metre of depth, from the start of the run (a fresh run; a resumed one carries its ledger
// in the checkpoint):
//   residual = (kinetic + elastic)(t) − start − gravity_work + dissipated() + removed
// where `start` is the kinetic and elastic energy at the start, gravity_work the work gravity did on every
// disk while it was in the domain, and `removed` the kinetic energy the removed disks carried out.
//
// How each term is counted (simulation.cpp):
// - gravity and global damping: exactly as the leapfrog applies them, with the mid-step velocity
//   (v(t-dt/2) + v(t+dt/2)) / 2, so that they close with the kinetic energy to rounding. Gravity's work costs
//   the step nothing: summed over the steps, m g . v_mid dt is m g . (x - x0) - dt/2 m g . (v - v0), so it
//   is computed when asked from the mass-weighted sums of position and velocity (GravityBook) now, at the
//   start, and of the disks removed when they were removed;
// - the normal contact terms and the drag with the velocity their force was computed from: normal_damping is the
//   normal dashpot's η vn² plus the spring energy the no-tension clip drops; drag the water drag's −f v;
// - the tangential terms, under the lagged scheme likewise: tangential_damping the tangential dashpot's η vs²
//   while sticking; friction the energy a Coulomb slip takes from the contact (−fs vs dt less the change of the
//   tangential spring's energy), and the tangential spring's energy the clip drops. The spring a separating
//   contact still holds is not booked (at most (μ fn)²/(2 ks) of its last step: O(Δt²), in the residual);
// - the tangential terms, under the semi-implicit scheme, as the kicks applied them: over each step's interval,
//   the mean of the law's tangential force at its two ends times the displacement over it, less what the spring
//   gained (simulation.cpp, Dissipation::tangential_interval), to friction where the contact slipped at either
//   end, to tangential_damping otherwise; a contact's end books the spring it drops.
// Under the lagged scheme the contact terms carry an O(Δt) bookkeeping error of their own, like the dashpot and
// the slip themselves (the leapfrog is first order for velocity-dependent forces, second for springs and
// gravity): the residual shrinks as Δt for a dissipative flow and as Δt² for elastic contacts. Under the
// semi-implicit scheme it shrinks as Δt² for both (tests/unit/sim). Where contacts stick and slip by turns from
// one step to the next, as in a dense pile, a tangential force booked at the velocity it was computed from would
// be first order off: the estimate misses the change of the other forces within the step at every turn.
#pragma once

#include <nlohmann/json.hpp>

#include "io/binary_stream.h"

namespace debrisbox {

// Sums over mobile disks of m x, m y, m vx, m vy.
struct GravityBook {
  double mx = 0.0, my = 0.0, mvx = 0.0, mvy = 0.0;
};

struct EnergyLedger {
  double start = 0.0;               // kinetic + elastic at the start of the run
  double gravity_work = 0.0;        // filled in by Simulation::ledger() from the books below
  double normal_damping = 0.0;
  double tangential_damping = 0.0;
  double friction = 0.0;
  double drag = 0.0;
  double global_damping = 0.0;
  double rolling_resistance = 0.0;  // the optional rolling-resistance torque's -M w_rel (0 when the term is off)
  double removed = 0.0;             // kinetic energy carried out by removed disks
  GravityBook book_at_start;        // the mobile disks at the start
  GravityBook book_removed;         // each removed disk when it was removed

  double dissipated() const { return normal_damping + tangential_damping + friction + drag + global_damping + rolling_resistance; }
  // What the run was given: the start's energy and gravity's work when positive.
  double work_done() const { return start + (gravity_work > 0.0 ? gravity_work : 0.0); }
  // What the ledger does not explain, given the kinetic and elastic energy now.
  double residual(double kinetic, double elastic) const {
    return kinetic + elastic - start - gravity_work + dissipated() + removed;
  }
  // The residual as a fraction of work_done() (0 when nothing was done).
  double residual_fraction(double kinetic, double elastic) const;

  void save(BinaryWriter& out) const;
  void restore(BinaryReader& in);
};

// summary.json's `energy` block: every term, the energies now, the residual and its fraction of the work done.
nlohmann::json energy_json(const EnergyLedger& ledger, double kinetic, double elastic);

}  // namespace debrisbox
