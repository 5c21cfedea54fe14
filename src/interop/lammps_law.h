// debrisbox's contact law (model/contact_law.h) as the coefficients of LAMMPS's `pair granular` (and of
// `fix wall/gran/region ... granular`), 29 Sep 2021:
//
//   hooke kn D  tangential linear_history kt xgammat mu  damping MODEL  limit_damping
//
// LAMMPS's normal force is kn d - damp vn with damp = D (damping velocity) or D sqrt(m_eff kn) (damping tsuji,
// where D is first turned from the restitution written into the Tsuji polynomial alpha(e)); limit_damping
// clips a negative total to 0: debrisbox's Fn = max(kn d - eta_n vn, 0). Its tangential dashpot is
// xgammat damp, its Coulomb cap mu |Fn| on spring plus dashpot, as debrisbox's.
// - dashpots given (eta_n, eta_s): damping velocity, D = eta_n, xgammat = eta_s / eta_n.
// - a restitution e: debrisbox's eta = 2 zeta(e) sqrt(m_eff k) for both springs, with LAMMPS's m_eff (the
//   mobile disk's mass against a frozen one, as debrisbox's fixed disks and walls): damping tsuji with the e'
//   whose alpha(e') = 2 zeta(e), and xgammat = sqrt(ks / kn). Exact up to the inversion's round-off.
// Refused (SceneError at the class's JSON path): rolling resistance (LAMMPS's `rolling sds` is a spring-
// dashpot-slider, not debrisbox's constant torque), a tangential dashpot without a normal one (xgammat is
// relative to it), and a restitution in (0.9995, 1), whose 2 zeta is below alpha(1) = 3e-4. A restitution below
// about 0.08 (2 zeta above alpha(0) = 1.2728) maps to an e' < 0: LAMMPS evaluates the polynomial there too (it
// checks no range), and it decreases strictly on [-1, 1], so the dashpot is still exact; the deck says so.
#pragma once

#include <string>

#include "scene/scene.h"

namespace debrisbox {

struct LammpsLaw {
  double kn = 0.0, kt = 0.0, mu = 0.0;
  bool tsuji = false;       // damping tsuji (from a restitution), else damping velocity
  double damping = 0.0;     // D: eta_n (velocity), or the restitution e' LAMMPS turns into alpha (tsuji)
  double xgammat = 0.0;     // tangential damping / normal damping
  bool history = true;      // linear_history; linear_nohistory when ks = 0 (no spring: the dashpot alone)
};

// Tsuji's polynomial as LAMMPS 2021 evaluates it (pair_granular.cpp, `damping tsuji`).
double tsuji_alpha(double e);
// The e' in [-1, 1] with tsuji_alpha(e') = alpha (bisection; alpha decreases from 89.3 at -1 to 3e-4 at 1).
double tsuji_restitution_for_alpha(double alpha);

// The class at `json_path` (e.g. "/contact/particle_particle", "/contact/pairs/2") of `scene_file`.
LammpsLaw lammps_law(const InteractionClass& c, const std::string& scene_file, const std::string& json_path);

// "hooke ... limit_damping": the coefficient words of pair_coeff and of fix wall/gran/region's granular style.
std::string lammps_law_words(const LammpsLaw& law);

}  // namespace debrisbox
