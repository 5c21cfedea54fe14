#include "interop/lammps_export.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/format.h"
#include "common/scene_error.h"
#include "interop/lammps_data.h"
#include "interop/lammps_deck.h"
#include "interop/lammps_law.h"
#include "interop/lammps_walls.h"
#include "io/atomic_file.h"
#include "model/scene_domain.h"
#include "version.h"

namespace debrisbox {

namespace fs = std::filesystem;

namespace {

// What LAMMPS cannot express at all: refused before anything is written.
void refuse_terms(const Scene& scene) {
  if (scene.water) {
    throw SceneError(scene.file, "/water",
                     "a dry scene for LAMMPS (pair granular has no counterpart of the water drag between grains, "
                     "paper eqs. 3-4): remove the water block (--set /water=null)",
                     "a water block");
  }
  if (scene.damping) {
    throw SceneError(scene.file, "/damping",
                     "no global damping for LAMMPS (fix viscous damps translation only, and debrisbox's implicit "
                     "update differs): remove the damping block (--set /damping=null)",
                     "a damping block");
  }
  if (scene.stop) {
    throw SceneError(scene.file, "/stop",
                     "a scene that runs to /time/end for LAMMPS (its early stop at rest is not exported): remove the "
                     "stop block (--set /stop=null)",
                     "a stop block");
  }
}

// The law between material rows a and b (walls: particle_wall), with its JSON path.
LammpsLaw law_for(const Scene& scene, MaterialRow a, MaterialRow b, bool wall) {
  if (a > 0 && b > 0) {
    for (std::size_t k = 0; k < scene.pairs.size(); ++k) {
      const MaterialPair& p = scene.pairs[k];
      if ((p.a == a && p.b == b) || (p.a == b && p.b == a)) {
        return lammps_law(p.law, scene.file, "/contact/pairs/" + std::to_string(k));
      }
    }
  }
  return wall ? lammps_law(scene.particle_wall, scene.file, "/contact/particle_wall")
              : lammps_law(scene.particle_particle, scene.file, "/contact/particle_particle");
}

// The box: the domain, grown to hold every atom (wall disks may reach past a domain given in the scene).
Domain deck_box(const Domain& domain, const std::vector<LammpsAtom>& atoms) {
  Domain b = domain;
  for (const LammpsAtom& a : atoms) {
    b.min.x = std::min(b.min.x, a.position.x - a.radius);
    b.min.y = std::min(b.min.y, a.position.y - a.radius);
    b.max.x = std::max(b.max.x, a.position.x + a.radius);
    b.max.y = std::max(b.max.y, a.position.y + a.radius);
  }
  return b;
}

std::vector<LammpsAtom> scene_atoms(const Scene& scene, const ParticleState& s, const LammpsTypes& types) {
  std::vector<LammpsAtom> atoms;
  // debrisbox's velocities are the leapfrog's v(-dt/2); LAMMPS's velocity Verlet starts from v(0) and moves with
  // v(0) + a(0) dt/2. With a(0) = g (a disk not touching at the start) the two step the same positions.
  const double h = 0.5 * scene.time.dt;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (!s.alive[i]) continue;
    LammpsAtom a;
    a.position = {s.x[i], s.y[i]};
    a.radius = s.radius[i];
    if (s.fixed[i]) {
      a.type = types.fixed(s.material[i]);
    } else {
      a.type = types.mobile(s.material[i]);
      a.velocity = {s.vx[i] + h * scene.gravity.x, s.vy[i] + h * scene.gravity.y};
      a.omega = s.omega[i];
    }
    atoms.push_back(a);
  }
  return atoms;
}

// Every pair of types needs coefficients; a pair of which one type holds no disk gets an inert placeholder, so
// that a class no contact uses (particle_wall in a scene without walls) is neither mapped nor refused.
std::vector<std::string> pair_coeffs(const Scene& scene, const LammpsTypes& t, const std::vector<LammpsAtom>& atoms) {
  std::vector<bool> present(static_cast<std::size_t>(t.count()) + 1, false);
  for (const LammpsAtom& a : atoms) present[static_cast<std::size_t>(a.type)] = true;
  std::vector<std::string> out;
  for (int i = 1; i <= t.count(); ++i) {
    for (int j = i; j <= t.count(); ++j) {
      const std::string ij = std::to_string(i) + " " + std::to_string(j) + " ";
      if (!present[static_cast<std::size_t>(i)] || !present[static_cast<std::size_t>(j)]) {
        out.push_back(ij + "hooke 0 0 tangential linear_nohistory 0 0 damping velocity");
        continue;
      }
      const LammpsLaw law = law_for(scene, t.row(i), t.row(j), t.is_wall(i) || t.is_wall(j));
      out.push_back(ij + lammps_law_words(law));
    }
  }
  return out;
}

double min_mobile_radius(const ParticleState& s) {
  double r = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.mobile(i)) r = std::min(r, s.radius[i]);
  }
  if (!std::isfinite(r)) {
    for (std::size_t i = 0; i < s.size(); ++i) r = std::min(r, s.radius[i]);
  }
  return std::isfinite(r) ? r : 1.0;
}

