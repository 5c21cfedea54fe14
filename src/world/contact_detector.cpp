#include "world/contact_detector.h"

#include <box2d/b2_broad_phase.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace debrisbox {

namespace {

// Proxy user data encodes what the proxy is: particle i -> i + 1, segment k -> kSegmentTag | (k + 1).
// (Zero is avoided: Box2D returns nullptr for an invalid proxy.)
// A micron added to every disk's box: covers the rounding of x +- r in double, so a box always
// contains the exact disk and a touching pair can never be missed.
constexpr double kSlack = 1e-6;

constexpr std::uintptr_t kSegmentTag = std::uintptr_t{1} << 62;

void* particle_tag(std::size_t i) { return reinterpret_cast<void*>(static_cast<std::uintptr_t>(i + 1)); }
void* segment_tag(std::size_t k) { return reinterpret_cast<void*>(kSegmentTag | (k + 1)); }

// Rounds a double box outwards to float so that the float box always contains the double one.
float floor_float(double v) {
  float f = static_cast<float>(v);
  if (static_cast<double>(f) > v) f = std::nextafter(f, -std::numeric_limits<float>::infinity());
  return f;
}
float ceil_float(double v) {
  float f = static_cast<float>(v);
  if (static_cast<double>(f) < v) f = std::nextafter(f, std::numeric_limits<float>::infinity());
  return f;
}


}  // namespace

struct ContactDetector::BroadPhase {
  b2BroadPhase tree;
  ContactDetector* owner = nullptr;
  // Called by b2BroadPhase::UpdatePairs for every overlapping pair of a moved proxy.
  void AddPair(void* a, void* b) {
    owner->add_pair(reinterpret_cast<std::uintptr_t>(a), reinterpret_cast<std::uintptr_t>(b));
  }
};

ContactDetector::ContactDetector(const std::vector<WallSegment>& segments, double reach,
                                 PairInit pair_init, WallInit wall_init)
    : bp_(std::make_unique<BroadPhase>()),
      reach_(reach),
      pair_init_(std::move(pair_init)),
      wall_init_(std::move(wall_init)) {
  bp_->owner = this;
  pending_segments_ = segments;
}

void ContactDetector::set_box(double x0, double y0, double x1, double y1, float box[4]) const {
  box[0] = floor_float(x0 * scale_);
  box[1] = floor_float(y0 * scale_);
  box[2] = ceil_float(x1 * scale_);
  box[3] = ceil_float(y1 * scale_);
}

namespace {

constexpr double kMinBroadPhaseRadius = 0.1;  // Box2D units: its box padding, b2_aabbExtension

b2AABB aabb(const float b[4]) {
  b2AABB box;
  box.lowerBound.Set(b[0], b[1]);
  box.upperBound.Set(b[2], b[3]);
  return box;
}

// See ContactDetector::scale_.
double broad_phase_scale(const ParticleState& state) {
  double r_min = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < state.size(); ++i) {
    if (state.alive[i]) r_min = std::min(r_min, state.radius[i]);
  }
  double scale = 1.0;
  while (scale * r_min < kMinBroadPhaseRadius && scale < 0x1p20) scale *= 2.0;
  return scale;
}

}  // namespace

ContactDetector::~ContactDetector() = default;

void ContactDetector::tight_box(const ParticleState& s, std::size_t i, float box[4]) const {
  const double r = s.radius[i] + reach_ + kSlack;
  set_box(s.x[i] - r, s.y[i] - r, s.x[i] + r, s.y[i] + r, box);
}

void ContactDetector::insert_particles(const ParticleState& state) {
  state_ = &state;
  scale_ = broad_phase_scale(state);
  for (std::size_t k = 0; k < pending_segments_.size(); ++k) {
    const WallSegment& s = pending_segments_[k];
    float b[4];
    set_box(std::min(s.ax, s.bx()), std::min(s.ay, s.by()), std::max(s.ax, s.bx()), std::max(s.ay, s.by()), b);
    segment_proxy_.push_back(bp_->tree.CreateProxy(aabb(b), segment_tag(k)));
  }
  pending_segments_.clear();
  proxy_.assign(state.size(), -1);
  moved_.assign(state.size(), 0);
  for (std::size_t i = 0; i < state.size(); ++i) {
    if (!state.alive[i]) continue;
    float b[4];
    tight_box(state, i, b);
    proxy_[i] = bp_->tree.CreateProxy(aabb(b), particle_tag(i));
  }
  // New proxies are buffered as moved: this first pass finds every initial candidate.
  bp_->tree.UpdatePairs(bp_.get());
  merge_changes();
  state_ = nullptr;
}

