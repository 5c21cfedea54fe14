// Hard case 5: a packing handed over with its overlaps (a heap settled by another code, or by this one, written as
// `particles.list`). Listed disks that overlap used to be refused without a way in; `particles.overlaps` now says
// what to do: "refuse" (the default) or "accept" (overlaps up to the watchdog's limit; src/scene/load_scene.cpp).
// The heap: 300 disks (r 0.15-0.3 m) settled in a 6 m box under gravity, Kn = 2e6 N/m (soft, so that the bottom
// overlaps reach 0.34 of a radius, the "up to ~25 %" of the issue), settled in this test and written back as a
// list at rest (positions and radii to the last bit, velocities zero).
// Asserted:
//  - the default refuses the list at /particles/list/K, K the first disk (in list order) overlapping an earlier one
//    by more than the loader's 1e-9 relative rounding allowance, naming the earlier disk J (both found here by
//    brute force over all pairs);
//  - accepted, the initial elastic energy the watchdog counts is Kn/2 sum(overlap^2) over every pair and wall
//    contact (brute force, to 1e-9), and the heap, held for 5 s with the scene's friction (mu 0.5), stays at rest:
//    kinetic energy below 1e-9 J/m throughout, no disk displaced by more than 1 um, watchdog never trips.
//    The heap is settled without friction: a frictionless equilibrium is one for any mu (the tangential springs
//    start at zero and nothing slides), so the list is the whole state and the only imbalance is the settling's
//    residual, asserted below 1e-12 J/m before the hand-over.
//  - DISABLED (a limitation found, see the test): a heap settled *with* friction does not stay at rest when
//    handed over, because its friction forces live in the contacts' tangential springs, which a list cannot carry.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "common/scene_error.h"
#include "hard_fixture.h"

namespace debrisbox {
namespace {

constexpr double kKn = 2e6, kBoxWidth = 6.0;

std::string box_scene(const std::string& particles, const std::string& mu, bool damped) {
  return R"({"name": "heap",
    "particles": )" + particles + R"(,
    "geometry": {"walls": [{"name": "box", "points": [[0, 16], [0, 0], [6, 0], [6, 16]], "element_length": 0.5}]},
    "contact": {"particle_particle": {"kn": 2e6, "ks": 5e5, "mu": )" + mu + R"(, "restitution": 0.3},
                "particle_wall": {"kn": 2e6, "ks": 5e5, "mu": )" + mu + R"(, "restitution": 0.3}},)" +
         (damped ? R"("damping": {"translational": 2000, "rotational": 100},)" : "") + R"(
    "time": {"dt": 1e-3, "end": 30, "output_interval": 0.05}})";
}

struct Heap {
  std::vector<hard::Disk> disks;
  double late_kinetic = 0.0;  // peak kinetic energy over the last second of settling, J/m
  double max_overlap_ratio = 0.0;
};

// 300 disks generated loose in the box, dropped and settled for 20 s with global damping (which does not change the
// equilibrium, only how fast it is reached).
Heap settled_heap(const std::string& mu) {
  const std::string gen = R"({"generator": {"region": {"min": [0.3, 0.3], "max": [5.7, 15.7]}, "count": 300,
      "median_radius": 0.2, "sigma": 0.25, "min_radius": 0.15, "max_radius": 0.3, "seed": 11}})";
  const Scene pile = load_scene_text(box_scene(gen, mu, true), "pile.json");
  auto sim = debrisbox::make_simulation(pile, initial_state(pile));
  Heap h;
  for (int k = 0; k < 20000; ++k) {
    sim->step();
    if (k >= 19000) h.late_kinetic = std::max(h.late_kinetic, hard::kinetic_energy(*sim));
  }
  h.disks = hard::at_rest(sim->state());
  h.max_overlap_ratio = sim->measure_contacts().max_overlap_ratio;
  return h;
}

const Heap& frictionless_heap() {
  static const Heap h = settled_heap("0");
  return h;
}

std::string accepted(const std::vector<hard::Disk>& disks) {
  return R"({"overlaps": "accept", "list": )" + hard::disk_list(disks) + "}";
}

TEST(HardInitialOverlaps, RefusedByDefaultAtTheFirstOverlappingDisk) {
  const Heap& heap = frictionless_heap();
  // Brute force: the first K overlapping an earlier J beyond 1e-9 of the radii's sum, the smallest such J.
  std::size_t k_first = 0, j_first = 0;
  bool found = false;
  for (std::size_t k = 1; k < heap.disks.size() && !found; ++k) {
    for (std::size_t j = 0; j < k && !found; ++j) {
      const hard::Disk &a = heap.disks[k], &b = heap.disks[j];
      const double sum = a.r + b.r;
      if (sum - std::hypot(a.x - b.x, a.y - b.y) > 1e-9 * sum) {
        k_first = k, j_first = j, found = true;
      }
    }
  }
  ASSERT_TRUE(found) << "a settled heap has overlaps";
  const std::string list = R"({"list": )" + hard::disk_list(heap.disks) + "}";
  for (const std::string& particles : {list, R"({"overlaps": "refuse", )" + list.substr(1)}) {
    try {
      load_scene_text(box_scene(particles, "0.5", false), "heap.json");
      ADD_FAILURE() << "an overlapping list was accepted without \"overlaps\": \"accept\"";
    } catch (const SceneError& e) {
      EXPECT_EQ(e.json_path(), "/particles/list/" + std::to_string(k_first)) << e.what();
      EXPECT_EQ(e.expected(), "a disk that does not overlap any other listed disk");
      EXPECT_NE(e.found().find("overlap with /particles/list/" + std::to_string(j_first) + " by "), std::string::npos)
          << e.what();
    }
  }
}

