// Everything a run needs to know before any work starts: the chain of scenes it depends on
// (start.from), their content hashes (cache keys), the root's initial particles and the step check.
// Building a plan validates the whole chain, so bad input is refused with exit status 2 up front.
#pragma once

#include <string>
#include <vector>

#include "model/particle_state.h"
#include "model/scene_domain.h"
#include "model/scene_particles.h"
#include "scene/load_scene.h"
#include "scene/scene.h"
#include "sim/model_terms.h"

namespace debrisbox {

struct ScenePlan {
  std::vector<Scene> chain;          // chain.front(): the root (no start); chain.back(): the scene asked for
  std::vector<std::string> hashes;   // per scene: chain_hashes(chain)
  ParticleState root_state;          // the root's initial particles
  // Per scene: each particle's material row in that scene's contact.materials (the root's materials, matched
  // by name: app/chain/chain_materials.h); what a run's particles carry, since checkpoints do not hold them.
  std::vector<std::vector<MaterialRow>> materials;
  std::vector<StepLimit> limits;     // per scene

  const Scene& scene() const { return chain.back(); }
  const std::string& hash() const { return hashes.back(); }
};

// The chain of `file`, root first: each scene loaded with the overrides that name it (app/chain/chain_overrides.h;
// the plain ones go to `file`). SceneError for any scene's error, a cycle, a start time beyond the
// prerequisite's end, or an override naming no scene (or two) of the chain.
std::vector<Scene> load_chain(const std::string& file, const std::vector<Override>& overrides);

// The names --set prefixes match (app/chain/chain_overrides.h, scene_file_name), the scene asked for first.
std::vector<std::string> chain_names(const std::vector<Scene>& chain);

// Per scene of a chain (root first): hex16 of the program version, its identity content and its prerequisite's
// hash. The cache key: changing any scene of the chain, by its file or by an override, changes it.
std::vector<std::string> chain_hashes(const std::vector<Scene>& chain);

// load_chain and chain_hashes, then builds the root's particles, gives each scene its particles' materials (refusing
// a declared material nothing carries) and checks every scene's time step. Throws SceneError.
ScenePlan plan_scene(const std::string& file, const std::vector<Override>& overrides);

}  // namespace debrisbox
