// Hard case 10: Table 1's soft Kn and fast small disks. The paper scenes use Kn = 9e6 N/m (Table 1) with disks down
// to r = 0.15 m (177 kg) moving at tens of m/s, and raise the watchdog's overlap limit to
// /watchdog/max_overlap_ratio = 1.8 (scenes/tools/make_paper_scenes.py). Two r = 0.15 m disks meeting head on
// (Table 1's particle dashpots, eta_n = 2e3 N s/m) and one such disk hitting the bed (a wall, restitution 0.05), at
// a few speeds, with the watchdog as the run loop uses it (overlaps watched every step, a look every 50 steps).
//
// Why 1.8, and what the limit means:
//  - Undamped, a contact stops an approach at speed v after an overlap delta_max = v sqrt(m_eff / Kn), m_eff the
//    pair's effective mass (m/2 for two equal mobile disks, m for a disk against a wall or a fixed disk). With the
//    dashpot (damping ratio zeta) the peak is lower: delta_max = v / omega * exp(-zeta / sqrt(1 - zeta^2) *
//    atan(sqrt(1 - zeta^2) / zeta)), omega = sqrt(Kn / m_eff). For two 0.15 m disks (zeta = 0.035) that is
//    0.0198 r per m/s of relative speed (undamped 0.0209): 0.40 r at 20 m/s, 1.58 r at 80, 1.8 r at 91 m/s;
//    for a 0.15 m disk on the bed (zeta = 0.69) 0.0137 r per m/s (undamped 0.0295: the "~1.2 r at 40 m/s" of the
//    scene generator's comment is this undamped figure with m_eff = m).
//  - The watchdog divides the overlap by the smaller radius. For two equal disks 2 means the centres coincide; the
//    ratio cannot exceed 2 (the distance is >= 0): past it the normal reverses and the spring pushes the disks on
//    through each other, a pass-through. For unequal disks, at 2 the smaller lies wholly inside the larger, and the
//    normal stays defined until the centres meet (ratio (r1 + r2) / r_min). So 1.8 is "just short of the centres
//    meeting": the law still means something below it (it rebounds the pair), nothing beyond 2.
//  - For a disk on a thin wall the meaning ends at 1 (the centre on the wall's line), and the ratio never exceeds 1
//    (it is r minus the distance to the line, on whichever side): a limit of 1.8 never sees a wall overlap; what
//    stops a disk driven through the bed is the step's crossing test (Simulation::event, "wall crossed").
//  - The per-step watch sees a pair only at steps: a pass-through shows as a step with overlap ratio in
//    (limit, 2] only if the relative displacement per step, v_rel dt, is below the window 2 (2 - limit) r_min
//    = 0.06 m at 1.8 (0.36 m at the default 0.8): up to v_rel = 240 m/s here, it is always seen.
// Asserted, for the pair at v_rel = 20, 40, 60, 80 m/s and the bed at 20, 40, 60 m/s: the run stays within the
// law's meaning: the largest overlap (taken every step) matches the damped closed form within 2 zeta omega dt +
// (omega dt)^2 (the leapfrog's first-order error: the dashpot's impulse in the first step of contact is applied
// for a whole step, and the spring's onset is missed by up to a step: 1.2 % for the pair, 8.1 % for the bed, which
// an independent leapfrog reproduces, converging on the closed form as dt -> 0), below the limit, no trip, and the
// disks rebound on their own side. For the pair at 100 and 150 m/s (predicted 1.98 and past 2) and the bed at
// 100 m/s (predicted 1.37, past 1): the watchdog stops the run within the step that shows it.
// DISABLED (a bug found, see the test): a pair at 600 m/s passes through unseen.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "hard_fixture.h"

