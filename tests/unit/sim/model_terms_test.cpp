// The model a scene asks for (src/sim/model_terms.h): the laws of the two interaction classes, the drag
// classes, and the critical time step, checked against its closed form and against the engine itself
// (a disk on a floor is stable just below the critical step and blows up just above it); and the laws of a scene
// with materials (MaterialLaws): each pair's law where it joins its two materials, in either order and for
// disk-disk and disk-wall contacts alike, the default classes elsewhere; the step limit of the stiffest law; and
// the step's look-up, which with laws equal to the defaults must give the same state bit for bit as the scene
// without materials (whose terms have no table at all).
#include "sim/model_terms.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>

#include "app/chain/scene_plan.h"
#include "model/contact_law.h"
#include "model/scene_particles.h"
#include "scene/load_scene.h"
#include "sim/simulation.h"

namespace debrisbox {
namespace {

Scene scene(const std::string& contact, const std::string& extra = "") {
  return load_scene_text(R"({
    "particles": {"list": [{"position": [0, 1], "radius": 0.1}]},
    "geometry": {"walls": [{"name": "floor", "points": [[-5, 0], [5, 0]], "element_length": 10}]},
    "contact": )" + contact + extra + R"(,
    "time": {"dt": 1e-4, "end": 1}})",
                         "terms.json");
}

const std::string kMixed = R"({
    "particle_particle": {"kn": 1e6, "ks": 5e5, "mu": 0.5, "eta_n": 400, "eta_s": 30},
    "particle_wall": {"kn": 2e6, "ks": 1e6, "mu": 0.3, "restitution": 0.5}})";

TEST(ModelTerms, LawsAreTheScenesClasses) {
  const ModelTerms t = ModelTerms::from_scene(scene(kMixed, R"(, "gravity": [1, -9])"));
  EXPECT_EQ(t.particle_particle.law.kn, 1e6);
  EXPECT_EQ(t.particle_particle.law.ks, 5e5);
  EXPECT_EQ(t.particle_particle.law.mu, 0.5);
  EXPECT_FALSE(t.particle_particle.from_restitution);
  EXPECT_EQ(t.particle_particle.eta_n, 400.0);
  EXPECT_EQ(t.particle_particle.eta_s, 30.0);
  EXPECT_EQ(t.particle_wall.law.kn, 2e6);
  EXPECT_EQ(t.particle_wall.law.mu, 0.3);
  EXPECT_TRUE(t.particle_wall.from_restitution);
  EXPECT_NEAR(t.particle_wall.zeta, 0.2154537619662468, 1e-15);  // e = 0.5
  EXPECT_EQ(t.gravity.x, 1.0);
  EXPECT_EQ(t.gravity.y, -9.0);
  EXPECT_EQ(t.dt, 1e-4);
  EXPECT_FALSE(t.water.has_value());
  EXPECT_FALSE(t.damping.has_value());
  EXPECT_EQ(t.half_drag_factor(0.2), 0.0);  // dry: no drag at all
}

TEST(ModelTerms, DragClassIsTheFirstWhoseBoundExceedsTheRadius) {
  const ModelTerms t = ModelTerms::from_scene(scene(kMixed, R"(, "water": {"density": 1000,
      "drag_coefficients": [{"below_radius": 0.1, "cd": 2.0}, {"below_radius": 0.3, "cd": 1.2}, {"cd": 0.8}]})"));
  ASSERT_TRUE(t.water.has_value());
  EXPECT_EQ(t.drag_coefficient(0.05), 2.0);
  EXPECT_EQ(t.drag_coefficient(0.1), 1.2);  // "below": the bound itself belongs to the next class
  EXPECT_EQ(t.drag_coefficient(0.2999), 1.2);
  EXPECT_EQ(t.drag_coefficient(0.3), 0.8);
  EXPECT_EQ(t.drag_coefficient(50.0), 0.8);
  // CD a rho_w / 2 with a = 2r: 2.0 * 0.1 * 1000 / 2 = 100 for r = 0.05; 0.8 * 1.0 * 1000 / 2 = 400 for r = 0.5.
  EXPECT_NEAR(t.half_drag_factor(0.05), 100.0, 1e-12);
  EXPECT_NEAR(t.half_drag_factor(0.5), 400.0, 1e-12);
  EXPECT_NEAR(t.half_drag_factor(0.2), 0.5 * 1.2 * 0.4 * 1000.0, 1e-12);
}

