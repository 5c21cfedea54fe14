#include "app/verify/verify_study.h"

#include <algorithm>
#include <cmath>
#include <functional>

#include "app/verify/verify_stats.h"

namespace debrisbox {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Every quantity any finished run has, the reference's order first.
std::vector<std::string> quantity_names(const SceneRuns& runs) {
  std::vector<std::string> names;
  const auto take = [&](const std::vector<RunRecord>& records) {
    for (const RunRecord& r : records) {
      if (!r.done()) continue;
      for (const auto& [name, value] : r.measures.quantities) {
        if (std::find(names.begin(), names.end(), name) == names.end()) names.push_back(name);
      }
    }
  };
  take(runs.seeds);
  take(runs.perturbations);
  take(runs.variants);
  return names;
}

double value_of(const RunRecord& r, const std::string& name) {
  return r.done() ? quantity_value(r.measures.quantities, name) : kNaN;
}

std::vector<double> values_of(const std::vector<RunRecord>& records, const std::string& name) {
  std::vector<double> v;
  for (const RunRecord& r : records) v.push_back(value_of(r, name));
  return v;
}

QuantityStats quantity_stats(const std::string& name, const SceneRuns& runs) {
  QuantityStats q;
  q.name = name;
  const std::vector<double> seeds = values_of(runs.seeds, name);
  q.reference = seeds.empty() ? kNaN : seeds.front();
  q.seed_mean = finite_mean(seeds);
  q.seed_spread = sample_spread(seeds);
  q.seed_runs = finite_count(seeds);
  std::vector<double> perturbed = values_of(runs.perturbations, name);
  std::vector<double> chaos;
  for (const double p : perturbed) chaos.push_back(normalised_error(p, q.reference, q.seed_spread));
  q.chaos_error = chaos.empty() ? kNaN : largest(chaos).value;
  perturbed.push_back(q.reference);
  q.perturbation_spread = sample_spread(perturbed);
  q.perturbation_runs = finite_count(perturbed);
  for (const RunRecord& r : runs.variants) {
    const double v = value_of(r, name);
    q.values.push_back(v);
    q.seed_errors.push_back(normalised_error(v, q.reference, q.seed_spread));
    q.perturbation_errors.push_back(normalised_error(v, q.reference, q.perturbation_spread));
  }
  return q;
}

// A run's errors against the reference in both spreads and its chaos excesses, per quantity.
struct RunErrors {
  std::vector<double> seed, perturbation, excess;
};

RunErrors run_errors(const RunRecord& r, const std::vector<QuantityStats>& qs) {
  RunErrors e;
  for (const QuantityStats& q : qs) {
    const double v = value_of(r, q.name);
    e.seed.push_back(normalised_error(v, q.reference, q.seed_spread));
    e.perturbation.push_back(normalised_error(v, q.reference, q.perturbation_spread));
    e.excess.push_back(chaos_excess(v, q.reference, q.seed_spread, q.perturbation_spread));
  }
  return e;
}

VariantVerdict verdict_of(const RunRecord& r, const std::vector<QuantityStats>& qs, double chaos_bound) {
  VariantVerdict v;
  v.status = r.status;
  v.message = r.message;
  v.cpu_s = r.measures.cpu_s;
  v.energy_residual = r.measures.energy_residual;
  v.max_overlap_ratio = r.measures.max_overlap_ratio;
  if (!r.done()) return v;
  const RunErrors e = run_errors(r, qs);
  const Largest s = largest(e.seed), p = largest(e.perturbation);
  v.largest_seed_error = s.value;
  v.largest_perturbation_error = p.value;
  if (s.index < qs.size() && s.value != 0.0) v.largest_seed_quantity = qs[s.index].name;
  if (p.index < qs.size() && p.value != 0.0) v.largest_perturbation_quantity = qs[p.index].name;
  v.chaos_excess = e.excess.empty() ? 0.0 : largest(e.excess).value;
  v.within = within(e.excess, chaos_bound);
  v.strictly_within = strictly_within(e.seed);
  return v;
}

double chaos_bound_of(const SceneRuns& runs, const std::vector<QuantityStats>& qs) {
  std::vector<double> excess;
  for (const RunRecord& r : runs.perturbations) {
    if (!r.done()) continue;
    const RunErrors e = run_errors(r, qs);
    excess.push_back(e.excess.empty() ? 0.0 : largest(e.excess).value);
  }
  return excess.empty() ? kNaN : largest(excess).value;
}

double median_of(const std::vector<VariantVerdict>& vs, const std::function<double(const VariantVerdict&)>& f) {
  std::vector<double> v;
  for (const VariantVerdict& x : vs) v.push_back(f(x));
  return finite_median(v);
}

// What chaos alone does: each number the median over the perturbed runs.
VariantVerdict perturbation_median(const SceneStudy& s, const SceneRuns& runs) {
  std::vector<VariantVerdict> vs;
  for (const RunRecord& r : runs.perturbations) {
    if (r.done()) vs.push_back(verdict_of(r, s.quantities, s.chaos_bound));
  }
  VariantVerdict m;
  m.name = "perturbation_median";
  m.dt = s.dt;
  m.message = "median over the " + std::to_string(vs.size()) + " perturbed runs of the reference (chaos alone)";
  m.cpu_s = median_of(vs, [](const VariantVerdict& v) { return v.cpu_s; });
  m.speedup = s.reference_cpu_s / m.cpu_s;
  m.largest_seed_error = median_of(vs, [](const VariantVerdict& v) { return v.largest_seed_error; });
  m.largest_perturbation_error = median_of(vs, [](const VariantVerdict& v) { return v.largest_perturbation_error; });
  m.chaos_excess = median_of(vs, [](const VariantVerdict& v) { return v.chaos_excess; });
  m.energy_residual = median_of(vs, [](const VariantVerdict& v) { return v.energy_residual; });
  m.max_overlap_ratio = median_of(vs, [](const VariantVerdict& v) { return v.max_overlap_ratio; });
  return m;
}

double reference_cpu(const SceneRuns& runs) {
  std::vector<double> walls;
  for (const auto* group : {&runs.seeds, &runs.perturbations}) {
    for (const RunRecord& r : *group) walls.push_back(r.done() ? r.measures.cpu_s : kNaN);
  }
  return finite_median(walls);
}

bool no_effect(const SceneRuns& runs) {
  if (runs.seeds.empty() || !runs.seeds.front().done()) return false;
  bool any = false;
  for (const RunRecord& r : runs.perturbations) {
    if (!r.done()) continue;
    any = true;
    if (r.measures.quantities != runs.seeds.front().measures.quantities) return false;
  }
  return any;
}

}  // namespace

