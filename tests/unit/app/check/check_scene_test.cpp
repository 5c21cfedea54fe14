// `debrisbox check` (src/app/check/check_scene.h) on small scenes written into a temporary folder: the figures it
// prints (particles, masses, elements, the laws' dashpots, the step and the cost, the plausible speed and the
// fastest wall impact the overlap limit stops), the warnings with the value to set, a chain, accepted overlaps,
// the verify advice it looks for, and exit 2 for a scene that would be refused.
#include "app/check/check_scene.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "app/exit_status.h"
#include "unit/support/expect.h"
#include "unit/support/temp_dir.h"

namespace debrisbox {
namespace {

using test_support::stderr_of;
using test_support::stdout_of;
using test_support::TempDir;
using test_support::write_text;

const char* const kLaw = R"({"kn": 1e6, "ks": 5e5, "mu": 0.5, "restitution": 0.5})";

// Two mobile disks (r 0.1 and 0.2 m) and a fixed one (r 0.3 m) above a 6 m floor.
std::string drop_scene(const std::string& extra = "",
                       const std::string& second = R"({"position": [1, 0.3], "radius": 0.2})") {
  return std::string(R"({"name": "drop", "description": "two disks dropped",
    "particles": {"list": [{"position": [0, 0.5], "radius": 0.1}, )") + second + R"(,
                           {"position": [2, 0.3], "radius": 0.3, "fixed": true}]},
    "geometry": {"walls": [{"name": "floor", "points": [[-3, 0], [3, 0]]}]},
    "contact": {"particle_particle": )" + kLaw + R"(, "particle_wall": )" + kLaw + R"(},
    "time": {"dt": 1e-3, "end": 0.05, "output_interval": 0.01})" + extra + "}";
}

std::string check(const TempDir& dir, const std::string& text, int& status, const std::string& verify_dir = {}) {
  write_text(dir / "drop.json", text);
  return stdout_of(status, [&] { return check_command((dir / "drop.json").string(), {}, verify_dir); });
}

TEST(CheckScene, ItPrintsTheParticlesTheWallsTheLawsAndTheCost) {
  TempDir dir("check_scene");
  int status = -1;
  const std::string out = check(dir, drop_scene(), status);
  EXPECT_EQ(status, kExitDone);
  EXPECT_EQ(out.rfind("scene drop (" + (dir / "drop.json").string() + ")\n  two disks dropped\n", 0), 0u) << out;
  // Masses 2500 pi r^2: 78.54 and 314.2 kg/m; the fixed disk is not counted.
  EXPECT_CONTAINS(out, "particles: 3 (1 fixed), radius 0.1 .. 0.2 m, mass 78.54 .. 314.2 kg/m, total 392.7 kg/m\n");
  EXPECT_CONTAINS(out, "walls: 1 polylines, 6 elements\n");
  // e = 0.5: zeta = -ln e / sqrt(pi^2 + ln^2 e) = 0.2155; eta_n = 2 zeta sqrt(m Kn), m from half the lightest
  // disk (39.27 kg/m) to half the heaviest (157.1 kg/m).
  EXPECT_CONTAINS(out, "  particle-particle  Kn 1e+06 N/m, Ks 5e+05 N/m, mu 0.5, restitution 0.5 -> damping ratio "
                       "0.2155, eta_n 2700 .. 5401 N s/m per contact\n");
  EXPECT_CONTAINS(out, "  particle-wall      Kn 1e+06 N/m, Ks 5e+05 N/m, mu 0.5, restitution 0.5 -> damping ratio "
                       "0.2155, eta_n 3819 .. 7638 N s/m per contact\n");
  EXPECT_CONTAINS(out, "model terms: water drag off, global damping off, wall probes off\n");
  EXPECT_CONTAINS(out, "run: t = 0 .. 0.05 s, 50 steps, output every 0.01 s\n");
  EXPECT_CONTAINS(out, "estimated cost: 150 particle-steps (about 0 s at 5 M particle-steps/s)\n");
  EXPECT_CONTAINS(out, "outputs: series.csv on, 0 scheduled checkpoints\n");
  EXPECT_CONTAINS(out, "analytic error expected at dt/dt_c = ");
}

TEST(CheckScene, ItEstimatesThePlausibleSpeedAndWarnsOfAnImpactTheOverlapLimitCannotStop) {
  TempDir dir("check_scene");
  int status = -1;
  const std::string out = check(dir, drop_scene(), status);
  // The domain reaches 10 m below the floor: the top mobile disk (y 0.5 m) falls 10.5 m, sqrt(2 g h) = 14.35 m/s.
  EXPECT_CONTAINS(out, "plausible speed: 14.35 m/s (largest initial 0 m/s + free fall sqrt(2 g h) 14.35 m/s over h = "
                       "10.5 m, ");
  // (limit r) sqrt(Kn / m) = 0.08 sqrt(1e6 / 78.54) = 9.027 m/s; Kn for 14.35 m/s: m (v / (limit r))^2 = 2.53e6.
  EXPECT_CONTAINS(out, "up to 9.027 m/s");
  EXPECT_CONTAINS(out, "warning: wall impact: the plausible speed 14.35 m/s is above 9.027 m/s, the fastest impact on a "
                       "wall that stops within /watchdog/max_overlap_ratio = 0.8 (undamped estimate): raise "
                       "/contact/particle_wall/kn to 2.53e+06 N/m or more");
  EXPECT_EQ(out.find("warning: size ratio"), std::string::npos);
}

TEST(CheckScene, ItWarnsOfAWideSizeMixAndOfDragTooStrongForTheStep) {
  TempDir dir("check_scene");
  int status = -1;
  const std::string out = check(dir, drop_scene(R"(, "water": {"density": 1000, "drag_coefficients": [{"cd": 5}]})",
                                                R"({"position": [5, 1.3], "radius": 1.2})"),
                                status);
  EXPECT_EQ(status, kExitDone);
  EXPECT_CONTAINS(out, "warning: size ratio: the largest disk (r 1.2 m) is 12 times the smallest (r 0.1 m), above 10");
  EXPECT_CONTAINS(out, "model terms: water drag on (rho_w 1000 kg/m^3, gap 0 m, CD 5 otherwise)");
  // From y = 1.3 m to the domain's bottom 10 m below the floor: sqrt(2 g 11.3) = 14.89 m/s. k = CD (2r) rho_w / 2
  // = 500 kg/m^2 for r = 0.1 m, m_eff = 39.27 kg/m: k v dt / m_eff = 0.19, and 0.1 of it at dt = 0.000527 s.
  EXPECT_CONTAINS(out, "warning: water drag: at the plausible speed 14.89 m/s the explicit drag term changes the relative "
                       "velocity of the two smallest disks (r 0.1 m, k = CD (2r) rho_w / 2 = 500 kg/m^2, m_eff 39.27 "
                       "kg/m) by k v dt / m_eff = 0.19 of itself in one step (above 0.1): reduce /time/dt to 0.000527 s "
                       "or less");
}

TEST(CheckScene, AcceptedOverlapsArePrintedWithTheirSpringEnergyAndWarnedOf) {
  TempDir dir("check_scene");
  std::string text = drop_scene(R"(, "particles": {"overlaps": "accept", "list": [{"position": [0, 0.5], "radius": 0.1},
      {"position": [0.19, 0.5], "radius": 0.1}]})");
  text.erase(text.find("\"particles\""), text.find("\"geometry\"") - text.find("\"particles\""));
  int status = -1;
  const std::string out = check(dir, text, status);
  EXPECT_EQ(status, kExitDone);
  // Overlap 0.01 m = 0.1 of the radius; Kn delta^2 / 2 = 1e6 x 1e-4 / 2 = 50 J/m.
  EXPECT_CONTAINS(out, "initial overlaps (particles.overlaps \"accept\"): 1 pairs, largest 0.1 of the smaller radius "
                       "(/particles/list/1 and /particles/list/0, 0.01 m), initial elastic energy sum Kn delta^2/2 = 50 J/m\n");
  EXPECT_CONTAINS(out, "warning: initial overlaps: 1 pairs of listed disks overlap, up to 0.1 of the smaller radius");
}