TEST(StepLimit, UndampedIsTwiceRootOfMassOverStiffness) {
  const std::string undamped = R"({
    "particle_particle": {"kn": 1e6, "ks": 5e5, "mu": 0.5, "eta_n": 0, "eta_s": 0},
    "particle_wall": {"kn": 2e6, "ks": 1e6, "mu": 0.3, "eta_n": 0, "eta_s": 0}})";
  const StepLimit l = step_limit(ModelTerms::from_scene(scene(undamped)), 2.0);
  EXPECT_EQ(l.m_min, 2.0);
  EXPECT_EQ(l.k_max, 2e6);  // the stiffest spring of either class
  EXPECT_EQ(l.zeta_max, 0.0);
  EXPECT_NEAR(l.critical, 2e-3, 1e-15);  // 2 sqrt(2 / 2e6)
  EXPECT_EQ(l.safe_fraction, 0.2);
  EXPECT_NEAR(l.allowed(), 4e-4, 1e-16);
  // A tangential spring stiffer than every normal one is the stiffest: 2 sqrt(2 / 8e6) = 1e-3.
  const std::string stiff_shear = R"({
    "particle_particle": {"kn": 1e6, "ks": 8e6, "mu": 0.5, "eta_n": 0, "eta_s": 0},
    "particle_wall": {"kn": 2e6, "ks": 1e6, "mu": 0.3, "eta_n": 0, "eta_s": 0}})";
  EXPECT_NEAR(step_limit(ModelTerms::from_scene(scene(stiff_shear)), 2.0).critical, 1e-3, 1e-15);
}

TEST(StepLimit, DampingLowersItByTheCentralDifferenceFactor) {
  // particle-particle: eta_n = 400 on kn = 1e6 at m = 2 kg is zeta = 400 / (2 sqrt(2e6)) = 0.1414;
  // particle-wall: e = 0.5, zeta = 0.2155, the larger. critical = 2e-3 (sqrt(1 + z^2) - z) = 1.61499e-3.
  const StepLimit l = step_limit(ModelTerms::from_scene(scene(kMixed)), 2.0);
  EXPECT_NEAR(l.zeta_max, 0.2154537619662468, 1e-15);
  EXPECT_NEAR(l.critical, 0.0016149862402159857, 1e-15);
  // The same under either scheme (model_terms.cpp says why).
  const std::string lagged = R"(, "integration": {"scheme": "lagged"})";
  EXPECT_EQ(step_limit(ModelTerms::from_scene(scene(kMixed, lagged)), 2.0).critical, l.critical);
  // A heavier dashpot on the particle-particle class takes over: eta_n = 2000, zeta = 1/sqrt(2),
  // critical = 2e-3 (sqrt(3/2) - 1/sqrt(2)) = 1.035276e-3.
  const std::string heavy = R"({
    "particle_particle": {"kn": 1e6, "ks": 5e5, "mu": 0.5, "eta_n": 2000, "eta_s": 0},
    "particle_wall": {"kn": 2e6, "ks": 1e6, "mu": 0.3, "restitution": 0.5}})";
  const StepLimit h = step_limit(ModelTerms::from_scene(scene(heavy)), 2.0);
  EXPECT_NEAR(h.zeta_max, 1.0 / std::sqrt(2.0), 1e-15);
  EXPECT_NEAR(h.critical, 0.001035276180410083, 1e-15);
  // The damping ratio of a dashpot falls with the mass it acts on: at m_min = 8 kg, 2000 / (2 sqrt(8e6)).
  EXPECT_NEAR(step_limit(ModelTerms::from_scene(scene(heavy)), 8.0).zeta_max, 1.0 / std::sqrt(8.0), 1e-15);
}

