#include "app/export/export_lammps_command.h"

#include <filesystem>
#include <iostream>

#include "app/chain/scene_plan.h"
#include "app/exit_status.h"
#include "app/run/run_scene.h"
#include "common/format.h"
#include "common/scene_error.h"
#include "interop/lammps_export.h"

namespace debrisbox {

namespace fs = std::filesystem;

int export_lammps_command(const ExportLammpsOptions& options) {
  ScenePlan plan;
  try {
    plan = plan_scene(options.scene, options.overrides);
  } catch (const SceneError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitBadInput;
  }
  int status = kExitDone;
  std::optional<SceneStart> start = scene_start(plan, options.cache_dir, false, status);
  if (!start) return status;
  const fs::path dir = options.output.empty() ? fs::path("out") / plan.scene().name / "lammps" : fs::path(options.output);
  LammpsDeck deck;
  try {
    // The run's own domain: a chained scene's default is its root's, not its start state's.
    const LammpsExportOptions o{start->time_origin, scene_domain(plan.scene(), plan.root_state)};
    deck = export_lammps(plan.scene(), start->particles, dir, o);
  } catch (const SceneError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitBadInput;
  }
  std::cout << "wrote " << deck.input.string() << "\nwrote " << deck.data.string() << "\n";
  std::cout << "steps: " << format_double(deck.steps, "%.0f") << " of " << format_double(plan.scene().time.dt) << " s\n";
  std::string fixed;
  for (int t : deck.fixed_types) fixed += (fixed.empty() ? "" : ",") + std::to_string(t);
  std::cout << "fixed (frozen) atom types: " << fixed << "\n";
  if (deck.approximations.empty()) {
    std::cout << "approximations: none\n";
  } else {
    std::cout << "approximations:\n";
    for (const std::string& a : deck.approximations) std::cout << "  - " << a << "\n";
  }
  std::cout << "run it: cd " << dir.string() << " && lmp -in in.debrisbox\n"
            << "   or: cd " << dir.string() << " && mpirun -np N lmp -in in.debrisbox\n";
  return kExitDone;
}

}  // namespace debrisbox