SceneAdvice advise(const std::vector<VariantVerdict>& verdicts, double reference_dt) {
  SceneAdvice a;
  a.dt = a.kn_dt = reference_dt;
  std::vector<const VariantVerdict*> dts, kns;
  for (const VariantVerdict& v : verdicts) {
    if (v.other_scheme) continue;
    if (v.kn_factor == 1.0 && v.dt_factor > 1.0) dts.push_back(&v);
    if (v.kn_factor < 1.0) kns.push_back(&v);
  }
  std::sort(dts.begin(), dts.end(), [](auto* x, auto* y) { return x->dt_factor < y->dt_factor; });
  std::sort(kns.begin(), kns.end(), [](auto* x, auto* y) { return x->kn_factor > y->kn_factor; });
  for (const VariantVerdict* v : dts) {
    if (!v->within) break;
    a.dt_factor = v->dt_factor, a.dt = v->dt, a.dt_speedup = v->speedup;
  }
  for (const VariantVerdict* v : dts) {
    if (!v->strictly_within) break;
    a.strict_dt_factor = v->dt_factor;
  }
  for (const VariantVerdict* v : kns) {
    if (!v->within) break;
    a.kn_factor = v->kn_factor, a.kn_dt = v->dt, a.kn_speedup = v->speedup;
  }
  for (const VariantVerdict* v : kns) {
    if (!v->strictly_within) break;
    a.strict_kn_factor = v->kn_factor;
  }
  return a;
}

SceneStudy study_scene(const SceneStudyPlan& plan, const SceneRuns& runs) {
  SceneStudy s;
  s.name = plan.name;
  s.file = plan.file;
  s.dt = plan.dt;
  s.allowed_dt = plan.allowed_dt;
  for (const RunRecord& r : runs.seeds) s.seeds += r.done();
  for (const RunRecord& r : runs.perturbations) s.perturbations += r.done();
  for (const std::string& name : quantity_names(runs)) s.quantities.push_back(quantity_stats(name, runs));
  s.chaos_bound = chaos_bound_of(runs, s.quantities);
  s.reference_cpu_s = reference_cpu(runs);
  s.perturbations_had_no_effect = no_effect(runs);

  VariantVerdict ref;
  if (!runs.seeds.empty()) ref = verdict_of(runs.seeds.front(), s.quantities, s.chaos_bound);
  ref.name = "reference";
  ref.dt = plan.dt;
  ref.cpu_s = s.reference_cpu_s;
  ref.speedup = 1.0;
  if (ref.message.empty()) ref.message = "CPU time: the median of the runs at the reference settings";
  s.verdicts.push_back(ref);
  for (std::size_t k = 0; k < plan.variants.size() && k < runs.variants.size(); ++k) {
    VariantVerdict v = verdict_of(runs.variants[k], s.quantities, s.chaos_bound);
    v.name = plan.variants[k].name;
    v.dt = plan.variants[k].dt;
    v.dt_factor = plan.variants[k].dt_factor;
    v.kn_factor = plan.variants[k].kn_factor;
    v.other_scheme = plan.variants[k].other_scheme;
    v.speedup = s.reference_cpu_s / v.cpu_s;
    s.verdicts.push_back(v);
  }
  s.verdicts.push_back(perturbation_median(s, runs));
  s.advice = advise(s.verdicts, plan.dt);
  return s;
}

}  // namespace debrisbox