// Largest |y - y_eq| over steps [40, 60) of a disk resting on the floor, started 10 nm above its
// equilibrium, with dt = factor * the critical step of its own mass.
double late_amplitude(double factor, const char* scheme) {
  Scene s = scene(R"({
    "particle_particle": {"kn": 1e6, "ks": 5e5, "mu": 0.5, "restitution": 0.5},
    "particle_wall": {"kn": 1e6, "ks": 5e5, "mu": 0.5, "restitution": 0.5}})",
                  std::string(R"(, "integration": {"scheme": ")") + scheme + "\"}");
  ParticleState state = initial_state(s);
  const double m = state.mass[0], r = state.radius[0];
  const StepLimit limit = step_limit(ModelTerms::from_scene(s), m);
  s.time.dt = factor * limit.critical;
  const double y_eq = r - m * 9.81 / 1e6;  // static overlap m g / kn
  constexpr double kA0 = 1e-8;
  state.y[0] = y_eq + kA0;
  auto sim = make_simulation(s, state);
  double late = 0.0;
  for (int k = 0; k < 60; ++k) {
    sim->step();
    if (k >= 40) late = std::max(late, std::abs(sim->state().y[0] - y_eq));
  }
  return late / kA0;
}

TEST(StepLimit, IsTheEnginesStabilityLimitForADampedContactUnderTheLaggedScheme) {
  // The central-difference eigenvalues at zeta = 0.2155: modulus 0.57 per step at 0.97 of the limit
  // (decay), 1.17 per step at 1.02 (growth by ~500 in 40 steps). The amplitude (10 nm against a static
  // overlap of 0.77 mm) stays far inside the linear range, so the no-tension clip never acts.
  EXPECT_LT(late_amplitude(0.97, "lagged"), 1e-3);
  EXPECT_LT(late_amplitude(0.995, "lagged"), 1.0);
  EXPECT_GT(late_amplitude(1.02, "lagged"), 100.0);
}

TEST(StepLimit, ALoneContactIsStableUpToTheUndampedLimitUnderTheSemiImplicitScheme) {
  // The semi-implicit scheme takes the lone contact's dashpot at the mean of v(t -+ dt/2):
  //   (1 + zeta h) L^2 + (h^2 - 2) L + (1 - zeta h) = 0,  h = w dt,
  // whose roots leave the unit circle through -1 at h = 2 whatever zeta: 1.241 of the damped (lagged) limit at
  // zeta = 0.2155. Largest root modulus: 0.64 per step at 1.2 of the damped limit (2e-10 over 50 steps),
  // 1.15 at 1.26 (1e3 over 50 steps). The refusal keeps the damped limit (model_terms.cpp says why).
  EXPECT_LT(late_amplitude(1.2, "semi_implicit"), 1e-3);
  EXPECT_GT(late_amplitude(1.26, "semi_implicit"), 100.0);
  // Beyond the damped limit the lagged scheme grows (the test above), the semi-implicit one does not.
  EXPECT_GT(late_amplitude(1.2, "lagged"), 1e3);
}

// ---- materials (MaterialLaws) ------------------------------------------------------------------------

// One disk over a floor, with the contact block `contact`.
Scene laws_scene(const std::string& contact) {
  return load_scene_text(R"({
    "particles": {"list": [{"position": [0, 1], "radius": 0.1}]},
    "geometry": {"walls": [{"name": "floor", "points": [[-5, 0], [5, 0]], "element_length": 10}]},
    "contact": )" + contact + R"(,
    "time": {"dt": 1e-5, "end": 1}})",
                         "laws.json");
}

const std::string kDefaults = R"("particle_particle": {"kn": 1e6, "ks": 5e5, "mu": 0.5, "eta_n": 400, "eta_s": 30},
    "particle_wall": {"kn": 2e6, "ks": 1e6, "mu": 0.3, "restitution": 0.5})";

