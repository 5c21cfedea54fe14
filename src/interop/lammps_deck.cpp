#include "interop/lammps_deck.h"

#include <cmath>

#include "common/format.h"

namespace debrisbox {

namespace {

std::string type_list(const std::vector<int>& types) {
  std::string s;
  for (int t : types) s += " " + std::to_string(t);
  return s;
}

void header(const LammpsDeckSpec& d, std::string& s) {
  s += "# " + d.title + "\n";
  for (const std::string& c : d.comments) s += "# " + c + "\n";
  s += "# Run from this folder: lmp -in in.debrisbox   (or mpirun -np N lmp -in in.debrisbox);\n";
  s += "# -var steps N runs N steps instead of the scene's " + std::to_string(d.steps) + ".\n\n";
}

void setup(const LammpsDeckSpec& d, std::string& s) {
  s += "units si\ndimension 2\natom_style sphere\nboundary f f p\n";
  // pair granular's contact histories need reverse communication with newton on, which comm_style tiled lacks
  s += "newton off\n";
  s += "comm_style tiled\ncomm_modify vel yes\n";
  s += "read_data " + d.data_file + "\n";
  s += "# debrisbox's masses: rho_s pi r^2 per metre of depth (read_data's are 4/3 pi r^3 rho)\n";
  s += "set group all density/disc " + format_exact(d.density) + "\n\n";
  s += "group frozen type" + type_list(d.frozen_types) + "\n";
  s += "group mobile subtract all frozen\n";
  for (const auto& [name, types] : d.material_groups) s += "group " + name + " type" + type_list(types) + "\n";
  s += "\n";
}

void model(const LammpsDeckSpec& d, std::string& s) {
  s += "pair_style granular\n";
  for (const std::string& p : d.pair_coeffs) s += "pair_coeff " + p + "\n";
  s += "# two fixed disks never interact (debrisbox skips fixed-fixed pairs)\n";
  s += "neighbor " + format_exact(d.skin) +
       " bin\nneigh_modify delay 0 every 1 check yes exclude group frozen frozen\n\n";
  for (std::size_t k = 0; k < d.planes.size(); ++k) {
    const LammpsPlaneFix& p = d.planes[k];
    const std::string region = "wall" + std::to_string(k + 1);
    s += "# wall \"" + p.plane.wall + "\": one straight edge across the box, exactly this plane\n";
    s += "region " + region + " plane " + format_exact(p.plane.point.x) + " " + format_exact(p.plane.point.y) + " 0 " +
         format_exact(p.plane.normal.x) + " " + format_exact(p.plane.normal.y) + " 0 side in\n";
    s += "fix " + region + "_" + p.group + " " + p.group + " wall/gran/region granular " + p.law_words + " region " +
         region + "\n";
  }
  s += "# fixed disks: not integrated, zero velocity; frozen, so that a contact's m_eff is the mobile disk's mass\n";
  s += "fix freeze frozen freeze\n";
  s += "fix integrate mobile nve/sphere disc\n";
  const double gmag = std::hypot(d.gravity.x, d.gravity.y);
  if (gmag > 0.0) {
    s += "fix gravity mobile gravity " + format_exact(gmag) + " vector " + format_exact(d.gravity.x / gmag) + " " +
         format_exact(d.gravity.y / gmag) + " 0\n";
  }
  s += "fix plane all enforce2d\n";
  s += "fix balance all balance 1000 1.1 rcb\n\n";
}

void outputs(const LammpsDeckSpec& d, std::string& s) {
  s += "# series.lammps.txt: what debrisbox's series.csv has that LAMMPS computes, every output interval\n";
  s += "compute omega all property/atom omegaz\ncompute rad all property/atom radius\n";
  s += "variable ke_atom atom 0.5*mass*(vx*vx+vy*vy)+0.25*mass*c_rad*c_rad*c_omega*c_omega\n";
  s += "variable speed_atom atom sqrt(vx*vx+vy*vy)\n";
  s += "compute ke all reduce sum v_ke_atom\n";
  s += "compute speed mobile reduce ave v_speed_atom\ncompute vmax mobile reduce max v_speed_atom\n";
  s += "compute vmean mobile reduce ave vx vy\n";
  s += "variable time_s equal time+" + format_exact(d.time_origin) + "\n";
  s += "variable mobile_count equal count(mobile)\n";
  s += "fix series all ave/time 1 1 " + std::to_string(d.output_steps) +
       " v_time_s c_ke c_speed c_vmax c_vmean[1] c_vmean[2] v_mobile_count file series.lammps.txt\n";
  s += "thermo " + std::to_string(d.output_steps) + "\n";
  s += "thermo_style custom step v_time_s v_mobile_count c_ke c_speed\n";
  s += "# a disk through the box's edge is removed, as debrisbox removes one leaving its domain\n";
  s += "thermo_modify lost ignore norm no flush yes\n\n";
}

}  // namespace

std::string lammps_input_text(const LammpsDeckSpec& d) {
  std::string s;
  header(d, s);
  setup(d, s);
  model(d, s);
  outputs(d, s);
  s += "timestep " + format_exact(d.dt) + "\n";
  s += "variable steps index " + std::to_string(d.steps) + "\n";
  s += "run ${steps}\n\n";
  s += "# the final state, as debrisbox's particles.from_file reads it (format lammps_dump, fixed_types" +
       type_list(d.frozen_types) + ")\n";
  s += "write_dump all custom final.dump id type x y radius vx vy omegaz modify sort id format float %.17g\n";
  return s;
}

}  // namespace debrisbox
