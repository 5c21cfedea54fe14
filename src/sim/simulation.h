// One running simulation: the double-precision state, the contact candidates from the Box2D seam, the
// model terms, and the leapfrog step. Observers read it between steps; nothing here writes files.
//
// The velocity at the step (docs/model.md, "The velocity at the step", has the why and the measurements). The
// leapfrog holds the positions at the step time t and the velocities half a step earlier, v(t - dt/2). The spring
// forces need the positions only; every velocity-dependent term (the dashpots, the Coulomb slip's trial force, the
// water drag) needs v(t). The lagged scheme takes v(t - dt/2) for it, as the paper's code and LAMMPS's granular
// styles do: what those terms shape converges at first order. The semi-implicit scheme (the default) gives each
// touching contact the mean of its relative velocity before and after the step as its own spring-dashpot makes it,
// the other forces on its two disks held at the last step's (model/contact_law.h, semi_implicit_velocity). It
// keeps, per disk, the velocity half a step on at the last step's accelerations (step_vx_), and per contact the
// law's forces of the last step (ContactState::fn, fs); both go into checkpoints. What stays at v(t - dt/2),
// because it is the displacement the positions made: the tangential spring's increment (cut to the part of the
// step since the touch for a contact that began within it), the crossing checks, the rolling resistance's stop
// within the step, and the drag's bound (it may stop, never reverse, what the step changes). Global damping is
// taken at mid-step under both schemes: second order and unconditionally stable already.
#pragma once

#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <vector>

#include "io/states/contact_history.h"
#include "model/particle_state.h"
#include "model/wall_segments.h"
#include "sim/energy_ledger.h"
#include "sim/model_terms.h"
#include "world/contact_detector.h"

namespace debrisbox {


// What the contacts look like now (computed on demand from the exact geometry, not in the step).
struct ContactMeasure {
  std::int64_t touching = 0;        // pairs and wall contacts with overlap > 0
  double max_overlap_ratio = 0.0;   // overlap / smaller radius (wall: / radius)
  std::int32_t max_overlap_particle = -1;
  double elastic_energy = 0.0;      // J per metre: sum of kn d^2/2 + ks s^2/2
};

struct EnergyMeasure {
  double kinetic = 0.0;    // translational + rotational, J/m
  double potential = 0.0;  // -sum m g.x, J/m
  double elastic = 0.0;
  double total() const { return kinetic + potential + elastic; }
};

// What a step saw that cannot wait for the watchdog's next look: a disk's centre crossing a wall element
// (tunnelling), two disks passing through each other, or an overlap deeper than the watched limit (watch_overlaps), which a fast disk can reach and
// leave between two looks. The first one is kept; the run loop checks after every step whether there is one.
struct StepEvent {
  enum class Kind { wall_crossing, deep_overlap, pair_crossing };
  Kind kind = Kind::wall_crossing;
  std::int32_t particle = -1;
  std::int32_t partner = -1;  // the wall element, or the other disk
  bool partner_is_wall = false;
  double time = 0.0;          // s
  double x = 0.0, y = 0.0;    // m, the particle's centre
  double speed = 0.0;         // m/s, the particle's (pair_crossing: the pair's relative speed)
  double ratio = 0.0;         // deep_overlap: overlap / the smaller radius (a wall: / the disk's radius)
};

class Simulation {
 public:
  // `time0` is the simulated time of `state`; `step0` the steps already taken since time0's origin
  // (time = time0 + (steps - step0_origin) dt is kept exact by counting steps, never by summing dt).
  Simulation(ModelTerms terms, std::vector<WallSegment> segments, ParticleState state, double time_origin,
             std::int64_t steps);

  // Restores contact histories (after a checkpoint or a start from another scene).
  void restore_history(const std::vector<PairHistory>& pairs, const std::vector<WallHistory>& walls);
  // Restores the velocities half a step on (a checkpoint's; absent, the scheme starts from the state's
  // velocities, which costs one lagged step). Ignored under the lagged scheme; std::invalid_argument when the
  // lengths do not match the particles.
  void restore_step_velocity(std::vector<double> vx, std::vector<double> vy, std::vector<double> omega);

  // The disks' velocities half a step on at the last step's accelerations, v(t - dt/2) + (v(t - dt/2) -
  // v(t - 3dt/2))/2, which the semi-implicit scheme starts from; under the lagged scheme the state's own
  // v(t - dt/2).
  const std::vector<double>& step_vx() const { return semi_implicit() ? step_vx_ : state_.vx; }
  const std::vector<double>& step_vy() const { return semi_implicit() ? step_vy_ : state_.vy; }
  const std::vector<double>& step_omega() const { return semi_implicit() ? step_omega_ : state_.omega; }
  bool semi_implicit() const { return terms_.scheme == VelocityScheme::semi_implicit; }
  std::vector<PairHistory> pair_history() const;
  std::vector<WallHistory> wall_history() const;

  void step();

  // Every step, an overlap above `max_ratio` of the smaller radius becomes a StepEvent (off by default).
  void watch_overlaps(double max_ratio) { watched_ratio_ = max_ratio; }
  const std::optional<StepEvent>& event() const { return event_; }

