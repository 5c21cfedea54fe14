// One scene's study of `debrisbox verify` made by hand, for the tests of what is made from it: one quantity, the
// run-out, with seeds 10, 12, 14 m (the reference 10 m; spread 2 m), the reference's perturbed copies 10.3 and 9.9 m,
// and variants Δt x2 (10.5 m, within), Δt x4 (11 m, not within), Kn x0.3 (9.8 m, within); CPU times 10 .. 14 s at
// the reference settings (median 12 s), 6, 3 and 4 s for the variants.
#pragma once

#include <cmath>

#include "app/verify/verify_study.h"

namespace debrisbox::verify_test {

inline RunRecord done(double runout, double cpu) {
  RunRecord r;
  r.status = 0;
  r.measures.quantities = {{"runout", runout}};
  r.measures.cpu_s = cpu;
  r.measures.energy_residual = 0.01;
  r.measures.max_overlap_ratio = 0.05;
  return r;
}

inline SceneStudyPlan study_plan() {
  SceneStudyPlan p;
  p.file = "scenes/flow.json";
  p.name = "flow";
  p.dt = 1e-3;
  p.allowed_dt = 4e-3;
  p.variants = {VariantSpec{"dt_x2", 2.0, 1.0, 2e-3, {}, false}, VariantSpec{"dt_x4", 4.0, 1.0, 4e-3, {}, false},
                VariantSpec{"kn_x0.3", 1.0, 0.3, 1e-3 / std::sqrt(0.3), {}, false}};
  return p;
}

inline SceneRuns study_runs() {
  SceneRuns r;
  r.seeds = {done(10, 10), done(12, 12), done(14, 14)};
  r.perturbations = {done(10.3, 11), done(9.9, 13)};
  r.variants = {done(10.5, 6), done(11, 3), done(9.8, 4)};
  return r;
}

inline SceneStudy flow_study() { return study_scene(study_plan(), study_runs()); }

}  // namespace debrisbox::verify_test