namespace debrisbox {
namespace {

constexpr double kR = 0.15, kKn = 9e6, kDt = 2.5e-4, kLimit = 1.8;

// Two disks 5 cm apart on the x axis, closing at v_rel; no gravity.
std::string pair_scene(double v_rel) {
  char b[1024];
  std::snprintf(b, sizeof b, R"({"name": "soft_pair", "gravity": [0, 0],
    "particles": {"list": [{"position": [%.17g, 0], "radius": 0.15, "velocity": [%.17g, 0]},
                           {"position": [%.17g, 0], "radius": 0.15, "velocity": [%.17g, 0]}]},
    "contact": {"particle_particle": {"kn": 9e6, "ks": 3e6, "mu": 0.1, "eta_n": 2e3, "eta_s": 1e3}},
    "watchdog": {"max_overlap_ratio": 1.8},
    "time": {"dt": 2.5e-4, "end": 1, "output_interval": 0.05}})",
                -kR - 0.025, v_rel / 2, kR + 0.025, -v_rel / 2);
  return b;
}

// A disk 5 cm above a thin bed (the wall y = 0), falling onto it at v; no gravity (the approach speed is v).
std::string bed_scene(double v) {
  char b[1024];
  std::snprintf(b, sizeof b, R"({"name": "soft_bed", "gravity": [0, 0],
    "particles": {"list": [{"position": [0, %.17g], "radius": 0.15, "velocity": [0, %.17g]}]},
    "geometry": {"walls": [{"name": "bed", "points": [[-5, 0], [5, 0]]}]},
    "contact": {"particle_particle": {"kn": 9e6, "ks": 3e6, "mu": 0.1, "eta_n": 2e3, "eta_s": 1e3},
                "particle_wall": {"kn": 9e6, "ks": 3e6, "mu": 0.1, "restitution": 0.05}},
    "watchdog": {"max_overlap_ratio": 1.8},
    "time": {"dt": 2.5e-4, "end": 1, "output_interval": 0.05}})",
                kR + 0.05, -v);
  return b;
}

struct Impact {
  double peak_ratio = 0.0;  // the largest overlap / r seen at any step before the run stopped
  bool crossed = false;     // the centres (or the centre and the bed's line) passed each other
  bool separating = false;  // at the end: moving apart
  std::optional<WatchdogTrip> trip;
};

Impact impact(bool pair, double v) {
  const Scene scene = load_scene_text(pair ? pair_scene(v) : bed_scene(v), "soft_impact.json");
  auto sim = debrisbox::make_simulation(scene, initial_state(scene));
  const ParticleState& s = sim->state();
  hard::Looks looks(*sim, scene, hard::wide_domain(), 1.0);
  EXPECT_TRUE(looks.look(*sim));
  Impact o;
  for (int k = 0; k < 400 && looks.after_step(*sim); ++k) {  // 0.1 s: the contact lasts < 10 ms
    sim->step();
    const double gap = pair ? s.x[1] - s.x[0] : s.y[0];  // signed: < 0 once through
    o.peak_ratio = std::max(o.peak_ratio, ((pair ? 2 * kR : kR) - std::abs(gap)) / kR);
    o.crossed = o.crossed || gap < 0.0;
  }
  o.separating = pair ? s.vx[1] - s.vx[0] > 0.0 : s.vy[0] > 0.0;
  o.trip = looks.trip();
  return o;
}

struct Closed {
  double ratio;      // damped delta_max / r
  double tolerance;  // relative: 2 zeta omega dt + (omega dt)^2
};

Closed closed_form(bool pair, double v) {
  const double m = 2500.0 * M_PI * kR * kR, m_eff = pair ? m / 2 : m;
  const double omega = std::sqrt(kKn / m_eff);
  const double le = std::log(0.05);
  const double zeta = pair ? 2e3 / (2.0 * std::sqrt(m_eff * kKn)) : -le / std::sqrt(M_PI * M_PI + le * le);
  const double s = std::sqrt(1.0 - zeta * zeta);
  const double ratio = v / omega * std::exp(-zeta / s * std::atan(s / zeta)) / kR;
  return {ratio, 2.0 * zeta * omega * kDt + omega * kDt * omega * kDt};
}