TEST(MaterialLaws, ASceneWithoutPairsHasOnlyItsClasses) {
  const ModelTerms t = ModelTerms::from_scene(laws_scene("{" + kDefaults + R"(, "materials": ["rock"]})"));
  EXPECT_FALSE(t.has_pairs());
  EXPECT_TRUE(t.materials.particle_particle.empty());
  EXPECT_TRUE(t.pairs.empty());
  EXPECT_EQ(&t.pair_law(0, 0), &t.particle_particle);
  EXPECT_EQ(&t.wall_law(0, 0), &t.particle_wall);
  EXPECT_FALSE(t.particle_rolling);
  EXPECT_FALSE(t.wall_rolling);
}

TEST(MaterialLaws, APairActsWhereItJoinsItsMaterialsInEitherOrderAndTheDefaultsElsewhere) {
  const ModelTerms t = ModelTerms::from_scene(laws_scene("{" + kDefaults + R"(, "materials": ["rubber", "rock", "ice"],
      "pairs": [{"materials": ["rubber", "rock"], "kn": 3e6, "ks": 1e6, "mu": 0.9, "restitution": 0.8},
                {"materials": ["ice", "ice"], "kn": 4e6, "ks": 1e6, "mu": 0.05, "eta_n": 10, "eta_s": 5,
                 "rolling_resistance": 0.1}]})"));
  ASSERT_TRUE(t.has_pairs());
  ASSERT_EQ(t.materials.rows, 4u);  // none, rubber, rock, ice
  const MaterialRow none = 0, rubber = 1, rock = 2, ice = 3;
  for (const InteractionLaw* l : {&t.pair_law(rubber, rock), &t.pair_law(rock, rubber), &t.wall_law(rubber, rock),
                                  &t.wall_law(rock, rubber)}) {
    EXPECT_EQ(l->law.kn, 3e6);
    EXPECT_EQ(l->law.mu, 0.9);
    EXPECT_TRUE(l->from_restitution);
  }
  EXPECT_EQ(t.pair_law(ice, ice).law.kn, 4e6);
  EXPECT_EQ(t.pair_law(ice, ice).eta_n, 10.0);
  EXPECT_EQ(t.wall_law(ice, ice).law.mu_r, 0.1);
  // No pair: the default class of the contact's kind, a disk without a material included.
  const std::pair<MaterialRow, MaterialRow> unpaired[] = {{rubber, rubber}, {rubber, ice}, {none, rock}, {rock, none},
                                                          {none, none}};
  for (const auto& [a, b] : unpaired) {
    EXPECT_EQ(t.pair_law(a, b).law.kn, 1e6) << int(a) << "-" << int(b);
    EXPECT_EQ(t.wall_law(a, b).law.kn, 2e6) << int(a) << "-" << int(b);
  }
  EXPECT_TRUE(t.particle_rolling);  // the ice pair's, in both loops
  EXPECT_TRUE(t.wall_rolling);
}

TEST(MaterialLaws, TheStepLimitIsTheStiffestAndMostDampedOfEveryLaw) {
  // Undamped defaults: 2 sqrt(m / 2e6). A pair of Ks 8e6 halves it; its damping lowers it further.
  const std::string undamped = R"("particle_particle": {"kn": 1e6, "ks": 5e5, "mu": 0.5, "eta_n": 0, "eta_s": 0},
      "particle_wall": {"kn": 2e6, "ks": 1e6, "mu": 0.3, "eta_n": 0, "eta_s": 0}, "materials": ["a", "b"])";
  EXPECT_NEAR(step_limit(ModelTerms::from_scene(laws_scene("{" + undamped + "}")), 2.0).critical, 2e-3, 1e-15);
  const StepLimit l = step_limit(ModelTerms::from_scene(laws_scene("{" + undamped + R"(, "pairs": [
      {"materials": ["a", "b"], "kn": 1e6, "ks": 8e6, "mu": 0.5, "eta_n": 0, "eta_s": 0}]})")), 2.0);
  EXPECT_EQ(l.k_max, 8e6);
  EXPECT_NEAR(l.critical, 1e-3, 1e-15);  // 2 sqrt(2 / 8e6)
  const StepLimit d = step_limit(ModelTerms::from_scene(laws_scene("{" + undamped + R"(, "pairs": [
      {"materials": ["a", "a"], "kn": 1e6, "ks": 5e5, "mu": 0.5, "restitution": 0.5}]})")), 2.0);
  EXPECT_NEAR(d.zeta_max, 0.2154537619662468, 1e-15);  // e = 0.5
  EXPECT_NEAR(d.critical, 2e-3 * (std::sqrt(1.0 + d.zeta_max * d.zeta_max) - d.zeta_max), 1e-15);
}

