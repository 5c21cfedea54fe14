// `debrisbox check` warns about the hazards it can see before running (src/app/check/check_scene.cpp;
// docs/scene-format.md "What check warns about"): drag too stiff for the step, a wall too soft to stop the
// plausible impact, a size ratio above 10, initial overlaps and the energy their springs hold. Each scene below
// is built so that the number behind one warning can be computed by hand; it is tried on both sides of the
// threshold, and the figures are recomputed here from the formulas the documentation gives.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "cli_fixture.h"

namespace debrisbox {
namespace {

using testing::run_cli;
using testing::ScratchDir;
using testing::spit;
namespace fs = std::filesystem;

constexpr double kRho = 2500.0;  // the default density

std::string g4(double v, const char* format = "%.4g") {
  char b[64];
  std::snprintf(b, sizeof b, format, v);
  return b;
}

// The "warning: " lines of check's output.
std::vector<std::string> warnings(const std::string& out) {
  std::vector<std::string> w;
  std::size_t at = 0;
  while ((at = out.find("warning: ", at)) != std::string::npos) {
    const std::size_t end = out.find('\n', at);
    w.push_back(out.substr(at, end - at));
    at = end;
  }
  return w;
}

std::string check(const ScratchDir& dir, const std::string& scene, const std::string& sets = "") {
  spit(dir / "scene.json", scene);
  const auto r = run_cli(dir, "check scene.json " + sets);
  EXPECT_EQ(r.status, 0) << r.err;
  return r.out;
}

// One disk (r 0.3 m) at the origin moving at `speed` along x, no gravity (so the plausible speed is the
// initial speed), in an explicit domain; `extra` adds top-level members.
std::string lone_disk(double speed, const std::string& extra) {
  return R"({
    "gravity": [0, 0],
    "particles": {"list": [{"position": [0, 0], "radius": 0.3, "velocity": [)" + g4(speed, "%.17g") + R"(, 0]}]},
    "contact": {"particle_particle": {"kn": 1e6, "ks": 5e5, "mu": 0.5, "restitution": 0.5})" + extra + R"(,
    "domain": {"min": [-100, -100], "max": [100, 100]},
    "time": {"dt": 1e-4, "end": 1}})";
}

// ---- drag ------------------------------------------------------------------------------------------

// Water of 1000 kg/m^3 with one drag class CD.
std::string water(double cd) {
  return R"(}, "water": {"density": 1000, "drag_coefficients": [{"cd": )" + g4(cd, "%.17g") + "}]}";
}

TEST(CheckWarnings, StiffDragIsWarnedAboutWithTheStepThatWouldDo) {
  // k = CD (2r) rho_w / 2 = 300 CD kg/m^2, m_eff = m/2 = rho pi r^2 / 2 = 353.4 kg/m, v = 10 m/s, dt = 1e-4 s:
  // k v dt / m_eff = 8.49e-4 CD, 0.1 at CD = 117.8.
  const double r = 0.3, v = 10.0, dt = 1e-4, m_eff = 0.5 * kRho * M_PI * r * r;
  ScratchDir dir("check-drag");
  for (const double cd : {100.0, 140.0}) {
    SCOPED_TRACE(cd);
    const double k = 0.5 * cd * 2.0 * r * 1000.0;
    const double fraction = k * v * dt / m_eff;
    const std::string out = check(dir, lone_disk(v, water(cd)));
    EXPECT_NE(out.find("water drag: k v dt / m_eff " + g4(fraction, "%.3g") + " for the two smallest disks"),
              std::string::npos)
        << out;
    const auto w = warnings(out);
    if (cd < 117.0) {
      EXPECT_TRUE(w.empty()) << out;
      continue;
    }
    ASSERT_EQ(w.size(), 1u) << out;
    EXPECT_EQ(w[0].rfind("warning: water drag: at the plausible speed 10 m/s the explicit drag term changes the "
                         "relative velocity of the two smallest disks (r 0.3 m, k = CD (2r) rho_w / 2 = " +
                             g4(k) + " kg/m^2, m_eff " + g4(m_eff) + " kg/m) by k v dt / m_eff = " + g4(fraction, "%.3g") +
                             " of itself in one step (above 0.1): reduce /time/dt to " +
                             g4(0.1 * m_eff / (k * v), "%.3g") + " s or less",
                         0),
              0u)
        << w[0];
  }
}

// ---- wall impact -----------------------------------------------------------------------------------

// A wall far away with particle-wall Kn = 1e5 N/m.
const char* const kSoftWall =
    R"(, "particle_wall": {"kn": 1e5, "ks": 5e4, "mu": 0.5, "restitution": 0.5}},
       "geometry": {"walls": [{"name": "far", "points": [[50, -10], [50, 10]]}]})";

