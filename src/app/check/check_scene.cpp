#include "app/check/check_scene.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>

#include "app/chain/scene_plan.h"
#include "app/exit_status.h"
#include "app/verify/analytic/analytic_cases.h"
#include "app/verify/verify_advice.h"
#include "common/format.h"
#include "common/scene_error.h"
#include "io/atomic_file.h"
#include "model/wall_segments.h"
#include "scene/list_overlap.h"

namespace debrisbox {

namespace {

// The development machine's measured throughput for a dense granular flow (docs/performance.md), used
// only to turn the cost into a rough wall-time estimate.
constexpr double kNominalParticleStepsPerSecond = 5e6;

// Warning thresholds (docs/scene-format.md, "What check warns about").
// The explicit drag term k v|v| changes a pair's relative velocity by the fraction k v dt / m_eff in one step:
// near 1 it reverses the motion it damps (the explicit update overshoots), so warn well before, at 0.1.
constexpr double kMaxDragStepFraction = 0.1;
// Largest / smallest radius: the step is set by the smallest disk and the broad phase slows with the size mix.
constexpr double kMaxSizeRatio = 10.0;

// A law with the dashpots it gives: `m_lo` .. `m_hi` are the effective masses of the contacts it may act in.
void print_class(const std::string& name, const InteractionClass& c, double m_lo, double m_hi) {
  std::printf("  %-18s Kn %.4g N/m, Ks %.4g N/m, mu %.4g, ", name.c_str(), c.kn, c.ks, c.mu);
  if (c.rolling_resistance > 0.0) std::printf("rolling resistance mu_r %.4g, ", c.rolling_resistance);
  if (c.damping == InteractionClass::Damping::coefficients) {
    std::printf("eta_n %.4g N s/m, eta_s %.4g N s/m (given)\n", c.eta_n, c.eta_s);
    return;
  }
  const double l = std::log(c.restitution);
  const double zeta = -l / std::sqrt(M_PI * M_PI + l * l);
  std::printf("restitution %.4g -> damping ratio %.4g, eta_n %.4g .. %.4g N s/m per contact\n", c.restitution, zeta,
              2 * zeta * std::sqrt(m_lo * c.kn), 2 * zeta * std::sqrt(m_hi * c.kn));
}

}  // namespace

namespace {

// Sizes and masses of the mobile particles.
struct ParticleRanges {
  std::size_t fixed = 0;
  double r_lo = std::numeric_limits<double>::infinity(), r_hi = 0.0;
  double m_lo = std::numeric_limits<double>::infinity(), m_hi = 0.0, m_total = 0.0;
};

ParticleRanges particle_ranges(const ParticleState& p, double density) {
  ParticleRanges r;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.fixed[i]) {
      ++r.fixed;
      continue;
    }
    const double m = density * M_PI * p.radius[i] * p.radius[i];
    r.r_lo = std::min(r.r_lo, p.radius[i]);
    r.r_hi = std::max(r.r_hi, p.radius[i]);
    r.m_lo = std::min(r.m_lo, m);
    r.m_hi = std::max(r.m_hi, m);
    r.m_total += m;
  }
  return r;
}

// The default classes, then the scene's materials (what carries each) and the law of each pair of them.
// Effective masses: a pair m1 m2 / (m1 + m2), from half the lightest disk's mass; against a wall, the disk's own.
void print_laws(const ScenePlan& plan, const ParticleRanges& r) {
  const Scene& s = plan.scene();
  std::printf("interaction classes%s:\n", s.pairs.empty() ? "" : " (the defaults)");
  print_class("particle-particle", s.particle_particle, 0.5 * r.m_lo, 0.5 * r.m_hi);
  print_class("particle-wall", s.particle_wall, r.m_lo, r.m_hi);
  if (s.materials.empty()) return;
  std::printf("materials:");
  for (std::size_t k = 0; k < s.materials.size(); ++k) {
    const auto row = static_cast<MaterialRow>(k + 1);
    const auto disks = std::count(plan.materials.back().begin(), plan.materials.back().end(), row);
    std::printf("%s %s (%td disk%s", k ? "," : "", s.materials[k].c_str(), disks, disks == 1 ? "" : "s");
    for (const Wall& w : s.walls) {
      if (w.material == row) std::printf(", wall \"%s\"", w.name.c_str());
    }
    std::printf(")");
  }
  std::printf("\n");
  if (s.pairs.empty()) {
    std::printf("no pairs: every contact takes its default class\n");
    return;
  }
  std::printf("pairs (each in place of the default class for the contacts it joins: disk-disk, and a disk of one "
              "material on a wall of the other):\n");
  for (const MaterialPair& p : s.pairs) {
    print_class(s.materials[p.a - 1] + " - " + s.materials[p.b - 1], p.law, 0.5 * r.m_lo, r.m_hi);
  }
}