TEST(HardSoftImpact, PairsUpTo80MetresPerSecondReboundWithinTheLawsMeaning) {
  for (double v : {20.0, 40.0, 60.0, 80.0}) {
    SCOPED_TRACE("v_rel = " + std::to_string(v) + " m/s");
    const Impact got = impact(true, v);
    const Closed want = closed_form(true, v);
    EXPECT_LT(want.tolerance, 0.013);
    EXPECT_NEAR(got.peak_ratio, want.ratio, want.tolerance * want.ratio);
    EXPECT_LT(got.peak_ratio, kLimit);
    EXPECT_FALSE(got.trip) << got.trip->message;
    EXPECT_FALSE(got.crossed);
    EXPECT_TRUE(got.separating);
  }
}

TEST(HardSoftImpact, BedImpactsUpTo60MetresPerSecondReboundWithinTheLawsMeaning) {
  for (double v : {20.0, 40.0, 60.0}) {
    SCOPED_TRACE("v = " + std::to_string(v) + " m/s");
    const Impact got = impact(false, v);
    const Closed want = closed_form(false, v);
    EXPECT_LT(want.tolerance, 0.082);
    EXPECT_NEAR(got.peak_ratio, want.ratio, want.tolerance * want.ratio);
    EXPECT_LT(got.peak_ratio, 1.0) << "a thin wall's meaning ends at 1, whatever the limit";
    EXPECT_FALSE(got.trip) << got.trip->message;
    EXPECT_FALSE(got.crossed);
    EXPECT_TRUE(got.separating);
  }
}

TEST(HardSoftImpact, BeyondTheLimitTheWatchdogStopsTheRun) {
  for (double v : {100.0, 150.0}) {
    SCOPED_TRACE("pair, v_rel = " + std::to_string(v) + " m/s");
    EXPECT_GT(closed_form(true, v).ratio, 1.9);
    EXPECT_LT(v * kDt, 2 * (2 - kLimit) * kR) << "inside the window the per-step watch always sees";
    const Impact got = impact(true, v);
    ASSERT_TRUE(got.trip) << "went on with a peak ratio of " << got.peak_ratio;
    EXPECT_EQ(got.trip->reason, "overlap");
    EXPECT_GT(got.peak_ratio, kLimit);
  }
  SCOPED_TRACE("bed, v = 100 m/s");
  EXPECT_GT(closed_form(false, 100.0).ratio, 1.0);
  const Impact bed = impact(false, 100.0);
  ASSERT_TRUE(bed.trip) << "the disk went through the bed unseen";
  EXPECT_EQ(bed.trip->particle, 0);
}

// Two disks closing faster than the overlap watch's window 2 (2 - limit) r_min / dt can pass through each other
// without any step landing in (limit, 2]. Here, r = 0.15 m at v_rel = 600 m/s (300 m/s each, within the load
// limit of 1e4 m/s), dt = 2.5e-4 s: the centres close by 0.15 m per step, the ratio seen at the steps goes 0.67,
// 1.66, then the centres have crossed and it falls, 1.37, 0.39; it never exceeds 1.8, and before the pair test
// the disks left at 293 m/s each with their sides swapped, no trip, exit 0. With limit L the blind speed is
// v_rel > 2 (2 - L) r_min / dt: 240 m/s here at 1.8, 1440 m/s at the default 0.8. The step now reports a pair
// whose line of centres turned by more than a right angle over a step (d_now . (d_now - (v_j - v_i) dt) < 0),
// whatever the ratio.
TEST(HardSoftImpact, APairFasterThanTheWatchWindowIsStoppedNotPassedThrough) {
  const double v = 600.0;
  ASSERT_GT(v * kDt, 2 * (2 - kLimit) * kR) << "outside the window";
  const Impact got = impact(true, v);
  EXPECT_TRUE(got.trip) << "peak ratio seen " << got.peak_ratio << ", crossed " << got.crossed;
  EXPECT_FALSE(got.crossed && !got.trip) << "passed through each other, no trip";
  if (got.trip) {
    EXPECT_EQ(got.trip->reason, "pair crossed") << got.trip->message;
  }
}

}  // namespace
}  // namespace debrisbox