// 82 disks poured into a box with water, rolling resistance and a wall probe, once with no materials and once
// with every disk and wall given one and pairs whose laws are the defaults: the look-up path must reproduce the
// class path bit for bit, forces, histories and energy ledger alike.
std::string box(const std::string& materials, const std::string& pairs, const std::string& disks,
                const std::string& walls) {
  const std::string pp = R"({"kn": 2e6, "ks": 7e5, "mu": 0.4, "eta_n": 300, "eta_s": 100, "rolling_resistance": 0.05})";
  const std::string pw = R"({"kn": 3e6, "ks": 1e6, "mu": 0.6, "restitution": 0.3})";
  return R"({
    "particles": {"generator": {"region": {"min": [0.1, 0.1], "max": [3.9, 5]}, "count": 80, "median_radius": 0.15,
                  "sigma": 0.2, "min_radius": 0.1, "max_radius": 0.2, "seed": 7, "velocity": [1, 0], )" + disks + R"(
                  "boulders": {"count": 2, "radius": 0.3}}},
    "geometry": {"walls": [{"name": "box", "points": [[0, 6], [0, 0], [4, 0], [4, 6]], "element_length": 0.5,
                            "solid_side": "right", )" + walls + R"( "record_forces": true}]},
    "contact": {"particle_particle": )" + pp + R"(, "particle_wall": )" + pw + materials +
         (pairs.empty() ? "" : R"(, "pairs": [{"materials": ["sand", "sand"], )" + pp.substr(1) + R"(,
                                              {"materials": ["sand", "steel"], )" + pw.substr(1) + "]") + R"(},
    "water": {"density": 1000, "drag_coefficients": [{"cd": 0.7}], "gap": 0.01},
    "time": {"dt": 1e-4, "end": 1}})";
}

TEST(MaterialLaws, PairsEqualToTheDefaultsGiveTheSameStateBitForBit) {
  const Scene plain = load_scene_text(box("", "", "", ""), "plain.json");
  const Scene tagged = load_scene_text(box(R"(, "materials": ["sand", "steel"])", "pairs", R"("material": "sand",)",
                                           R"("material": "steel",)"),
                                       "tagged.json");
  ASSERT_FALSE(ModelTerms::from_scene(plain).has_pairs());
  ASSERT_TRUE(ModelTerms::from_scene(tagged).has_pairs());
  auto a = make_simulation(plain, initial_state(plain));
  auto b = make_simulation(tagged, initial_state(tagged));
  a->begin_ledger();
  b->begin_ledger();
  for (int k = 0; k < 10000; ++k) {
    a->step();
    b->step();
  }
  const ParticleState &sa = a->state(), &sb = b->state();
  EXPECT_EQ(sa.x, sb.x);
  EXPECT_EQ(sa.y, sb.y);
  EXPECT_EQ(sa.vx, sb.vx);
  EXPECT_EQ(sa.vy, sb.vy);
  EXPECT_EQ(sa.omega, sb.omega);
  EXPECT_EQ(a->segment_force_x(), b->segment_force_x());
  const EnergyLedger la = a->ledger(), lb = b->ledger();
  EXPECT_EQ(la.friction, lb.friction);
  EXPECT_EQ(la.normal_damping, lb.normal_damping);
  EXPECT_EQ(la.rolling_resistance, lb.rolling_resistance);
  EXPECT_EQ(la.drag, lb.drag);
  EXPECT_EQ(a->measure_contacts().elastic_energy, b->measure_contacts().elastic_energy);
  EXPECT_GT(a->measure_contacts().touching, 40);  // the pour has landed in a heap: contacts were exercised
  EXPECT_GT(la.rolling_resistance, 0.0);
}

}  // namespace
}  // namespace debrisbox