void print_chain(const ScenePlan& plan) {
  if (plan.chain.size() < 2) return;
  std::printf("starts from:");
  for (std::size_t k = plan.chain.size() - 1; k-- > 0;) {
    const StartFrom& st = *plan.chain[k + 1].start;
    if (st.at_end) std::printf(" %s at its end", plan.chain[k].file.c_str());
    else std::printf(" %s at %.4g s", plan.chain[k].file.c_str(), st.at);
    if (st.clock) std::printf(" (clock set to %.4g s)", *st.clock);
    std::printf("%s", k ? " <-" : "");
  }
  std::printf("\n");
}

// Water drag, global damping, wall probes, the stop condition, the analyses, a demo's lesson.
void print_terms(const Scene& s) {
  bool probes = false;
  for (const Wall& w : s.walls) probes = probes || w.record_forces;
  std::printf("model terms: water drag %s", s.water ? "on" : "off");
  if (s.water) {
    std::printf(" (rho_w %.4g kg/m^3, gap %.4g m, CD", s.water->density, s.water->gap);
    for (const DragClass& c : s.water->drag) {
      if (std::isinf(c.below_radius)) std::printf(" %.3g otherwise", c.cd);
      else std::printf(" %.3g below %.3g m,", c.cd, c.below_radius);
    }
    std::printf(")");
  }
  std::printf(", global damping %s", s.damping ? "on" : "off");
  if (s.damping && s.damping->mass_proportional) {
    std::printf(" (Cundall's mass-proportional form: Ci = %.4g /s m_i, Di = %.4g /s I_i)", s.damping->translational,
                s.damping->rotational);
  } else if (s.damping) {
    std::printf(" (Ci %.4g N s/m, Di %.4g N m s)", s.damping->translational, s.damping->rotational);
  }
  std::printf(", wall probes %s", probes ? "on" : "off");
  if (s.stop) {
    std::printf(", stop when kinetic energy < %.4g J/m per particle after %.4g s", s.stop->kinetic_energy_per_particle,
                s.stop->after);
  }
  std::printf("\n");
  if (s.analysis) {
    std::printf("analysis: bed \"%s\", flow direction (%.4g, %.4g), %zu profile times, %zu field times%s\n",
                s.analysis->bed.c_str(), s.analysis->flow_direction.x, s.analysis->flow_direction.y,
                s.analysis->profile_times.size(), s.analysis->field_times.size(),
                s.analysis->plain_start ? ", head sample on the plain" : "");
  }
  if (s.lesson) {
    std::printf("lesson: %s\n  measured by %s %s, page %s\n", s.lesson->question.c_str(), s.lesson->measure.c_str(),
                s.lesson->parameters.dump().c_str(), s.lesson->page.c_str());
  }
}

// What the run will write besides summary.json and its final checkpoint.
void print_outputs(const Scene& s) {
  std::printf("outputs: series.csv %s, %zu scheduled checkpoints", s.output.series ? "on" : "off",
              s.output.checkpoints.size());
  if (s.output.frames) std::printf(", frames at %.4g fps%s", s.output.frames->fps, s.output.frames->video ? " and video" : "");
  if (s.output.vtk) {
    const double t0 = s.start ? (s.start->clock ? *s.start->clock : s.start->at) : 0.0;
    const double every = std::max(1.0, std::round(s.output.vtk->interval / s.time.dt));  // steps, as the run
    const double times = std::floor(std::round((s.time.end - t0) / s.time.dt) / every) + 1.0;
    std::printf(", vtk/run.pvd every %.4g s (%.0f times: disks%s%s)", every * s.time.dt, times,
                s.walls.empty() ? "" : ", walls", s.output.vtk->contacts ? ", contacts" : "");
  }
  std::printf("\n");
}