bool any_tangential_dashpot(const Scene& scene) {
  const auto has = [](const InteractionClass& c) {
    return c.mu > 0.0 && (c.damping == InteractionClass::Damping::restitution ? c.restitution < 1.0 : c.eta_s > 0.0);
  };
  bool any = has(scene.particle_particle) || has(scene.particle_wall);
  for (const MaterialPair& p : scene.pairs) any = any || has(p.law);
  return any;
}

std::vector<std::string> law_differences(const Scene& scene) {
  std::vector<std::string> out;
  out.push_back(
      "the tangential relative velocity: LAMMPS takes the spin at the lever r, debrisbox at r - d/2 (the middle of "
      "the overlap d, where both apply the torque): a difference of d/(2r) in the spin's share of it, below 1e-3 "
      "at the overlaps of a settled assembly");
  if (any_tangential_dashpot(scene)) {
    out.push_back(
        "the Coulomb cap with a tangential dashpot: both cap |Ft| = |ks s + eta_s vs| at mu Fn (Fn with its dashpot, "
        "after the no-tension clip), but while slipping LAMMPS keeps the spring at s = -(Ft + eta_s vs)/ks and "
        "debrisbox at s = -Ft/ks (the spring alone carries the cap): they differ by eta_s vs / ks in the spring "
        "when the contact sticks again");
  }
  return out;
}

// The deck's header: what the model is, how its numbers map, and every approximation.
std::vector<std::string> deck_comments(const std::vector<std::string>& approximations) {
  std::vector<std::string> c;
  c.push_back("The same model as debrisbox's: linear spring kn, dashpot eta_n, Fn = max(kn d - eta_n vn, 0)");
  c.push_back("(limit_damping), tangential spring ks and dashpot eta_s capped at mu Fn; disks of unit depth.");
  c.push_back("damping tsuji's number is the e' whose Tsuji alpha(e') is debrisbox's 2 zeta(e) (negative for e "
              "below 0.08: a parameter of LAMMPS's polynomial, not a restitution).");
  c.push_back("Initial velocities are debrisbox's v(-dt/2) + g dt/2: LAMMPS's v(0) for the same leapfrog "
              "positions (exact for a disk not touching at the start).");
  c.push_back(std::string("Approximations (") + (approximations.empty() ? "none" : "each stated") + "):");
  for (const std::string& a : approximations) c.push_back(" - " + a);
  c.push_back("Not exported (outputs only): analyses, frames, wall probes, checkpoints, the watchdog.");
  return c;
}

