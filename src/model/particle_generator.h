// Turns a LogNormalGenerator into explicit, non-overlapping disks.
#pragma once

#include <string>
#include <vector>

#include "scene/scene.h"

namespace debrisbox {

// Draws `g.count` log-normal radii (redrawn outside [min_radius, max_radius]) and places them,
// after `g.boulder_count` boulders, by random sequential addition inside g.region_min..region_max:
// no disk overlaps another generated disk, an `existing` disk or a wall segment.
//
// The output depends only on the inputs (std::mt19937_64 seeded with g.seed and hand-written
// uniform/normal transforms, so no implementation-defined std distributions), and is sorted
// bottom-up (by y, then x) so particle ids follow height. Every disk gets g.velocity, and g.material
// (boulders g.boulder_material).
//
// Throws SceneError (file `scene_file`, path under "/particles/generator") when the region is
// degenerate, a disk is larger than the region, the clip range rejects practically every draw,
// or the region is too full to place every disk.
std::vector<ParticleSpec> generate_particles(const LogNormalGenerator& g,
                                             const std::vector<ParticleSpec>& existing,
                                             const std::vector<Wall>& walls,
                                             const std::string& scene_file);

}  // namespace debrisbox