// The step against its limit, and what the run will cost.
void print_time_and_cost(const Scene& s, const StepLimit& lim, std::size_t particles) {
  std::printf("time step: dt %.4g s, critical %.4g s (2 sqrt(m_min/K_max) (sqrt(1 + z^2) - z), m_min %.4g kg, K_max "
              "%.4g N/m, damping ratio z %.3g), ratio %.4f, allowed up to %.2f x critical; velocity at the step: %s\n",
              s.time.dt, lim.critical, lim.m_min, lim.k_max, lim.zeta_max, s.time.dt / lim.critical, lim.safe_fraction,
              scheme_name(s.integration.scheme).c_str());
  const double t0 = s.start ? (s.start->clock ? *s.start->clock : s.start->at) : 0.0;
  const double steps = std::round((s.time.end - t0) / s.time.dt);
  const double cost = steps * static_cast<double>(particles);
  std::printf("run: t = %.4g .. %.4g s, %.0f steps, output every %.4g s\n", t0, s.time.end, steps,
              s.time.output_interval);
  std::printf("estimated cost: %.4g particle-steps (about %.0f s at %.0f M particle-steps/s)\n", cost,
              cost / kNominalParticleStepsPerSecond, kNominalParticleStepsPerSecond / 1e6);
}

// What the analytic cases of `debrisbox verify` (src/app/verify/analytic/analytic_cases.h) give at the scene's own
// Δt/Δt_c and scheme: the error each dissipative quantity
// carries against its closed form (the cases use the paper's springs; a scene's restitution between theirs errs
// between theirs). Milliseconds to a second: they run here.
void print_expected_error(const Scene& s, const StepLimit& lim) {
  const double ratio = s.time.dt / lim.critical;
  std::vector<AnalyticResult> results;
  try {
    results = run_analytic_at(ratio, s.integration.scheme);
  } catch (const std::invalid_argument&) {
    std::printf("analytic error at dt/dt_c = %.4g: beyond the analytic cases (0 < dt/dt_c <= 1)\n", ratio);
    return;
  }
  std::printf("analytic error expected at dt/dt_c = %.4g under the %s scheme (debrisbox verify's cases against their "
              "closed forms):\n",
              ratio, scheme_name(s.integration.scheme).c_str());
  double exact = 0.0;
  for (const AnalyticResult& a : results) {
    if (a.expected_order == 0) {
      exact = std::max(exact, a.error);
      continue;
    }
    std::printf("  %-48s %.2g\n", a.quantity.c_str(), a.error);
  }
  std::printf("  the constant-force phases (rolling, sliding, stacks: exact at any dt) %.1g\n", exact);
}

// ---- hazards a user can see before running: figures, then warnings ----

// The largest speed a disk plausibly reaches: the largest initial speed plus the free-fall speed sqrt(2 g h)
// over the height h from the highest mobile disk down to the lowest point of the domain along gravity (a disk
// falling further has left the domain). An upper estimate: the speed of a disk falling freely from its start.
struct PlausibleSpeed {
  double initial = 0.0;      // m/s
  double fall_height = 0.0;  // m
  double fall = 0.0;         // m/s
  double total() const { return initial + fall; }
};

PlausibleSpeed plausible_speed(const Scene& s, const ParticleState& p, const Domain& d) {
  PlausibleSpeed v;
  const double g = std::hypot(s.gravity.x, s.gravity.y);
  // Height along -gravity; the domain's lowest corner along gravity.
  const auto up = [&](double x, double y) { return g > 0.0 ? -(x * s.gravity.x + y * s.gravity.y) / g : 0.0; };
  double top = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!p.mobile(i)) continue;
    v.initial = std::max(v.initial, std::hypot(p.vx[i], p.vy[i]));
    top = std::max(top, up(p.x[i], p.y[i]));
  }
  const double bottom = std::min({up(d.min.x, d.min.y), up(d.min.x, d.max.y), up(d.max.x, d.min.y), up(d.max.x, d.max.y)});
  v.fall_height = std::max(0.0, top - bottom);
  v.fall = std::sqrt(2.0 * g * v.fall_height);
  return v;
}