TEST(CheckScene, AChainedSceneSaysWhatItStartsFrom) {
  TempDir dir("check_scene");
  write_text(dir / "root.json", drop_scene());
  std::string next = drop_scene(R"(, "start": {"from": "root.json", "at": 0.02, "clock": 1})");
  next.erase(next.find("\"particles\""), next.find("\"geometry\"") - next.find("\"particles\""));
  next.replace(next.find("\"end\": 0.05"), 11, "\"end\": 1.05");
  int status = -1;
  const std::string out = check(dir, next, status);
  EXPECT_EQ(status, kExitDone);
  EXPECT_CONTAINS(out, "starts from: " + (dir / "root.json").string() + " at 0.02 s (clock set to 1 s)\n");
  EXPECT_CONTAINS(out, "run: t = 1 .. 1.05 s, 50 steps");
}

TEST(CheckScene, AVerifyFolderWithoutAResultIsSaidSo) {
  TempDir dir("check_scene");
  int status = -1;
  const std::string verify = (dir / "verify").string();
  const std::string out = check(dir, drop_scene(), status, verify);
  EXPECT_EQ(status, kExitDone);
  EXPECT_CONTAINS(out, "verify: no verify result in " + verify + "/verify.json (debrisbox verify -o " + verify +
                           " makes one)\n");
  write_text(dir / "verify" / "verify.json", "{not json");
  EXPECT_CONTAINS(check(dir, drop_scene(), status, verify), "verify: ");
  EXPECT_EQ(status, kExitDone) << "a bad verify result costs only the advice";
}

TEST(CheckScene, ASceneThatWouldBeRefusedExitsTwo) {
  TempDir dir("check_scene");
  write_text(dir / "bad.json", drop_scene(R"(, "watchdog": {"max_overlap_ratio": -1})"));
  int status = -1;
  std::string out;
  const std::string err = stderr_of(status, [&] {
    int s = 0;
    out = stdout_of(s, [&] { return check_command((dir / "bad.json").string(), {}); });
    return s;
  });
  EXPECT_EQ(status, kExitBadInput);
  EXPECT_CONTAINS(err, "error: " + (dir / "bad.json").string() + ": /watchdog/max_overlap_ratio: expected ");
  EXPECT_EQ(out, "") << "nothing printed of a scene that would not run";
}

}  // namespace
}  // namespace debrisbox