void ContactDetector::remove_particle(std::int32_t i) {
  const auto ui = static_cast<std::size_t>(i);
  if (proxy_[ui] < 0) return;
  bp_->tree.DestroyProxy(proxy_[ui]);
  proxy_[ui] = -1;
  std::erase_if(pairs_, [i](const PairSlot& p) { return p.i == i || p.j == i; });
  std::erase_if(wall_pairs_, [i](const WallSlot& w) { return w.i == i; });
}

void ContactDetector::add_pair(std::uintptr_t a, std::uintptr_t b) {
  const bool a_seg = (a & kSegmentTag) != 0, b_seg = (b & kSegmentTag) != 0;
  if (a_seg && b_seg) return;
  if (a_seg || b_seg) {
    WallSlot w;
    w.i = static_cast<std::int32_t>((a_seg ? b : a) - 1);
    w.seg = static_cast<std::int32_t>(((a_seg ? a : b) & ~kSegmentTag) - 1);
    if (state_->fixed[static_cast<std::size_t>(w.i)]) return;
    if (std::binary_search(wall_pairs_.begin(), wall_pairs_.end(), w, wall_less)) return;
    new_wall_pairs_.push_back(w);
    return;
  }
  PairSlot p;
  p.i = static_cast<std::int32_t>(std::min(a, b) - 1);
  p.j = static_cast<std::int32_t>(std::max(a, b) - 1);
  if (state_->fixed[static_cast<std::size_t>(p.i)] && state_->fixed[static_cast<std::size_t>(p.j)]) return;
  if (std::binary_search(pairs_.begin(), pairs_.end(), p, pair_less)) return;
  new_pairs_.push_back(p);
}

// kScaled: the broad phase's units are not metres (scale_ != 1); without, the loop multiplies by nothing.
template <bool kScaled>
void ContactDetector::move_proxies(const ParticleState& state, double dt) {
  const std::size_t n = state.size();
  // How far ahead Box2D stretches a moving proxy's fat box (it multiplies by b2_aabbMultiplier):
  // a few dozen steps of travel, so fast disks are re-inserted less often.
  const double lookahead = 8.0 * dt;
  const double s = kScaled ? scale_ : 1.0;
  for (std::size_t i = 0; i < n; ++i) {
    if (!state.alive[i] || state.fixed[i]) continue;
    // Containment is tested in double against the float fat box (exactly representable in double), so
    // no rounding is needed on this per-step path; only a proxy that moves gets an outward-rounded box.
    // (In broad-phase units: the scale is a power of two, so scaling is exact.)
    const b2AABB& fat = bp_->tree.GetFatAABB(proxy_[i]);
    const double r = state.radius[i] + reach_ + kSlack;
    const auto units = [s](double v) { return kScaled ? v * s : v; };
    if (fat.lowerBound.x <= units(state.x[i] - r) && fat.lowerBound.y <= units(state.y[i] - r) &&
        units(state.x[i] + r) <= fat.upperBound.x && units(state.y[i] + r) <= fat.upperBound.y) {
      continue;
    }
    float b[4];
    tight_box(state, i, b);
    const b2Vec2 displacement(static_cast<float>(units(state.vx[i] * lookahead)),
                              static_cast<float>(units(state.vy[i] * lookahead)));
    bp_->tree.MoveProxy(proxy_[i], aabb(b), displacement);
    moved_[i] = 1;
    moved_list_.push_back(static_cast<std::int32_t>(i));
  }
}

