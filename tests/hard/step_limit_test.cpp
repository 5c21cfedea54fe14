// Hard case 1: the time step at the refusal limit. The program refuses (exit 2, SceneError at /time/dt) a scene
// whose dt exceeds 0.2 x the critical step dt_c = 2 sqrt(m_min / K_max) (sqrt(1 + zeta^2) - zeta)
// (src/app/chain/scene_plan.cpp, check_step, with src/sim/model_terms.cpp, step_limit). The refusal above the limit
// exists (tests/scenes: Cli.TooLargeStepIsRefusedWithBothNumbers); what was not checked is the limit itself: that
// the number is the closed form for the scene's lightest disk, that dt exactly at it is accepted and the next
// double above it refused, and that a scene run at exactly that dt is stable.
// Asserted:
//  - step_limit for a box of Table-1 contacts equals the closed form to 1e-15 (relative);
//  - `debrisbox check` accepts dt = 0.2 dt_c exactly (exit 0) and refuses the next double (exit 2, /time/dt): the
//    app computes the same number as the core (the refusal lives in src/app, which this family does not link, so
//    these two calls use the program; everything else uses the library);
//  - 40 disks dropped into a box and left to settle at dt = 0.2 dt_c for 5000 steps: the watchdog never trips,
//    the measured total energy never rises above its running minimum by more than the leapfrog's measurement
//    wobble (omega dt / 2 of the energy in play, <= 0.2 of the peak kinetic energy here: derivation below), and the
//    disks come to rest (kinetic energy below 1e-6 of the potential energy released);
//  - the same measure is not blind: the same box at dt = 1.5 dt_c (7.5 x the limit, allowed only with
//    allow_unstable_dt) gains more than that bound and the watchdog stops it within two looks.
// Measured on this box (not asserted): it still settles at 0.7 dt_c, keeps a limit cycle at 0.9-1.1 dt_c and
// blows up from 1.2 dt_c, so the factor 0.2 leaves a margin of ~5 here (a loose box: few contacts per disk).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "hard_fixture.h"
#include "scenes/cli_fixture.h"

namespace debrisbox {
namespace {

constexpr double kDensity = 2500.0;

// The box: 40 log-normal disks (r in [0.15, 0.3] m) generated loose above a floor between two side walls, Table 1's
// contacts (particle-particle dashpots 2e3 / 1e3 N s/m, particle-wall restitution 0.05), no global damping.
std::string box_scene(const std::string& dt, bool allow_unstable = false, const std::string& scheme = "semi_implicit") {
  return R"({"name": "limit_box",
    "particles": {"generator": {"region": {"min": [0.35, 0.35], "max": [3.65, 4.0]}, "count": 40,
                                "median_radius": 0.2, "sigma": 0.25, "min_radius": 0.15, "max_radius": 0.3,
                                "seed": 7}},
    "geometry": {"walls": [{"name": "box", "points": [[0, 6], [0, 0], [4, 0], [4, 6]], "element_length": 0.5}]},
    "contact": {"particle_particle": {"kn": 9e6, "ks": 3e6, "mu": 0.1, "eta_n": 2e3, "eta_s": 1e3},
                "particle_wall": {"kn": 9e6, "ks": 3e6, "mu": 0.1, "restitution": 0.05}},
    "integration": {"scheme": ")" + scheme + R"("},
    "time": {"dt": )" + dt + R"(, "end": 10, "output_interval": 0.05)" +
         (allow_unstable ? R"(, "allow_unstable_dt": true)" : "") + R"(}})";
}

std::string exact(double v) {
  char b[64];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}

// The limit as plan_scene computes it: m_min from the smallest mobile radius of the scene's own particles.
StepLimit limit_of(const Scene& scene) {
  const ParticleState s = initial_state(scene);
  double r_min = INFINITY;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.mobile(i)) r_min = std::min(r_min, s.radius[i]);
  }
  return step_limit(ModelTerms::from_scene(scene), scene.density * M_PI * r_min * r_min);
}

TEST(HardStepLimit, TheLimitIsTheClosedFormForTheLightestDisk) {
  const Scene scene = load_scene_text(box_scene("1e-4"), "limit_box.json");
  const ParticleState s = initial_state(scene);
  double r_min = INFINITY;
  for (std::size_t i = 0; i < s.size(); ++i) r_min = std::min(r_min, s.radius[i]);
  ASSERT_GE(r_min, 0.15);
  const double m = kDensity * M_PI * r_min * r_min;
  // Damping ratios at m_min: the wall class's restitution 0.05 gives zeta = -ln e / sqrt(pi^2 + ln^2 e) = 0.690;
  // the particle class's dashpot 2e3 N s/m gives 2e3 / (2 sqrt(m Kn)) = 0.025 for m = 177 kg: the wall's wins.
  const double le = std::log(0.05);
  const double zeta = std::max(-le / std::sqrt(M_PI * M_PI + le * le), 2e3 / (2.0 * std::sqrt(m * 9e6)));
  const double critical = 2.0 * std::sqrt(m / 9e6) * (std::sqrt(1.0 + zeta * zeta) - zeta);
  const StepLimit l = limit_of(scene);
  EXPECT_NEAR(l.zeta_max, zeta, 1e-15 * zeta);
  EXPECT_NEAR(l.critical, critical, 1e-15 * critical);
  EXPECT_EQ(l.safe_fraction, 0.2);
  EXPECT_NEAR(l.allowed(), 0.2 * critical, 1e-15 * critical);
}

