#include "app/verify/verify_plan.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <nlohmann/json.hpp>

#include "app/chain/scene_plan.h"
#include "common/format.h"

namespace debrisbox {

namespace {

constexpr double kQuickKnFactors[] = {0.3};
constexpr double kFullKnFactors[] = {0.3, 0.1};

// Below the largest allowed step by a hair, so that the value written as text and read back by the run is
// never above it.
constexpr double kCapMargin = 1.0 - 1e-9;
// The largest Δt factor tried when the scene sets no limit (no contact that could go unstable, or
// /time/allow_unstable_dt).
constexpr double kMaxDtFactor = 16.0;

std::string factor_name(const char* what, double factor) {
  return std::string(what) + "_x" + format_double(factor, "%.3g");
}

VariantSpec dt_variant(const Scene& s, double factor, double allowed_dt) {
  VariantSpec v;
  v.name = factor_name("dt", factor);
  v.dt_factor = factor;
  v.dt = std::min(s.time.dt * factor, allowed_dt * kCapMargin);
  v.sets = {"/time/dt=" + exact_number(v.dt)};
  return v;
}

VariantSpec kn_variant(const Scene& s, double factor) {
  VariantSpec v;
  v.name = factor_name("kn", factor);
  v.kn_factor = factor;
  v.dt = s.time.dt / std::sqrt(factor);
  v.dt_factor = v.dt / s.time.dt;
  v.sets = {"/contact/particle_particle=" + scaled_class_json(s.particle_particle, factor),
            "/contact/particle_wall=" + scaled_class_json(s.particle_wall, factor), "/time/dt=" + exact_number(v.dt)};
  if (!s.pairs.empty()) v.sets.push_back("/contact/pairs=" + scaled_pairs_json(s, factor));
  return v;
}

// The scene under the other velocity scheme at Δt x factor: "lagged", "lagged_dt_x0.5" (or "semi_implicit...").
VariantSpec scheme_variant(const Scene& s, double factor) {
  const VelocityScheme other =
      s.integration.scheme == VelocityScheme::lagged ? VelocityScheme::semi_implicit : VelocityScheme::lagged;
  const std::string name = other == VelocityScheme::lagged ? "lagged" : "semi_implicit";
  VariantSpec v;
  v.name = factor == 1.0 ? name : factor_name((name + "_dt").c_str(), factor);
  v.dt_factor = factor;
  v.dt = s.time.dt * factor;
  v.other_scheme = true;
  v.sets = {"/integration/scheme=\"" + name + "\""};
  if (factor != 1.0) v.sets.push_back("/time/dt=" + exact_number(v.dt));
  return v;
}

}  // namespace

std::string exact_number(double v) {
  for (const char* format : {"%.15g", "%.16g"}) {
    const std::string text = format_double(v, format);
    if (std::strtod(text.c_str(), nullptr) == v) return text;
  }
  return format_double(v, "%.17g");
}

std::vector<double> dt_factors(double cap, bool quick) {
  std::vector<double> out{0.5};
  cap = std::min(cap, kMaxDtFactor);
  if (!(cap > 1.0)) return out;
  if (quick) {
    out.push_back(std::min(2.0, cap));
    return out;
  }
  double last = 1.0;
  for (double f = 2.0; f <= cap; f *= 2.0) {
    out.push_back(f);
    last = f;
  }
  if (cap > 1.1 * last) out.push_back(cap);
  return out;
}

namespace {

nlohmann::json scaled_class(const InteractionClass& c, double kn_factor) {
  nlohmann::json j;
  j["kn"] = c.kn * kn_factor;
  j["ks"] = c.ks * kn_factor;
  j["mu"] = c.mu;
  if (c.rolling_resistance > 0.0) j["rolling_resistance"] = c.rolling_resistance;  // a torque per fn: unscaled
  if (c.damping == InteractionClass::Damping::coefficients) {
    j["eta_n"] = c.eta_n * std::sqrt(kn_factor);
    j["eta_s"] = c.eta_s * std::sqrt(kn_factor);
  } else {
    j["restitution"] = c.restitution;
  }
  return j;
}

}  // namespace

std::string scaled_class_json(const InteractionClass& c, double kn_factor) { return scaled_class(c, kn_factor).dump(); }

std::string scaled_pairs_json(const Scene& s, double kn_factor) {
  nlohmann::json pairs = nlohmann::json::array();
  for (const MaterialPair& p : s.pairs) {
    nlohmann::json j = scaled_class(p.law, kn_factor);
    j["materials"] = {s.materials[p.a - 1], s.materials[p.b - 1]};
    pairs.push_back(std::move(j));
  }
  return pairs.dump();
}

std::vector<VariantSpec> study_variants(const Scene& scene, double allowed_dt, bool quick) {
  std::vector<VariantSpec> out;
  for (const double f : dt_factors(allowed_dt / scene.time.dt, quick)) out.push_back(dt_variant(scene, f, allowed_dt));
  if (quick) {
    for (const double f : kQuickKnFactors) out.push_back(kn_variant(scene, f));
  } else {
    for (const double f : kFullKnFactors) out.push_back(kn_variant(scene, f));
  }
  out.push_back(scheme_variant(scene, 1.0));
  if (!quick) {
    out.push_back(scheme_variant(scene, 0.5));
    if (scene.time.dt * 2.0 <= allowed_dt) out.push_back(scheme_variant(scene, 2.0));
  }
  return out;
}

SceneStudyPlan plan_scene_study(const std::string& file, bool quick) {
  const ScenePlan plan = plan_scene(file, {});
  SceneStudyPlan p;
  p.file = file;
  p.name = plan.scene().name;
  p.dt = plan.scene().time.dt;
  p.allowed_dt = plan.limits.back().allowed();
  p.variants = study_variants(plan.scene(), p.allowed_dt, quick);
  return p;
}

}  // namespace debrisbox