TEST(CheckWarnings, SoftWallAndFastDiskWarnAboutTheImpact) {
  // Stops within 0.8 r up to (0.8 r) sqrt(Kn / m) = 0.24 sqrt(1e5 / 706.9) = 2.855 m/s.
  const double r = 0.3, m = kRho * M_PI * r * r, stop = 0.8 * r * std::sqrt(1e5 / m);
  ScratchDir dir("check-wall");
  for (const double v : {2.0, 5.0}) {
    SCOPED_TRACE(v);
    const std::string out = check(dir, lone_disk(v, kSoftWall));
    EXPECT_NE(out.find("wall impact: a disk hitting a wall stops within the overlap limit (0.8 of its radius) up to " +
                       g4(stop) + " m/s"),
              std::string::npos)
        << out;
    const auto w = warnings(out);
    if (v < stop) {
      EXPECT_TRUE(w.empty()) << out;
      continue;
    }
    ASSERT_EQ(w.size(), 1u) << out;
    const double kn = m * std::pow(v / (0.8 * r), 2);  // the Kn that stops v within the limit
    EXPECT_EQ(w[0], "warning: wall impact: the plausible speed 5 m/s is above " + g4(stop) +
                        " m/s, the fastest impact on a wall that stops within /watchdog/max_overlap_ratio = 0.8 "
                        "(undamped estimate): raise /contact/particle_wall/kn to " + g4(kn, "%.3g") +
                        " N/m or more, or expect the watchdog to stop the run at such an impact");
  }
  // The limit scales the stop speed: at max_overlap_ratio 1.8 the same 5 m/s is stopped (1.8/0.8 x 2.855).
  EXPECT_TRUE(warnings(check(dir, lone_disk(5.0, kSoftWall), "--set /watchdog/max_overlap_ratio=1.8")).empty());
}

// ---- size ratio ------------------------------------------------------------------------------------

std::string two_sizes(double small, double large) {
  return R"({
    "gravity": [0, 0],
    "particles": {"list": [{"position": [0, 0], "radius": )" + g4(small, "%.17g") +
         R"(}, {"position": [5, 0], "radius": )" + g4(large, "%.17g") + R"(}]},
    "contact": {"particle_particle": {"kn": 1e6, "ks": 5e5, "mu": 0.5, "restitution": 0.5}},
    "time": {"dt": 1e-4, "end": 1}})";
}

TEST(CheckWarnings, SizeMixAboveTenToOneIsWarnedAbout) {
  ScratchDir dir("check-size");
  const auto w = warnings(check(dir, two_sizes(0.05, 1.0)));
  ASSERT_EQ(w.size(), 1u);
  EXPECT_EQ(w[0].rfind("warning: size ratio: the largest disk (r 1 m) is 20 times the smallest (r 0.05 m), above 10: "
                       "the time step is set by the smallest disk",
                       0),
            0u)
      << w[0];
  EXPECT_TRUE(warnings(check(dir, two_sizes(0.1, 0.95))).empty());  // 9.5:1
}

// ---- initial overlaps ------------------------------------------------------------------------------

struct Disk {
  double x, y, r;
};

// Two rows of disks, each overlapping its neighbours in the row below by a few centimetres, and one deeper
// pair: every overlap a different size.
std::vector<Disk> overlapping_heap() {
  std::vector<Disk> d;
  for (int i = 0; i < 6; ++i) d.push_back({0.55 * i, 0.3, 0.3});
  for (int i = 0; i < 5; ++i) d.push_back({0.275 + 0.55 * i, 0.3 + 0.47 + 0.01 * i, 0.3});
  d.push_back({10.0, 0.3, 0.2});
  d.push_back({10.3, 0.3, 0.25});  // overlap 0.15 m = 0.75 of the smaller radius: the largest
  return d;
}

