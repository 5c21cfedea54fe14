// The Box2D seam: the only module that includes Box2D.
//
// Why the state is double and Box2D only finds pairs
// ---------------------------------------------------
// Box2D 2.4 keeps positions in float. At 300 m from the origin one float step is ~3e-5 m, against a static
// overlap m g / Kn of ~1e-3 m and a per-step displacement v dt of ~1e-4 m; at 10 km it is ~1e-3 m, as large
// as the overlaps themselves. So debrisbox keeps the authoritative state (position, velocity, angle, spin,
// shear history) in double in its own arrays (ParticleState), and asks Box2D only *which* pairs may touch.
//
// We use Box2D's b2BroadPhase (a dynamic AABB tree with fat boxes) directly rather than b2World: a b2World
// with every contact disabled in PreSolve spends most of its step on islands, timers and solver set-up that
// DEM never uses (docs/performance.md measured it at ~2 M particle-steps/s). Each disk's proxy box is its tight box
// (radius plus the water gap), rounded outwards to float, and fattened by Box2D (b2_aabbExtension). A proxy
// is moved only when the tight box leaves its fat box, so a pair of disks that can touch always has
// overlapping proxies, and the list of candidate pairs changes only on steps when some proxy moved.
//
// The rest of the program sees two sorted vectors of candidate slots (particle-particle with i < j, and
// particle-segment), each slot carrying its contact's history. The law decides from the exact double
// distance whether a candidate touches; non-touching candidates carry zero history. Sorting by ids makes
// the force accumulation order canonical: it depends on which pairs touch, never on the tree's history,
// so a run resumed from a checkpoint (with a freshly built tree) reproduces the uninterrupted run bit for bit.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "model/contact_law.h"
#include "model/particle_state.h"
#include "model/wall_segments.h"

namespace debrisbox {

// A candidate particle-particle contact, i < j, with its coefficients and history (model/contact_law.h).
struct PairSlot {
  std::int32_t i = 0, j = 0;
  ContactState contact;
};

// A candidate particle-wall-segment contact, with its coefficients and history.
struct WallSlot {
  std::int32_t i = 0, seg = 0;
  ContactState contact;
};

// The canonical order of the slot lists (by particle, then partner): what makes force accumulation, and so
// resumed runs, reproducible. Anything searching the lists uses these.
inline bool pair_less(const PairSlot& a, const PairSlot& b) { return a.i != b.i ? a.i < b.i : a.j < b.j; }
inline bool wall_less(const WallSlot& a, const WallSlot& b) { return a.i != b.i ? a.i < b.i : a.seg < b.seg; }

class ContactDetector {
 public:
  // Called once for every new slot before it joins the list, to set its per-contact coefficients.
  using PairInit = std::function<void(PairSlot&)>;
  using WallInit = std::function<void(WallSlot&)>;

  // `reach` is the extra distance beyond touching at which pairs are still needed (the water gap).
  ContactDetector(const std::vector<WallSegment>& segments, double reach, PairInit pair_init,
                  WallInit wall_init);
  ~ContactDetector();
  ContactDetector(const ContactDetector&) = delete;
  ContactDetector& operator=(const ContactDetector&) = delete;

  // Creates proxies for every alive particle and every wall segment (call once, after the state is set).
  void insert_particles(const ParticleState& state);
  // Removes a particle (it left the domain) and every slot that names it.
  void remove_particle(std::int32_t i);
  // Moves the proxies of disks that left their fat boxes and updates the candidate lists.
  void update(const ParticleState& state, double dt);

  std::vector<PairSlot>& pairs() { return pairs_; }
  std::vector<WallSlot>& wall_pairs() { return wall_pairs_; }
  const std::vector<PairSlot>& pairs() const { return pairs_; }
  const std::vector<WallSlot>& wall_pairs() const { return wall_pairs_; }

  // Statistics for benchmarks: proxies moved since construction.
  std::int64_t proxy_moves() const { return proxy_moves_; }

 private:
  struct BroadPhase;  // wraps b2BroadPhase, keeps Box2D out of this header
  friend struct BroadPhase;

  void add_pair(std::uintptr_t a, std::uintptr_t b);
  void merge_changes();
  void tight_box(const ParticleState& s, std::size_t i, float box[4]) const;
  void add_swept_segments(const ParticleState& state, std::size_t i, double dt);
  // update's first half: every mobile disk that left its fat box gets a new one (moved_list_).
  template <bool kScaled>
  void move_proxies(const ParticleState& state, double dt);

  // The box of [x0, x1] x [y0, y1] (m) in the broad phase's units, rounded outwards to float.
  void set_box(double x0, double y0, double x1, double y1, float box[4]) const;

  std::unique_ptr<BroadPhase> bp_;
  double reach_;
  // Broad-phase units per metre: a power of two (exact in float and double) that makes the smallest disk at
  // least kMinBroadPhaseRadius across in Box2D's units. Box2D pads every moving box by a fixed 0.1 unit
  // (b2_aabbExtension), a length tuned for metre-sized bodies: around centimetre disks it would take in
  // hundreds of neighbours as candidates and slow the force loops tenfold. 1 for disks of 0.1 m and more,
  // so that the paper's scenes keep their candidates exactly. Candidates only: forces never see it.
  double scale_ = 1.0;
  std::vector<WallSegment> pending_segments_;  // until insert_particles knows the scale
  PairInit pair_init_;
  WallInit wall_init_;
  std::vector<std::int32_t> proxy_;        // proxy id per particle (-1: none)
  std::vector<std::int32_t> segment_proxy_;  // proxy id per wall segment
  std::vector<std::uint8_t> moved_;        // proxy moved during this update
  std::vector<std::int32_t> moved_list_;
  std::vector<PairSlot> pairs_, new_pairs_;
  std::vector<WallSlot> wall_pairs_, new_wall_pairs_;
  const ParticleState* state_ = nullptr;   // valid during update()
  std::int64_t proxy_moves_ = 0;
};

}  // namespace debrisbox