// The softest law of a disk-wall contact: the default particle-wall class, or a pair naming a material a wall
// carries. Its JSON path is what the wall-impact warning says to raise.
struct WallLaw {
  double kn = 0.0;  // N/m
  std::string path;
};

WallLaw softest_wall_law(const Scene& s) {
  WallLaw soft{s.particle_wall.kn, "/contact/particle_wall/kn"};
  const auto on_a_wall = [&](MaterialRow m) {
    return std::any_of(s.walls.begin(), s.walls.end(), [m](const Wall& w) { return w.material == m; });
  };
  for (std::size_t k = 0; k < s.pairs.size(); ++k) {
    const MaterialPair& p = s.pairs[k];
    if (p.law.kn < soft.kn && (on_a_wall(p.a) || on_a_wall(p.b))) soft = {p.law.kn, "/contact/pairs/" + std::to_string(k) + "/kn"};
  }
  return soft;
}

// The fastest impact on a wall that a disk of radius r stops within the watchdog's overlap limit: undamped,
// (1/2) m v^2 = (1/2) Kn (limit r)^2, so v = (limit r) sqrt(Kn / m); the same for every r, since m ~ r^2.
double wall_stop_speed(const Scene& s, double r) {
  const double m = s.density * M_PI * r * r;
  return s.watchdog.max_overlap_ratio * r * std::sqrt(softest_wall_law(s).kn / m);
}

// k v dt / m_eff for the two smallest disks (m_eff = m/2, the lightest pair) at speed v, k = CD (2r) rho_w / 2.
struct DragStep {
  double k = 0.0;          // kg/m^2
  double m_eff = 0.0;      // kg/m
  double fraction = 0.0;
};

DragStep drag_step(const Scene& s, double r, double v) {
  DragStep d;
  d.k = ModelTerms::from_scene(s).half_drag_factor(r);
  d.m_eff = 0.5 * s.density * M_PI * r * r;
  d.fraction = d.k * v * s.time.dt / d.m_eff;
  return d;
}

void print_speeds(const Scene& s, const PlausibleSpeed& v, double r_lo) {
  std::printf("plausible speed: %.4g m/s (largest initial %.4g m/s + free fall sqrt(2 g h) %.4g m/s over h = %.4g m, "
              "from the highest disk to the domain's lowest point along gravity)\n",
              v.total(), v.initial, v.fall, v.fall_height);
  if (!std::isfinite(r_lo)) return;  // no mobile disk: nothing to drag or to stop
  if (s.water) {
    const DragStep d = drag_step(s, r_lo, v.total());
    std::printf("water drag: k v dt / m_eff %.3g for the two smallest disks at that speed (k = CD (2r) rho_w / 2 = %.4g "
                "kg/m^2, m_eff %.4g kg/m; warning above %.3g)\n",
                d.fraction, d.k, d.m_eff, kMaxDragStepFraction);
  }
  if (s.walls.empty()) return;
  std::printf("wall impact: a disk hitting a wall stops within the overlap limit (%.3g of its radius) up to %.4g m/s "
              "(undamped estimate (limit r) sqrt(Kn/m) with the particle-wall Kn, the same for every radius)\n",
              s.watchdog.max_overlap_ratio, wall_stop_speed(s, r_lo));
}

// The root scene's listed disks with particles.overlaps "accept": how much they overlap at the start.
std::optional<ListOverlaps> initial_overlaps(const ScenePlan& plan) {
  const Scene& root = plan.chain.front();
  if (root.particles.overlaps != OverlapPolicy::accept) return std::nullopt;
  return list_overlaps(root.particles.list);
}

double initial_elastic_energy(const ScenePlan& plan, const ListOverlaps& o) {
  return 0.5 * plan.chain.front().particle_particle.kn * o.overlap_squared_sum;
}

