// `output.vtk` (src/app/run/vtk_output.h): the three datasets of an output time from a small simulation (the disks
// in the domain with their arrays, the wall elements with their loads, the contact network as lines), and the
// observer in a run: a file per part and time, one walls.vtp when no wall records, run.pvd listing them all, and a
// resumed run taking the earlier files along from the checkpoint's folder.
#include "app/run/vtk_output.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <stdexcept>
#include <string>

#include "app/run/frame_output.h"
#include "model/scene_particles.h"
#include "scene/load_scene.h"
#include "sim/contact_network.h"
#include "unit/support/expect.h"
#include "unit/support/temp_dir.h"

namespace debrisbox {
namespace {

namespace fs = std::filesystem;
using test_support::read_text;
using test_support::TempDir;

Scene scene(const std::string& record, const std::string& vtk = R"({"interval": 0.01, "contacts": true})") {
  return load_scene_text(R"({
    "particles": {"list": [{"position": [0, 0.0995], "radius": 0.1, "velocity": [0.5, 0]},
                           {"position": [1, 0.2995], "radius": 0.3}, {"position": [5, 0.3], "radius": 0.1}]},
    "geometry": {"walls": [{"name": "floor", "points": [[-3, 0], [3, 0]], "element_length": 3)" + record + R"(}]},
    "contact": {"particle_particle": {"kn": 1e6, "ks": 5e5, "mu": 0.5, "restitution": 0.5},
                "particle_wall": {"kn": 1e6, "ks": 5e5, "mu": 0.5, "restitution": 0.5}},
    "output": {"vtk": )" + vtk + R"(},
    "time": {"dt": 1e-4, "end": 1}})",
                         "vtk.json");
}

const VtkArray& array(const std::vector<VtkArray>& arrays, const std::string& name) {
  for (const VtkArray& a : arrays) {
    if (a.name == name) return a;
  }
  throw std::runtime_error("no array " + name);
}

TEST(VtkOutput, TheDisksAreThoseInTheDomainWithTheirArrays) {
  const Scene s = scene("");
  const auto sim = make_simulation(s, initial_state(s));
  sim->remove_outside({-3, -3}, {3, 3});  // the third disk leaves
  const VtkPolyData d = vtk_disks(*sim, scene_radius_classes(s, 0.0), {4, 0, 0});
  EXPECT_EQ(d.x, (std::vector<double>{0, 1}));
  EXPECT_EQ(d.y, (std::vector<double>{0.0995, 0.2995}));
  EXPECT_EQ(array(d.point_data, "id").values, (std::vector<double>{0, 1}));
  EXPECT_EQ(array(d.point_data, "radius").values, (std::vector<double>{0.1, 0.3}));
  EXPECT_EQ(array(d.point_data, "velocity").values, (std::vector<double>{0.5, 0, 0, 0, 0, 0}));
  EXPECT_EQ(array(d.point_data, "velocity").components, 3);
  EXPECT_EQ(array(d.point_data, "radius_class").values, (std::vector<double>{0, 0})) << "both below 0.5 m";
  EXPECT_EQ(array(d.point_data, "contacts").values, (std::vector<double>{4, 0})) << "as given";
  EXPECT_TRUE(array(d.point_data, "id").integer);
}

TEST(VtkOutput, TheWallElementsCarryTheLoadsOfRecordingWalls) {
  const Scene s = scene(R"(, "record_forces": true)");
  const auto sim = make_simulation(s, initial_state(s));
  sim->step();
  const VtkPolyData w = vtk_walls(*sim);
  EXPECT_EQ(w.x, (std::vector<double>{-3, 0, 0, 3}));
  ASSERT_EQ(w.lines.size(), 2u);
  EXPECT_EQ(w.lines[1], (std::array<std::int64_t, 2>{2, 3}));
  EXPECT_EQ(array(w.cell_data, "records_forces").values, (std::vector<double>{1, 1}));
  const std::vector<double>& normal = array(w.cell_data, "normal_force").values;
  // The disks press 0.5 mm into the floor: Kn x 0.5 mm = 500 N/m on each element, pushing (positive).
  EXPECT_NEAR(normal[0], 500.0, 30.0);
  EXPECT_NEAR(normal[1], 500.0, 30.0);
  EXPECT_EQ(array(w.cell_data, "force").values[1], sim->segment_force_y()[0]);
  const VtkPolyData quiet = vtk_walls(*make_simulation(scene(""), initial_state(scene(""))));
  EXPECT_EQ(array(quiet.cell_data, "normal_force").values, (std::vector<double>{0, 0})) << "not -0";
}