TEST(CheckWarnings, AcceptedOverlapsPrintPairsAndTheirElasticEnergy) {
  const std::vector<Disk> heap = overlapping_heap();
  std::string list;
  for (const Disk& d : heap) {
    list += (list.empty() ? "" : ", ") + std::string(R"({"position": [)") + g4(d.x, "%.17g") + ", " + g4(d.y, "%.17g") +
            R"(], "radius": )" + g4(d.r, "%.17g") + "}";
  }
  // Brute force: every pair's overlap, the elastic energy Kn/2 sum(delta^2) with the particle-particle Kn.
  const double kn = 2e6;
  std::size_t pairs = 0;
  double sum2 = 0.0;
  for (std::size_t k = 0; k < heap.size(); ++k) {
    for (std::size_t j = 0; j < k; ++j) {
      const double delta = heap[k].r + heap[j].r - std::hypot(heap[k].x - heap[j].x, heap[k].y - heap[j].y);
      if (delta > 0.0) {
        ++pairs;
        sum2 += delta * delta;
      }
    }
  }
  ASSERT_GE(pairs, 10u);
  const double energy = 0.5 * kn * sum2;
  const std::string scene = R"({
    "particles": {"list": [)" + list + R"(], "overlaps": "accept"},
    "contact": {"particle_particle": {"kn": 2e6, "ks": 5e5, "mu": 0.5, "restitution": 0.5}},
    "time": {"dt": 1e-4, "end": 1}})";
  ScratchDir dir("check-overlaps");
  const std::string out = check(dir, scene);
  const std::string largest = "/particles/list/12 and /particles/list/11";
  EXPECT_NE(out.find("initial overlaps (particles.overlaps \"accept\"): " + std::to_string(pairs) + " pairs, largest 0.75 "
                     "of the smaller radius (" + largest + ", 0.15 m), initial elastic energy sum Kn delta^2/2 = " +
                     g4(energy) + " J/m\n"),
            std::string::npos)
      << out;
  const auto w = warnings(out);
  ASSERT_EQ(w.size(), 1u) << out;
  EXPECT_EQ(w[0].rfind("warning: initial overlaps: " + std::to_string(pairs) + " pairs of listed disks overlap, up to 0.75 "
                       "of the smaller radius (" + largest + "); their springs hold " + g4(energy) + " J/m",
                       0),
            0u)
      << w[0];
  // The same disks apart (refused with overlaps; here scaled out so that none touches): no line, no warning.
  std::string apart;
  for (const Disk& d : heap) {
    apart += (apart.empty() ? "" : ", ") + std::string(R"({"position": [)") + g4(3 * d.x, "%.17g") + ", " +
             g4(3 * d.y, "%.17g") + R"(], "radius": )" + g4(d.r, "%.17g") + "}";
  }
  std::string plain = scene;
  plain.replace(plain.find(list), list.size(), apart);
  const std::string quiet = check(dir, plain);
  EXPECT_NE(quiet.find("initial overlaps (particles.overlaps \"accept\"): 0 pairs"), std::string::npos) << quiet;
  EXPECT_TRUE(warnings(quiet).empty()) << quiet;
}

// ---- the shipped scenes ----------------------------------------------------------------------------

// The paper's scenes stay far from the drag threshold (k v dt / m_eff about 0.04 to 0.06 at their plausible
// speeds). Each of them does warn about wall impact, because the plausible speed is the free fall from the
// highest disk down to the default domain's lowest corner (widened below the bed), which no disk reaches.
TEST(CheckWarnings, ShippedScenesHaveNoDragWarning) {
  ScratchDir dir("check-shipped");
  int scenes = 0;
  for (const auto& e : fs::directory_iterator(testing::source_path("scenes"))) {
    if (e.path().extension() != ".json") continue;
    ++scenes;
    SCOPED_TRACE(e.path().string());
    const auto r = run_cli(dir, "check '" + e.path().string() + "'");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("plausible speed: "), std::string::npos) << r.out;
    for (const std::string& w : warnings(r.out)) EXPECT_EQ(w.find("warning: water drag"), std::string::npos) << w;
    for (const std::string& w : warnings(r.out)) EXPECT_EQ(w.find("warning: initial overlaps"), std::string::npos) << w;
  }
  EXPECT_EQ(scenes, 5);
}

// Only fixed disks: no disk to drag or to stop, so no drag or wall-impact figure (they would be NaN).
TEST(CheckWarnings, SceneOfFixedDisksOnlyPrintsNoSpeedFigures) {
  ScratchDir dir("check-fixed");
  const std::string out = check(dir, R"({
    "particles": {"list": [{"position": [0, 1], "radius": 0.3, "fixed": true}]},
    "geometry": {"walls": [{"name": "floor", "points": [[-5, 0], [5, 0]]}]},
    "water": {"density": 1000, "drag_coefficients": [{"cd": 1}]},
    "contact": {"particle_particle": {"kn": 1e6, "ks": 5e5, "mu": 0.5, "restitution": 0.5},
                "particle_wall": {"kn": 1e6, "ks": 5e5, "mu": 0.5, "restitution": 0.5}},
    "time": {"dt": 1e-4, "end": 1}})");
  EXPECT_NE(out.find("plausible speed: 0 m/s"), std::string::npos) << out;
  EXPECT_EQ(out.find("water drag: k v dt"), std::string::npos) << out;
  EXPECT_EQ(out.find("wall impact:"), std::string::npos) << out;
  EXPECT_EQ(out.find("nan"), std::string::npos) << out;
  EXPECT_TRUE(warnings(out).empty()) << out;
}

}  // namespace
}  // namespace debrisbox