std::string overlap_pair(const ScenePlan& plan, const ListOverlaps& o) {
  const ParticleSource& p = plan.chain.front().particles;
  return p.listed_disk(o.largest->k) + " and " + p.listed_disk(o.largest->j);
}

void print_overlaps(const ScenePlan& plan, const std::optional<ListOverlaps>& o) {
  if (!o) return;
  std::printf("initial overlaps (particles.overlaps \"accept\"%s): %zu pairs", plan.chain.size() > 1 ? ", root scene" : "",
              o->pairs);
  if (o->largest) {
    std::printf(", largest %.4g of the smaller radius (%s, %.4g m)", o->largest_ratio, overlap_pair(plan, *o).c_str(),
                o->largest->overlap);
  }
  std::printf(", initial elastic energy sum Kn delta^2/2 = %.4g J/m\n", initial_elastic_energy(plan, *o));
}

std::optional<std::string> drag_warning(const Scene& s, const ParticleRanges& r, const PlausibleSpeed& v) {
  if (!s.water || !(v.total() > 0.0)) return std::nullopt;
  const DragStep d = drag_step(s, r.r_lo, v.total());
  if (!(d.fraction > kMaxDragStepFraction)) return std::nullopt;
  const double dt = kMaxDragStepFraction * d.m_eff / (d.k * v.total());
  return "water drag: at the plausible speed " + format_double(v.total(), "%.4g") + " m/s the explicit drag term changes " +
         "the relative velocity of the two smallest disks (r " + format_double(r.r_lo, "%.4g") + " m, k = CD (2r) rho_w / 2 = " +
         format_double(d.k, "%.4g") + " kg/m^2, m_eff " + format_double(d.m_eff, "%.4g") + " kg/m) by k v dt / m_eff = " +
         format_double(d.fraction, "%.3g") + " of itself in one step (above " + format_double(kMaxDragStepFraction, "%.3g") +
         "): reduce /time/dt to " + format_double(dt, "%.3g") + " s or less, or raise the smallest radius";
}

std::optional<std::string> impact_warning(const Scene& s, const ParticleRanges& r, const PlausibleSpeed& v) {
  if (s.walls.empty()) return std::nullopt;
  const double stop = wall_stop_speed(s, r.r_lo);
  if (!(v.total() > stop)) return std::nullopt;
  const double m = s.density * M_PI * r.r_lo * r.r_lo;
  const double kn = m * std::pow(v.total() / (s.watchdog.max_overlap_ratio * r.r_lo), 2);
  return "wall impact: the plausible speed " + format_double(v.total(), "%.4g") + " m/s is above " +
         format_double(stop, "%.4g") + " m/s, the fastest impact on a wall that stops within /watchdog/max_overlap_ratio = " +
         format_double(s.watchdog.max_overlap_ratio, "%.3g") + " (undamped estimate): raise " + softest_wall_law(s).path + " to " +
         format_double(kn, "%.3g") + " N/m or more, or expect the watchdog to stop the run at such an impact";
}

std::optional<std::string> size_warning(const ParticleRanges& r) {
  if (!(r.r_hi > kMaxSizeRatio * r.r_lo)) return std::nullopt;
  return "size ratio: the largest disk (r " + format_double(r.r_hi, "%.4g") + " m) is " +
         format_double(r.r_hi / r.r_lo, "%.3g") + " times the smallest (r " + format_double(r.r_lo, "%.4g") +
         " m), above " + format_double(kMaxSizeRatio, "%.3g") + ": the time step is set by the smallest disk and the " +
         "broad phase slows with the size mix; narrow the radii (the generator's min_radius, max_radius, boulders) " +
         "unless the mix is the point";
}

std::optional<std::string> overlap_warning(const ScenePlan& plan, const std::optional<ListOverlaps>& o) {
  if (!o || o->pairs == 0) return std::nullopt;
  return "initial overlaps: " + std::to_string(o->pairs) + " pairs of listed disks overlap, up to " +
         format_double(o->largest_ratio, "%.3g") + " of the smaller radius (" + overlap_pair(plan, *o) + "); their springs " +
         "hold " + format_double(initial_elastic_energy(plan, *o), "%.4g") + " J/m, which the first steps release " +
         "as motion (the watchdog counts it in its total): settle the heap under this scene's contact law first, or " +
         "lower the overlaps, if the start must be at rest";
}

