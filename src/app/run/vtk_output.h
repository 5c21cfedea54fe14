// `output.vtk`: the run as a ParaView time series. Every `interval` of simulated time it writes, into
// RUN_DIR/vtk/, the disks as points (disks_NNNNN.vtp), the wall elements as lines (walls_NNNNN.vtp; a single
// walls.vtp when no wall records forces, since nothing on it changes) and, with `contacts`, the contact network
// as lines between touching centres (contacts_NNNNN.vtp); then rewrites run.pvd, the collection that lists every
// file with its time (part 0 disks, 1 walls, 2 contacts), so that it is valid whenever it is read.
//
// Files are renamed into place as they are made and made durable together at each checkpoint and at the end,
// as frames are. The state saved in checkpoints is the times written so far: a resumed run numbers on from
// there (copying the earlier files from the checkpoint's own run folder when that is another one) and lists
// exactly the times of the uninterrupted run.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "io/vtk_polydata.h"
#include "observers/observer.h"
#include "render/radius_classes.h"
#include "scene/scene.h"
#include "sim/contact_network.h"
#include "sim/simulation.h"

namespace debrisbox {

// The three datasets of one output time, from the simulation as it stands (pure: no files).
VtkPolyData vtk_disks(const Simulation& sim, const RadiusClasses& classes, const std::vector<std::int32_t>& touching);
VtkPolyData vtk_walls(const Simulation& sim);
VtkPolyData vtk_contacts(const Simulation& sim, const ContactNetwork& network);

class VtkOutput : public Observer {
 public:
  // `resumed_from`: the folder of the run whose checkpoint this run continues (empty: a fresh run).
  VtkOutput(const Scene& scene, std::filesystem::path out_dir, RadiusClasses classes, std::string provenance,
            std::filesystem::path resumed_from = {});

  std::string name() const override { return "vtk"; }
  bool every_step() const override { return true; }
  void on_start(const Simulation& sim) override { write_time(sim); }
  void on_step(const Simulation& sim) override {
    if (sim.steps() % every_ == 0) write_time(sim);
  }
  void write_files(const Simulation& sim, Stage stage) override;
  void summarise(const Simulation& sim, nlohmann::json& summary, nlohmann::json& process) const override;
  void save(BinaryWriter& out) const override;
  void restore(BinaryReader& in) override;

  static std::string file_name(const char* part, std::size_t index);

 private:
  void write_time(const Simulation& sim);
  void write_vtp(const std::string& file, const VtkPolyData& data) const;
  void write_collection() const;
  std::vector<PvdEntry> collection() const;
  std::string walls_file(std::size_t index) const;
  void copy_earlier_files() const;
  void remove_stale_files() const;

  std::filesystem::path dir_, resumed_from_;
  std::string provenance_, walls_comment_;
  RadiusClasses classes_;
  std::int64_t every_ = 1;
  bool contacts_ = false;
  bool walls_ = false;        // the scene has walls
  bool wall_forces_ = false;  // some wall records forces: a walls file per time
  // State (saved in checkpoints): the simulated time of every output so far, in order.
  std::vector<double> times_;
};

}  // namespace debrisbox
