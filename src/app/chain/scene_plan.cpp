#include "app/chain/scene_plan.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>

#include "app/chain/chain_materials.h"
#include "app/chain/chain_overrides.h"
#include "common/format.h"
#include "common/scene_error.h"
#include "io/content_hash.h"
#include "observers/lesson_measures.h"
#include "version.h"

namespace debrisbox {

namespace {

void check_step(const Scene& scene, const StepLimit& limit) {
  if (scene.time.allow_unstable_dt || !std::isfinite(limit.critical)) return;
  if (scene.time.dt > limit.allowed()) {
    throw SceneError(scene.file, "/time/dt",
                     "a step <= " + format_double(limit.safe_fraction, "%.4g") + " x the critical step = " + format_double(limit.allowed(), "%.4g") +
                         " s (critical 2*sqrt(m_min/K_max) = " + format_double(limit.critical, "%.4g") + " s for m_min = " +
                         format_double(limit.m_min, "%.4g") + " kg, K_max = " + format_double(limit.k_max, "%.4g") + " N/m, damping ratio " +
                         format_double(limit.zeta_max, "%.4g") + ")",
                     format_double(scene.time.dt, "%.4g") + " s, " + format_double(scene.time.dt / limit.critical, "%.4g") + " x critical");
  }
}

}  // namespace

std::vector<Scene> load_chain(const std::string& file, const std::vector<Override>& overrides) {
  std::vector<Scene> reversed;
  std::vector<std::string> names;
  const auto load = [&](const std::string& path, bool asked_for) {
    names.push_back(scene_file_name(path));
    return load_scene(path, overrides_for(overrides, names.back(), asked_for));
  };
  reversed.push_back(load(file, true));
  while (reversed.back().start) {
    const StartFrom& start = *reversed.back().start;
    for (const Scene& seen : reversed) {
      if (std::filesystem::weakly_canonical(seen.file) == std::filesystem::weakly_canonical(start.path)) {
        throw SceneError(reversed.back().file, "/start/from", "a chain of scenes without a cycle",
                         "\"" + start.from + "\", which is already in the chain");
      }
    }
    Scene prereq = load(start.path, false);
    if (!start.at_end && start.at > prereq.time.end) {
      throw SceneError(reversed.back().file, "/start/at",
                       "a time within " + start.from + "'s run (<= its /time/end = " + format_double(prereq.time.end, "%.4g") + " s)",
                       format_double(start.at, "%.4g") + " s");
    }
    reversed.push_back(std::move(prereq));
  }
  check_override_targets(overrides, names, file);
  return {reversed.rbegin(), reversed.rend()};
}

std::vector<std::string> chain_names(const std::vector<Scene>& chain) {
  std::vector<std::string> names;
  for (auto it = chain.rbegin(); it != chain.rend(); ++it) names.push_back(scene_file_name(it->file));
  return names;
}

std::vector<std::string> chain_hashes(const std::vector<Scene>& chain) {
  std::vector<std::string> hashes;
  std::string previous;
  for (const Scene& s : chain) {
    const std::string key = std::string(kVersion) + "\n" + s.identity_json + "\n" + previous;
    previous = hex16(fnv1a64(key));
    hashes.push_back(previous);
  }
  return hashes;
}

ScenePlan plan_scene(const std::string& file, const std::vector<Override>& overrides) {
  ScenePlan plan;
  plan.chain = load_chain(file, overrides);
  plan.hashes = chain_hashes(plan.chain);
  for (const Scene& s : plan.chain) check_lesson(s);
  plan.root_state = initial_state(plan.chain.front());
  for (const Scene& s : plan.chain) {
    plan.materials.push_back(materials_in_scene(plan.chain.front(), plan.root_state.material, s));
    check_materials_carried(plan.chain.front(), plan.root_state.material, s, plan.materials.back());
  }
  // Radii never change along the chain; masses follow each scene's own density.
  double r_min = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < plan.root_state.size(); ++i) {
    if (plan.root_state.mobile(i)) r_min = std::min(r_min, plan.root_state.radius[i]);
  }
  for (const Scene& s : plan.chain) {
    const double m_min = s.density * M_PI * r_min * r_min;
    plan.limits.push_back(step_limit(ModelTerms::from_scene(s), m_min));
    check_step(s, plan.limits.back());
  }
  return plan;
}

}  // namespace debrisbox