TEST(VtkOutput, TheContactNetworkIsLinesBetweenTouchingCentres) {
  const Scene s = scene("");
  const auto sim = make_simulation(s, initial_state(s));
  ContactNetwork n;
  n.touching = {1, 0, 1};
  n.links = {ContactLink{0, 2, 42.0}};
  const VtkPolyData c = vtk_contacts(*sim, n);
  EXPECT_EQ(c.x, (std::vector<double>{0, 5})) << "only the disks with a contact";
  ASSERT_EQ(c.lines.size(), 1u);
  EXPECT_EQ(c.lines[0], (std::array<std::int64_t, 2>{0, 1}));
  EXPECT_EQ(array(c.cell_data, "normal_force").values, (std::vector<double>{42.0}));
  EXPECT_EQ(array(c.cell_data, "j").values, (std::vector<double>{2}));
}

// The observer over `steps` steps from `sim`'s start.
void run(VtkOutput& vtk, Simulation& sim, int steps, bool fresh) {
  if (fresh) vtk.on_start(sim);
  for (int k = 0; k < steps; ++k) {
    sim.step();
    vtk.on_step(sim);
  }
}

TEST(VtkOutput, ARunWritesAFilePerPartAndTimeAndTheCollection) {
  const Scene s = scene("");
  const auto sim = make_simulation(s, initial_state(s));
  TempDir dir("vtk_output");
  VtkOutput vtk(s, dir.path(), scene_radius_classes(s, 0.0), "test run");
  run(vtk, *sim, 300, true);  // t = 0, 0.01, 0.02, 0.03
  vtk.write_files(*sim, Observer::Stage::end);
  for (int k = 0; k < 4; ++k) {
    EXPECT_TRUE(fs::exists(dir / "vtk" / VtkOutput::file_name("disks", k))) << k;
    EXPECT_TRUE(fs::exists(dir / "vtk" / VtkOutput::file_name("contacts", k))) << k;
  }
  EXPECT_EQ(VtkOutput::file_name("disks", 3), "disks_00003.vtp");
  EXPECT_FALSE(fs::exists(dir / "vtk" / "disks_00004.vtp"));
  EXPECT_TRUE(fs::exists(dir / "vtk" / "walls.vtp")) << "one file: nothing on the walls changes";
  EXPECT_FALSE(fs::exists(dir / "vtk" / "walls_00000.vtp"));
  const std::string pvd = read_text(dir / "vtk" / "run.pvd");
  std::size_t datasets = 0;
  for (std::size_t at = pvd.find("<DataSet"); at != std::string::npos; at = pvd.find("<DataSet", at + 1)) ++datasets;
  EXPECT_EQ(datasets, 12u) << "disks, walls and contacts at 4 times";
  EXPECT_CONTAINS(pvd, "test run");
  EXPECT_CONTAINS(read_text(dir / "vtk" / "walls.vtp"), "wall index: 0 = floor");
  nlohmann::json summary, process;
  vtk.summarise(*sim, summary, process);
  EXPECT_EQ(summary["vtk"], nlohmann::json::parse(R"({"collection": "vtk/run.pvd", "times": 4, "contacts": true})"));
}

TEST(VtkOutput, RecordingWallsGetAFilePerTime) {
  const Scene s = scene(R"(, "record_forces": true)", R"({"interval": 0.01})");
  const auto sim = make_simulation(s, initial_state(s));
  TempDir dir("vtk_output");
  VtkOutput vtk(s, dir.path(), scene_radius_classes(s, 0.0), "p");
  run(vtk, *sim, 100, true);
  vtk.write_files(*sim, Observer::Stage::end);
  EXPECT_TRUE(fs::exists(dir / "vtk" / "walls_00001.vtp"));
  EXPECT_FALSE(fs::exists(dir / "vtk" / "walls.vtp"));
  EXPECT_FALSE(fs::exists(dir / "vtk" / "contacts_00000.vtp")) << "contacts not asked for";
}

TEST(VtkOutput, AResumedRunTakesTheEarlierFilesAlongAndListsEveryTime) {
  const Scene s = scene("");
  TempDir first_dir("vtk_output_a"), second_dir("vtk_output_b");
  const auto sim = make_simulation(s, initial_state(s));
  BinaryWriter state;
  {
    VtkOutput first(s, first_dir.path(), scene_radius_classes(s, 0.0), "p");
    run(first, *sim, 100, true);
    first.save(state);
  }
  VtkOutput second(s, second_dir.path(), scene_radius_classes(s, 0.0), "p", first_dir.path());
  BinaryReader in(state.bytes(), "checkpoint");
  second.restore(in);
  run(second, *sim, 100, false);
  second.write_files(*sim, Observer::Stage::end);
  EXPECT_EQ(read_text(second_dir / "vtk" / "disks_00000.vtp"), read_text(first_dir / "vtk" / "disks_00000.vtp"));
  EXPECT_TRUE(fs::exists(second_dir / "vtk" / "disks_00002.vtp"));
  EXPECT_CONTAINS(read_text(second_dir / "vtk" / "run.pvd"), "disks_00002.vtp");
  BinaryWriter corrupt;
  corrupt.u64(1u << 20);
  BinaryReader bad(corrupt.bytes(), "checkpoint");
  EXPECT_THROW(second.restore(bad), std::runtime_error);
}

}  // namespace
}  // namespace debrisbox
