#include "interop/lammps_law.h"

#include <cmath>

#include "common/format.h"
#include "common/scene_error.h"
#include "model/contact_law.h"

namespace debrisbox {

double tsuji_alpha(double e) {
  return 1.2728 - 4.2783 * e + 11.087 * std::pow(e, 2) - 22.348 * std::pow(e, 3) + 27.467 * std::pow(e, 4) -
         18.022 * std::pow(e, 5) + 4.8218 * std::pow(e, 6);
}

double tsuji_restitution_for_alpha(double alpha) {
  // alpha decreases strictly on [-1, 1] (89.3 to 3e-4), and LAMMPS takes any number in its slot: the 2 zeta of a
  // restitution below 0.08 (above alpha(0) = 1.2728) is reached by an e' < 0, a parameter of the polynomial.
  double lo = -1.0, hi = 1.0;  // alpha(lo) >= alpha >= alpha(hi)
  for (int k = 0; k < 200 && hi - lo > 0.0; ++k) {
    const double mid = 0.5 * (lo + hi);
    if (mid == lo || mid == hi) break;
    (tsuji_alpha(mid) > alpha ? lo : hi) = mid;
  }
  return std::abs(tsuji_alpha(lo) - alpha) < std::abs(tsuji_alpha(hi) - alpha) ? lo : hi;
}

LammpsLaw lammps_law(const InteractionClass& c, const std::string& scene_file, const std::string& json_path) {
  if (c.rolling_resistance > 0.0) {
    throw SceneError(scene_file, json_path + "/rolling_resistance",
                     "no rolling resistance in a scene exported to LAMMPS (its `rolling sds` is a spring-dashpot-"
                     "slider, not debrisbox's constant torque mu_r R Fn): remove the key",
                     format_double(c.rolling_resistance));
  }
  LammpsLaw l;
  l.kn = c.kn;
  l.kt = c.ks;
  l.mu = c.mu;
  l.history = c.ks > 0.0;
  if (c.damping == InteractionClass::Damping::restitution) {
    const double two_zeta = 2.0 * damping_ratio_from_restitution(c.restitution);
    if (two_zeta == 0.0) return l;  // e = 1: no dashpot, damping velocity 0
    if (two_zeta < tsuji_alpha(1.0)) {
      throw SceneError(scene_file, json_path + "/restitution",
                       "a restitution below 0.9995 or exactly 1 for LAMMPS (damping tsuji's alpha is 3e-4 at e = 1), "
                       "or explicit dashpots eta_n and eta_s",
                       format_double(c.restitution));
    }
    l.tsuji = true;
    l.damping = tsuji_restitution_for_alpha(two_zeta);
    l.xgammat = c.kn > 0.0 ? std::sqrt(c.ks / c.kn) : 0.0;
    return l;
  }
  if (c.eta_n == 0.0 && c.eta_s > 0.0) {
    throw SceneError(scene_file, json_path + "/eta_s",
                     "no tangential dashpot without a normal one for LAMMPS (its tangential damping is xgammat times "
                     "the normal one): give eta_n > 0 or set eta_s to 0",
                     format_double(c.eta_s) + " with eta_n 0");
  }
  l.damping = c.eta_n;
  l.xgammat = c.eta_n > 0.0 ? c.eta_s / c.eta_n : 0.0;
  return l;
}

std::string lammps_law_words(const LammpsLaw& l) {
  std::string s = "hooke " + format_exact(l.kn) + " " + format_exact(l.damping);
  s += l.history ? " tangential linear_history " + format_exact(l.kt) + " " : " tangential linear_nohistory ";
  s += format_exact(l.xgammat) + " " + format_exact(l.mu);
  s += l.tsuji ? " damping tsuji" : " damping velocity";
  return s + " limit_damping";
}

}  // namespace debrisbox
