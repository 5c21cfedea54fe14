// The materials of a chain's particles in each of its scenes (app/chain/chain_materials.h): matched by name, whatever
// order each scene declares them in; 0 where a scene does not declare the root's material; a declared material
// that nothing carries refused.
#include "app/chain/chain_materials.h"

#include <gtest/gtest.h>

#include "common/scene_error.h"

namespace debrisbox {
namespace {

Scene declaring(std::vector<std::string> materials) {
  Scene s;
  s.file = "s.json";
  s.materials = std::move(materials);
  return s;
}

TEST(ChainMaterials, AParticlesMaterialIsFoundByNameInEachScene) {
  const Scene root = declaring({"rubber", "rock", "ice"});
  const Scene later = declaring({"ice", "rubber"});
  const std::vector<MaterialRow> rows{0, 1, 2, 3, 1};  // none, rubber, rock, ice, rubber
  EXPECT_EQ(materials_in_scene(root, rows, root), rows);
  EXPECT_EQ(materials_in_scene(root, rows, later), (std::vector<MaterialRow>{0, 2, 0, 1, 2}));  // rock: undeclared
  EXPECT_EQ(materials_in_scene(root, rows, declaring({})), (std::vector<MaterialRow>(5, 0)));
}

TEST(ChainMaterials, ADeclaredMaterialThatNothingCarriesIsRefused) {
  const Scene root = declaring({"rubber", "rock"});
  const std::vector<MaterialRow> rows{1, 1};
  Scene later = declaring({"rubbr", "rock"});
  later.start = StartFrom{};
  Wall floor;
  floor.material = 2;  // rock
  later.walls.push_back(floor);
  try {
    check_materials_carried(root, rows, later, materials_in_scene(root, rows, later));
    FAIL() << "rubbr is carried by nothing";
  } catch (const SceneError& e) {
    EXPECT_EQ(e.json_path(), "/contact/materials/0");
    EXPECT_EQ(e.found(), R"("rubbr", which no particle (they come from s.json) and no wall carries (did you mean "rubber"?))");
  }
  later.materials[0] = "rubber";
  EXPECT_NO_THROW(check_materials_carried(root, rows, later, materials_in_scene(root, rows, later)));
}

}  // namespace
}  // namespace debrisbox