void print_warnings(const ScenePlan& plan, const ParticleRanges& r, const PlausibleSpeed& v,
                    const std::optional<ListOverlaps>& o) {
  const Scene& s = plan.scene();
  for (const auto& w : {drag_warning(s, r, v), impact_warning(s, r, v), size_warning(r), overlap_warning(plan, o)}) {
    if (w) std::printf("warning: %s\n", w->c_str());
  }
}

// The advice of `debrisbox verify` for the scene's family, from DIR/verify.json: printed when it has the family;
// a folder given (`--verify DIR`) without a readable verify.json, or without the family, is said so.
void print_verify_advice(const Scene& s, const std::string& verify_dir) {
  const bool given = !verify_dir.empty();
  const std::filesystem::path file = std::filesystem::path(given ? verify_dir : "out/verify") / "verify.json";
  std::error_code ec;
  if (!std::filesystem::exists(file, ec)) {
    if (given) {
      std::printf("verify: no verify result in %s (debrisbox verify -o %s makes one)\n", file.string().c_str(),
                  verify_dir.c_str());
    }
    return;
  }
  try {
    const VerifyResult r = parse_verify_json(read_file(file), file.string());
    const FamilyAdvice* f = find_family(r, s.name);
    if (!f) {
      if (given) std::printf("verify: %s has no result for the %s family\n", file.string().c_str(), s.name.c_str());
      return;
    }
    for (const std::string& line : advice_lines(r, *f)) std::printf("%s\n", line.c_str());
  } catch (const std::exception& e) {
    std::printf("verify: %s\n", e.what());
  }
}

// Where particles.from_file's disks come from: "  from_file: heap.dump (lammps_dump, 1200 disks, list entries
// 3 .. 1202, content fnv1a64 0123456789abcdef)".
void print_particle_file(const ParticleSource& ps) {
  if (!ps.file) return;
  const ParticleFile& f = *ps.file;
  std::printf("  from_file: %s (%s, %zu disks, list entries %zu .. %zu, content fnv1a64 %s)\n", f.path.c_str(),
              f.format.c_str(), f.lines.size(), f.first, f.first + f.lines.size() - 1, f.content_hash.c_str());
}

}  // namespace

int check_command(const std::string& scene_file, const std::vector<Override>& overrides, const std::string& verify_dir) {
  ScenePlan plan;
  try {
    plan = plan_scene(scene_file, overrides);
  } catch (const SceneError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitBadInput;
  }
  const Scene& s = plan.scene();
  const ParticleState& p = plan.root_state;
  const ParticleRanges r = particle_ranges(p, s.density);
  std::printf("scene %s (%s)\n", s.name.c_str(), s.file.c_str());
  if (!s.description.empty()) std::printf("  %s\n", s.description.c_str());
  print_chain(plan);
  std::printf("particles: %zu (%zu fixed), radius %.4g .. %.4g m, mass %.4g .. %.4g kg/m, total %.4g kg/m\n",
              p.size(), r.fixed, r.r_lo, r.r_hi, r.m_lo, r.m_hi, r.m_total);
  print_particle_file(plan.chain.front().particles);
  std::printf("walls: %zu polylines, %zu elements\n", s.walls.size(), build_wall_segments(s.walls).size());
  print_laws(plan, r);
  print_terms(s);
  print_time_and_cost(s, plan.limits.back(), p.size());
  print_outputs(s);
  print_expected_error(s, plan.limits.back());
  const PlausibleSpeed v = plausible_speed(s, p, scene_domain(s, p));
  print_speeds(s, v, r.r_lo);
  const std::optional<ListOverlaps> overlaps = initial_overlaps(plan);
  print_overlaps(plan, overlaps);
  print_warnings(plan, r, v, overlaps);
  print_verify_advice(s, verify_dir);
  return kExitDone;
}

}  // namespace debrisbox