// One wall/gran/region fix per exact plane and group of mobile disks (one group per material when there are
// materials, each with its pair's law against the wall's material).
void add_plane_fixes(const Scene& scene, const LammpsTypes& types, const std::vector<LammpsPlane>& planes,
                     LammpsDeckSpec& spec) {
  for (const LammpsPlane& p : planes) {
    if (types.rows == 1) {
      spec.planes.push_back({p, "mobile", lammps_law_words(law_for(scene, 0, p.material, true))});
      continue;
    }
    for (std::size_t m = 0; m < types.rows; ++m) {
      const auto row = static_cast<MaterialRow>(m);
      spec.planes.push_back({p, "mobile_" + std::to_string(m), lammps_law_words(law_for(scene, row, p.material, true))});
    }
  }
  if (types.rows > 1) {
    for (std::size_t m = 0; m < types.rows; ++m) {
      spec.material_groups.push_back({"mobile_" + std::to_string(m), {types.mobile(static_cast<MaterialRow>(m))}});
    }
  }
}

}  // namespace

LammpsDeck export_lammps(const Scene& scene, const ParticleState& start, const fs::path& dir) {
  return export_lammps(scene, start, dir, LammpsExportOptions{});
}

LammpsDeck export_lammps(const Scene& scene, const ParticleState& start, const fs::path& dir,
                         const LammpsExportOptions& options) {
  refuse_terms(scene);
  LammpsTypes types;
  types.rows = 1 + scene.materials.size();
  LammpsDeckSpec spec;
  spec.types = types;
  const Domain domain = options.domain ? *options.domain : scene_domain(scene, start);
  const LammpsWalls walls = lammps_walls(scene, start, domain);
  std::vector<LammpsAtom> atoms = scene_atoms(scene, start, types);
  for (const LammpsWallDisk& w : walls.disks) atoms.push_back({w.position, w.radius, {}, 0.0, types.wall(w.material)});
  spec.pair_coeffs = pair_coeffs(scene, types, atoms);  // refuses what the law cannot map before anything is written
  const Domain box = deck_box(domain, atoms);

  LammpsDeck deck;
  deck.approximations = walls.approximations;
  for (const std::string& d : law_differences(scene)) deck.approximations.push_back(d);
  if (scene.integration.scheme == VelocityScheme::semi_implicit) {
    deck.approximations.push_back(
        "the velocity at the step: LAMMPS's granular styles take the half-step velocity v(t - dt/2) for the dashpots "
        "and the Coulomb trial force (debrisbox's \"lagged\" scheme), this scene the semi-implicit one, so what the "
        "dashpots shape differs at first order in dt (the restitution of e = 0.5 by 0.8 % at dt/dt_c = 0.053); "
        "set integration.scheme to \"lagged\" to compare like with like");
  }
  if (box.min.x != domain.min.x || box.min.y != domain.min.y || box.max.x != domain.max.x || box.max.y != domain.max.y) {
    deck.approximations.push_back("the box is the domain grown to hold the wall disks: a disk is removed at the box's "
                                  "edge, past the domain's");
  }
  const double span = scene.time.end - options.time_origin;
  deck.steps = static_cast<double>(std::llround(span / scene.time.dt));
  for (int t = 1; t <= types.count(); ++t) {
    if (t >= types.fixed(0)) deck.fixed_types.push_back(t);
  }

  spec.title = std::string("debrisbox ") + kVersion + " export of scene " + scene.name + " (" + scene.file + ")";
  spec.comments = deck_comments(deck.approximations);
  spec.density = scene.density;
  spec.dt = scene.time.dt;
  spec.steps = static_cast<long long>(deck.steps);
  spec.output_steps = std::max<long long>(1, std::llround(scene.time.output_interval / scene.time.dt));
  spec.time_origin = options.time_origin;
  spec.skin = 0.5 * min_mobile_radius(start);
  spec.gravity = scene.gravity;
  spec.frozen_types = deck.fixed_types;
  add_plane_fixes(scene, types, walls.planes, spec);

  std::error_code ec;
  fs::create_directories(dir, ec);
  deck.input = dir / "in.debrisbox";
  deck.data = dir / "data.debrisbox";
  write_file_atomically(deck.data, lammps_data_text(atoms, types.count(), box, scene.density, "# " + spec.title));
  write_file_atomically(deck.input, lammps_input_text(spec));
  return deck;
}

}  // namespace debrisbox
