// The materials of a chain's particles in each of its scenes. A particle keeps the material its root scene gave
// it (its list entry, the generator or the boulders) along the whole chain, as it keeps its radius; each scene
// names materials in its own contact.materials, so the two are matched by name. Checkpoints hold no materials:
// a resumed or continued run takes them from here (model/particle_state.h).
#pragma once

#include <vector>

#include "scene/scene.h"

namespace debrisbox {

// Each particle's row in `scene`'s materials, from its row in the root's (`root_rows`, rows of root.materials):
// the same name, or 0 where `scene` does not declare it (its contacts then take the default classes).
std::vector<MaterialRow> materials_in_scene(const Scene& root, const std::vector<MaterialRow>& root_rows,
                                            const Scene& scene);

// Refuses (SceneError at /contact/materials/k of `scene`) a declared material that neither a particle
// (`rows`: materials_in_scene) nor a wall of `scene` carries: no contact could ever take a law of a pair naming
// it. In a scene that continues another, such a name is most often the root's spelt another way, which is
// suggested (root.materials that particles carry).
void check_materials_carried(const Scene& root, const std::vector<MaterialRow>& root_rows, const Scene& scene,
                             const std::vector<MaterialRow>& rows);

}  // namespace debrisbox
