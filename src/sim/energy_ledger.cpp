#include "sim/energy_ledger.h"

namespace debrisbox {

double EnergyLedger::residual_fraction(double kinetic, double elastic) const {
  const double done = work_done();
  return done > 0.0 ? residual(kinetic, elastic) / done : 0.0;
}

namespace {
// The terms in the order they are saved and written.
template <class Ledger, class F>
void each_term(Ledger& l, F&& f) {
  f("start_J_per_m", l.start);
  f("gravity_work_J_per_m", l.gravity_work);
  f("normal_damping_J_per_m", l.normal_damping);
  f("tangential_damping_J_per_m", l.tangential_damping);
  f("friction_J_per_m", l.friction);
  f("drag_J_per_m", l.drag);
  f("global_damping_J_per_m", l.global_damping);
  f("rolling_resistance_J_per_m", l.rolling_resistance);
  f("removed_J_per_m", l.removed);
}
}  // namespace

template <class Book, class F>
void each_sum(Book& b, F&& f) {
  for (auto* v : {&b.mx, &b.my, &b.mvx, &b.mvy}) f(*v);
}

void EnergyLedger::save(BinaryWriter& out) const {
  each_term(*this, [&](const char*, double v) { out.f64(v); });
  each_sum(book_at_start, [&](double v) { out.f64(v); });
  each_sum(book_removed, [&](double v) { out.f64(v); });
}

void EnergyLedger::restore(BinaryReader& in) {
  each_term(*this, [&](const char*, double& v) { v = in.f64(); });
  each_sum(book_at_start, [&](double& v) { v = in.f64(); });
  each_sum(book_removed, [&](double& v) { v = in.f64(); });
}

nlohmann::json energy_json(const EnergyLedger& ledger, double kinetic, double elastic) {
  nlohmann::json j;
  each_term(ledger, [&](const char* name, double v) { j[name] = v; });
  j["kinetic_J_per_m"] = kinetic;
  j["elastic_J_per_m"] = elastic;
  j["dissipated_J_per_m"] = ledger.dissipated();
  j["work_done_J_per_m"] = ledger.work_done();
  j["residual_J_per_m"] = ledger.residual(kinetic, elastic);
  j["residual_fraction"] = ledger.residual_fraction(kinetic, elastic);
  return j;
}

}  // namespace debrisbox
