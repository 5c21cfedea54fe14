// The `contact` block of a scene (docs/scene-format.md): the two default interaction classes, the materials
// the scene declares, and the laws of the pairs of materials that replace a default for the contacts they join.
// Used by load_scene.cpp.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "scene/json_reader.h"
#include "scene/scene.h"

namespace debrisbox {

// The most materials a scene may declare. The step looks a contact's law up in a table of (n + 1)^2 laws
// (sim/model_terms.h), which stays a few kilobytes of cache for the handful of materials a demo or a study
// needs; 64 is already a hundred times the paper's one material, and fits a MaterialRow.
inline constexpr std::size_t kMaxMaterials = 64;

// contact.materials of a scene's root JSON (after its overrides), read ahead of the particles and walls that
// name them, without writing the effective JSON (read_contact writes it). Empty when there is none (or no
// contact object: read_contact reports that).
std::vector<std::string> read_material_names(const nlohmann::json& root, const std::string& file);

// The optional `material` of a particle, a generator, its boulders or a wall: its row in `declared`, 0 when
// absent (nothing is written to the effective JSON then, so that scenes without materials keep their hash).
// A name `declared` does not hold is refused with the declared names and the nearest one suggested.
MaterialRow read_material(const JsonReader& o, const std::vector<std::string>& declared);

// contact: the default classes (particle_wall is required when s.walls is not empty), then s.materials
// again, now into the effective JSON, and contact.pairs.
void read_contact(const JsonReader& root, Scene& s);

}  // namespace debrisbox