void ContactDetector::update(const ParticleState& state, double dt) {
  state_ = &state;
  moved_list_.clear();
  scale_ == 1.0 ? move_proxies<false>(state, dt) : move_proxies<true>(state, dt);
  if (moved_list_.empty()) {
    state_ = nullptr;
    return;
  }
  proxy_moves_ += static_cast<std::int64_t>(moved_list_.size());
  bp_->tree.UpdatePairs(bp_.get());

  // Candidates whose fat boxes separated: only possible when one of the two proxies moved. They are not
  // touching (fat boxes contain the tight ones), so their history is already zero.
  const auto gone_pair = [&](const PairSlot& p) {
    const auto i = static_cast<std::size_t>(p.i), j = static_cast<std::size_t>(p.j);
    return (moved_[i] || moved_[j]) && !bp_->tree.TestOverlap(proxy_[i], proxy_[j]);
  };
  std::erase_if(pairs_, gone_pair);
  const auto gone_wall = [&](const WallSlot& w) {
    const auto i = static_cast<std::size_t>(w.i);
    return moved_[i] && !bp_->tree.TestOverlap(proxy_[i], segment_proxy_[static_cast<std::size_t>(w.seg)]);
  };
  std::erase_if(wall_pairs_, gone_wall);
  for (std::int32_t i : moved_list_) {
    const auto ui = static_cast<std::size_t>(i);
    const double step2 = (state.vx[ui] * state.vx[ui] + state.vy[ui] * state.vy[ui]) * dt * dt;
    if (step2 >= state.radius[ui] * state.radius[ui]) [[unlikely]] add_swept_segments(state, ui, dt);
  }
  merge_changes();
  for (std::int32_t i : moved_list_) moved_[static_cast<std::size_t>(i)] = 0;
  state_ = nullptr;
}

// A disk that moved at least its radius in the last step may have jumped over a wall element that neither
// its old nor its new fat box overlaps: every element that the box of its whole path overlaps becomes a
// candidate, so that the force loop's crossing test sees it (a slower disk's path stays within its radius of
// where it is, hence inside its box). Such slots stay until the proxy next moves; they touch nothing unless
// they would have been found anyway.
void ContactDetector::add_swept_segments(const ParticleState& state, std::size_t i, double dt) {
  const double r = state.radius[i] + reach_ + kSlack;
  const double x0 = state.x[i] - dt * state.vx[i], y0 = state.y[i] - dt * state.vy[i];
  float p[4];
  set_box(std::min(x0, state.x[i]) - r, std::min(y0, state.y[i]) - r, std::max(x0, state.x[i]) + r,
          std::max(y0, state.y[i]) + r, p);
  const b2AABB path = aabb(p);
  struct Collect {
    const b2BroadPhase* tree;
    ContactDetector* self;
    std::int32_t particle;
    bool QueryCallback(std::int32_t proxy) {
      const auto tag = reinterpret_cast<std::uintptr_t>(tree->GetUserData(proxy));
      if ((tag & kSegmentTag) == 0) return true;  // a disk
      WallSlot w;
      w.i = particle;
      w.seg = static_cast<std::int32_t>((tag & ~kSegmentTag) - 1);
      if (!std::binary_search(self->wall_pairs_.begin(), self->wall_pairs_.end(), w, wall_less)) {
        self->new_wall_pairs_.push_back(w);
      }
      return true;
    }
  } collect{&bp_->tree, this, static_cast<std::int32_t>(i)};
  bp_->tree.Query(&collect, path);
}

void ContactDetector::merge_changes() {
  if (!new_pairs_.empty()) {
    std::sort(new_pairs_.begin(), new_pairs_.end(), pair_less);
    new_pairs_.erase(std::unique(new_pairs_.begin(), new_pairs_.end(),
                                 [](const PairSlot& a, const PairSlot& b) { return a.i == b.i && a.j == b.j; }),
                     new_pairs_.end());
    for (PairSlot& p : new_pairs_) pair_init_(p);
    const auto mid = static_cast<std::ptrdiff_t>(pairs_.size());
    pairs_.insert(pairs_.end(), new_pairs_.begin(), new_pairs_.end());
    std::inplace_merge(pairs_.begin(), pairs_.begin() + mid, pairs_.end(), pair_less);
    new_pairs_.clear();
  }
  if (!new_wall_pairs_.empty()) {
    std::sort(new_wall_pairs_.begin(), new_wall_pairs_.end(), wall_less);
    new_wall_pairs_.erase(
        std::unique(new_wall_pairs_.begin(), new_wall_pairs_.end(),
                    [](const WallSlot& a, const WallSlot& b) { return a.i == b.i && a.seg == b.seg; }),
        new_wall_pairs_.end());
    for (WallSlot& w : new_wall_pairs_) wall_init_(w);
    const auto mid = static_cast<std::ptrdiff_t>(wall_pairs_.size());
    wall_pairs_.insert(wall_pairs_.end(), new_wall_pairs_.begin(), new_wall_pairs_.end());
    std::inplace_merge(wall_pairs_.begin(), wall_pairs_.begin() + mid, wall_pairs_.end(), wall_less);
    new_wall_pairs_.clear();
  }
}

}  // namespace debrisbox