TEST(HardStepLimit, ExactlyAtTheLimitIsAcceptedAndTheNextDoubleRefused) {
  const StepLimit l = limit_of(load_scene_text(box_scene("1e-4"), "limit_box.json"));
  const double at = l.allowed(), above = std::nextafter(at, INFINITY);
  testing::ScratchDir dir("hard-step-limit");
  testing::spit(dir / "at.json", box_scene(exact(at)));
  testing::spit(dir / "above.json", box_scene(exact(above)));
  const auto ok = testing::run_cli(dir, "check at.json");
  EXPECT_EQ(ok.status, 0) << ok.err;
  const auto refused = testing::run_cli(dir, "check above.json");
  EXPECT_EQ(refused.status, 2) << refused.err;
  EXPECT_NE(refused.err.find("above.json: /time/dt: expected a step <= 0.2 x the critical step"), std::string::npos)
      << refused.err;
}

struct Settling {
  std::int64_t steps = 0;
  std::optional<WatchdogTrip> trip;
  double worst_rise = 0.0;   // largest rise of the measured total energy above its running minimum, J/m
  double peak_kinetic = 0.0;  // J/m
  double released = 0.0;      // potential energy released, J/m (start - end)
  double final_kinetic = 0.0;
};

Settling settle(double dt_over_critical, std::int64_t steps, const std::string& scheme) {
  const Scene probe = load_scene_text(box_scene("1e-4"), "limit_box.json");
  const StepLimit l = limit_of(probe);
  // 0.2 exactly as the program's number (0.2 * critical may differ from allowed() in the last bit).
  const double dt = dt_over_critical == 0.2 ? l.allowed() : dt_over_critical * l.critical;
  // allow_unstable_dt only matters to the program's refusal (src/app), which the library does not apply; it is set
  // beyond the limit so that the scene text is one the program would run.
  const Scene scene = load_scene_text(box_scene(exact(dt), dt > l.allowed(), scheme), "limit_box.json");
  auto sim = debrisbox::make_simulation(scene, initial_state(scene));
  hard::Looks looks(*sim, scene, hard::wide_domain(), l.critical);
  Settling out;
  const double potential0 = sim->measure_energy().potential;
  double lowest = hard::total_energy(*sim);
  looks.look(*sim);
  while (out.steps < steps) {
    sim->step();
    ++out.steps;
    const double e = hard::total_energy(*sim);
    out.worst_rise = std::max(out.worst_rise, e - lowest);
    lowest = std::min(lowest, e);
    out.peak_kinetic = std::max(out.peak_kinetic, hard::kinetic_energy(*sim));
    if (!looks.after_step(*sim)) break;
  }
  out.trip = looks.trip();
  out.released = potential0 - sim->measure_energy().potential;
  out.final_kinetic = hard::kinetic_energy(*sim);
  return out;
}

// Both schemes take the same limit (src/sim/model_terms.cpp says why): both are run at it and beyond it.
class HardStepLimitScheme : public ::testing::TestWithParam<const char*> {};
INSTANTIATE_TEST_SUITE_P(Schemes, HardStepLimitScheme, ::testing::Values("semi_implicit", "lagged"));

TEST_P(HardStepLimitScheme, ABoxRunAtExactlyTheLimitSettlesWithoutGainingEnergy) {
  const Settling s = settle(0.2, 5000, GetParam());  // 4.6 s
  EXPECT_FALSE(s.trip) << s.trip->message;
  EXPECT_EQ(s.steps, 5000);
  // The measured energy pairs x(t) with the half-step velocity v(t - dt/2): for a contact of frequency omega it
  // wobbles by up to omega dt / 2 of the energy in that contact, without any gain. At dt = 0.2 dt_c, omega dt is
  // 0.21 for the lightest disk on the wall (zeta 0.69) and 0.30 for two of them meeting (zeta 0.025, m_eff = m/2),
  // so the wobble is below 0.15 of the energy in play, which the peak kinetic energy bounds (nothing else feeds
  // it). A blow-up is not bounded: the test below shows 0.8 of it within 50 steps at 1.5 dt_c.
  EXPECT_LE(s.worst_rise, 0.2 * s.peak_kinetic);
  EXPECT_GT(s.released, 1e5);  // 40 disks of ~300 kg fell ~1.5 m: the energy that had to be dissipated
  // At rest: once landed (~1 s), the lightest damped contacts (zeta >= 0.025 at omega >= 200 rad/s) take energy
  // out at 2 zeta omega >= 10 per second: e^-36 by 4.6 s. 1e-6 of the released energy (0.18 J/m, one 177 kg disk
  // at 4.5 cm/s) is far above that and far below a numerical limit cycle: at 0.9 dt_c this box keeps ~17 J/m
  // moving after 20 000 steps.
  EXPECT_LT(s.final_kinetic, 1e-6 * s.released);
}

TEST_P(HardStepLimitScheme, BeyondTheEnginesLimitTheBoxBlowsUpAndIsStopped) {
  // 1.5 dt_c = 7.5 x the refusal limit: the damped central-difference scheme amplifies the lightest disk's wall
  // contact every step (the box still settled at 0.7 dt_c and went unstable from about 1.2 dt_c). The watchdog
  // stops it at its first look after the start.
  const Settling s = settle(1.5, 5000, GetParam());
  ASSERT_TRUE(s.trip) << "the blow-up ran to the end: rise " << s.worst_rise << " J/m";
  EXPECT_LE(s.steps, 100);
  EXPECT_GT(s.worst_rise, 0.2 * s.peak_kinetic) << "the bound of the stable run would have seen it";
}

}  // namespace
}  // namespace debrisbox