struct Hold {
  double peak_kinetic = 0.0;      // J/m, over the hold
  double max_displacement = 0.0;  // m, of any disk from the listed position
  std::optional<WatchdogTrip> trip;
};

// The heap loaded with "overlaps": "accept" and held for 5 s with friction `mu`, no global damping (nothing that
// could hide motion), the watchdog at its default settings looking as the run loop does.
Hold hold(const std::vector<hard::Disk>& disks, const std::string& mu, double* initial_elastic = nullptr) {
  const Scene scene = load_scene_text(box_scene(accepted(disks), mu, false), "heap.json");
  auto sim = debrisbox::make_simulation(scene, initial_state(scene));
  if (initial_elastic) *initial_elastic = sim->measure_contacts().elastic_energy;
  const ParticleState& s = sim->state();
  hard::Looks looks(*sim, scene, hard::wide_domain(), 1.0);
  looks.look(*sim);
  Hold h;
  for (int k = 0; k < 5000 && looks.after_step(*sim); ++k) {
    sim->step();
    h.peak_kinetic = std::max(h.peak_kinetic, hard::kinetic_energy(*sim));
    if (k % 50 == 49) {
      for (std::size_t i = 0; i < s.size(); ++i) {
        h.max_displacement = std::max(h.max_displacement, std::hypot(s.x[i] - disks[i].x, s.y[i] - disks[i].y));
      }
    }
  }
  h.trip = looks.trip();
  return h;
}

TEST(HardInitialOverlaps, AnAcceptedSettledHeapStaysAtRestForFiveSeconds) {
  const Heap& heap = frictionless_heap();
  ASSERT_LT(heap.late_kinetic, 1e-12) << "the heap did not settle: its residual would be handed over";
  EXPECT_GT(heap.max_overlap_ratio, 0.2) << "the case is a heap with deep overlaps";
  EXPECT_LT(heap.max_overlap_ratio, 0.8) << "within the default watchdog limit, which \"accept\" enforces";

  // The elastic energy of the accepted overlaps, by brute force: every pair, and the floor and the side walls.
  double sum_d2 = 0.0;
  const auto& d = heap.disks;
  for (std::size_t i = 0; i < d.size(); ++i) {
    for (std::size_t j = i + 1; j < d.size(); ++j) {
      const double o = d[i].r + d[j].r - std::hypot(d[i].x - d[j].x, d[i].y - d[j].y);
      if (o > 0.0) sum_d2 += o * o;
    }
    for (const double gap : {d[i].y, d[i].x, kBoxWidth - d[i].x}) {
      if (d[i].r - gap > 0.0) sum_d2 += (d[i].r - gap) * (d[i].r - gap);
    }
  }
  double elastic = 0.0;
  const Hold h = hold(d, "0.5", &elastic);
  EXPECT_NEAR(elastic, 0.5 * kKn * sum_d2, 1e-9 * 0.5 * kKn * sum_d2) << "the watchdog counts what the springs hold";
  EXPECT_GT(elastic, 1e5);

  EXPECT_FALSE(h.trip) << h.trip->message;
  // At rest: the list is the settled state bit for bit, so the hand-over adds no energy; what can move is the
  // settling's residual (< 1e-12 J/m, asserted above) and round-off in the force sums (1e-16 of ~1e5 N: 1e-11 N,
  // a static response of 1e-17 m at Kn). 1e-9 J/m (one 177 kg disk at 3 um/s) is a thousand times that residual;
  // a packing out of equilibrium, like the friction-settled one below, reaches 3e3 J/m.
  EXPECT_LT(h.peak_kinetic, 1e-9);
  // 1 um: 1e-5 of the smallest radius; the friction-settled hand-over moves disks by 0.34 m.
  EXPECT_LT(h.max_displacement, 1e-6);
}

// A limitation, not fixed here (src/ is others' to change): a heap settled WITH friction, written as a list and
// accepted, slumps. Its static friction forces are held by the contacts' tangential springs (the shear history,
// 26 kJ/m of elastic energy in this heap, 12 % of the total), which `particles.list` has no field for; loaded, every
// contact starts with s = 0, the heap is frictionless for an instant, and the springs re-stretch only as the disks
// slide: to carry mu Fn again a contact needs s = mu Fn / Ks = mu (Kn / Ks) overlap, 0.5 * 4 * 0.05 m = 0.1 m at the
// bottom of this heap. Measured when this test was written: the heap starts moving at once,
// kinetic energy peaks at 3.4e3 J/m within 0.5 s, disks move by up to 0.34 m (more than a radius), and 5 s later
// it still rings at ~10 J/m; the watchdog rightly sees nothing wrong (no energy is gained). Exit 0 with a heap
// that is not the one handed over. What would make this pass: carrying the contact histories with the list (pairs
// with their shear) or the loader/`check` saying that accepted overlaps come without friction forces (settle
// frictionless, as the test above does, to hand over an equilibrium).
TEST(HardInitialOverlaps, DISABLED_AHeapSettledWithFrictionStaysAtRestWhenHandedOver) {
  const Heap heap = settled_heap("0.5");
  ASSERT_LT(heap.late_kinetic, 1e-12);
  const Hold h = hold(heap.disks, "0.5");
  EXPECT_FALSE(h.trip);
  EXPECT_LT(h.peak_kinetic, 1e-9);
  EXPECT_LT(h.max_displacement, 1e-6);
}

}  // namespace
}  // namespace debrisbox
