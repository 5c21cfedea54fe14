#include "app/chain/chain_materials.h"

#include <algorithm>
#include <string>
#include <string_view>

#include "common/scene_error.h"
#include "scene/json_reader.h"

namespace debrisbox {

namespace {

// Which rows of a table of `count` materials occur in `rows` (index 0, no material, included).
std::vector<bool> rows_seen(std::size_t count, const std::vector<MaterialRow>& rows) {
  std::vector<bool> seen(count + 1, false);
  for (MaterialRow r : rows) seen[r] = true;
  return seen;
}

}  // namespace

std::vector<MaterialRow> materials_in_scene(const Scene& root, const std::vector<MaterialRow>& root_rows,
                                            const Scene& scene) {
  std::vector<MaterialRow> row_in_scene(root.materials.size() + 1, 0);
  for (std::size_t k = 0; k < root.materials.size(); ++k) {
    const auto it = std::find(scene.materials.begin(), scene.materials.end(), root.materials[k]);
    if (it != scene.materials.end()) row_in_scene[k + 1] = static_cast<MaterialRow>(1 + (it - scene.materials.begin()));
  }
  std::vector<MaterialRow> out(root_rows.size());
  for (std::size_t i = 0; i < root_rows.size(); ++i) out[i] = row_in_scene[root_rows[i]];
  return out;
}

void check_materials_carried(const Scene& root, const std::vector<MaterialRow>& root_rows, const Scene& scene,
                             const std::vector<MaterialRow>& rows) {
  std::vector<bool> carried = rows_seen(scene.materials.size(), rows);
  for (const Wall& w : scene.walls) carried[w.material] = true;
  const std::vector<bool> in_root = rows_seen(root.materials.size(), root_rows);
  std::vector<std::string_view> root_names;
  for (std::size_t k = 0; k < root.materials.size(); ++k) {
    if (in_root[k + 1]) root_names.push_back(root.materials[k]);
  }
  for (std::size_t k = 0; k < scene.materials.size(); ++k) {
    if (carried[k + 1]) continue;
    const std::string& name = scene.materials[k];
    std::string found = json_quote(name) + ", which no particle" + (scene.start ? " (they come from " + root.file + ")" : "") +
                        " and no wall carries";
    if (auto s = JsonReader::suggest(name, root_names)) found += " (did you mean " + json_quote(*s) + "?)";
    throw SceneError(scene.file, "/contact/materials/" + std::to_string(k),
                     "a material that a particle or a wall carries (a pair naming a material that nothing carries "
                     "never acts)",
                     found);
  }
}

}  // namespace debrisbox