  double time() const { return time_origin_ + static_cast<double>(steps_) * terms_.dt; }
  double time_origin() const { return time_origin_; }
  std::int64_t steps() const { return steps_; }
  const ParticleState& state() const { return state_; }
  const ModelTerms& terms() const { return terms_; }
  const std::vector<WallSegment>& segments() const { return segments_; }
  const ContactDetector& detector() const { return detector_; }

  // Removes particles whose centre is outside [lo, hi]; returns how many were removed now.
  std::int64_t remove_outside(Vec2d lo, Vec2d hi);
  std::int64_t removed() const { return removed_; }
  // Particles removed before this Simulation took over the state (a checkpoint's count).
  void restore_removed(std::int64_t removed) { removed_ = removed; }
  std::int64_t alive_count() const;

  ContactMeasure measure_contacts() const;
  // Kinetic and gravitational energy; `elastic` is left 0 (it comes with measure_contacts()).
  EnergyMeasure measure_energy() const;

  // Where the energy went since the ledger began (sim/energy_ledger.h). begin_ledger() starts it from the
  // state now (a run's start, contact histories restored); restore_ledger() continues a checkpoint's.
  EnergyLedger ledger() const;  // O(N): gravity's work is computed from the state (simulation.cpp)
  void begin_ledger();
  void restore_ledger(const EnergyLedger& ledger) { ledger_ = ledger; }

  // Force on each wall segment from the last step (only for segments that record; zero otherwise).
  const std::vector<double>& segment_force_x() const { return seg_fx_; }
  const std::vector<double>& segment_force_y() const { return seg_fy_; }
  // Moment of those forces about the base of each segment's wall (its polyline's first point), N·m/m,
  // counter-clockwise positive, taken at the contact points.
  const std::vector<double>& segment_moment() const { return seg_moment_; }

 private:
  using ForceLoop = void (Simulation::*)();
  void choose_force_loops();
  template <bool kSemiImplicit, bool kWater, bool kRolling, bool kPairs>
  void pair_forces();
  template <bool kSemiImplicit, bool kWater, bool kRecord, bool kRolling, bool kPairs>
  void wall_forces();
  void clear_segment_loads();  // the recording walls' forces and moments, before a step books them
  // Adds a wall slot's force (fx, fy) at the contact point (cx, cy) to recording element k's force and moment.
  void record_segment_load(std::size_t k, double fx, double fy, double cx, double cy);
  template <bool kSemiImplicit, bool kDamping>
  void integrate();
  template <bool kPairs>
  void init_pair(PairSlot& p) const;
  template <bool kPairs>
  void init_wall(WallSlot& w) const;
  // init_pair / init_wall with kPairs = terms_.has_pairs(), which the detector calls for each new slot (made in
  // the constructor's initialiser list: they read only terms_, already constructed).
  ContactDetector::PairInit pair_initialiser();
  ContactDetector::WallInit wall_initialiser();
  template <bool kPairs>
  ContactMeasure tally_contacts() const;
  double gravity_work() const;
  void note_event(StepEvent::Kind kind, std::int32_t i, std::int32_t partner, bool wall, double overlap);

  ModelTerms terms_;
  std::vector<WallSegment> segments_;
  bool any_record_ = false;  // some segment records forces
  ForceLoop pair_loop_ = nullptr, wall_loop_ = nullptr;  // the instantiations of the run's terms
  // The semi-implicit scheme's first step, with no step before it to predict from (neither velocities half a step
  // on nor the contacts' last forces), takes the lagged scheme's velocities and records the forces; so does a
  // state handed over without them. restore_step_velocity ends it.
  ForceLoop start_pair_loop_ = nullptr, start_wall_loop_ = nullptr;
  bool starting_ = true;
  ParticleState state_;
  ContactDetector detector_;
  double time_origin_;
  std::int64_t steps_;
  std::int64_t removed_ = 0;
  double reach_ = 0.0;  // water gap
  double watched_ratio_ = std::numeric_limits<double>::infinity();
  std::optional<StepEvent> event_;
  EnergyLedger ledger_;
  double drag_power_ = 0.0;  // W/m, the drag's power in the force loop under way
  std::vector<double> fx_, fy_, torque_;
  std::vector<double> step_vx_, step_vy_, step_omega_;  // the velocities half a step on (semi-implicit; else empty)
  std::vector<double> seg_fx_, seg_fy_, seg_moment_;
  std::vector<double> seg_base_x_, seg_base_y_;  // base point of each segment's wall
};

// The sums over the mobile disks of `s` that gravity's work is computed from.
GravityBook gravity_book(const ParticleState& s);

// The simulation of a scene (its model terms and wall elements) from `state`, at `steps` steps after
// `time_origin`: the one place a Simulation is made from a scene.
std::unique_ptr<Simulation> make_simulation(const Scene& scene, ParticleState state, double time_origin = 0.0,
                                            std::int64_t steps = 0);

}  // namespace debrisbox
