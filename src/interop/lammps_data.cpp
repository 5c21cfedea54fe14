#include "interop/lammps_data.h"

#include "common/format.h"

namespace debrisbox {

std::string lammps_data_text(const std::vector<LammpsAtom>& atoms, int types, const Domain& box, double density,
                             const std::string& title) {
  std::string s = title + "\n\n";
  s += std::to_string(atoms.size()) + " atoms\n" + std::to_string(types) + " atom types\n\n";
  s += format_exact(box.min.x) + " " + format_exact(box.max.x) + " xlo xhi\n";
  s += format_exact(box.min.y) + " " + format_exact(box.max.y) + " ylo yhi\n";
  s += "-0.5 0.5 zlo zhi\n\nAtoms # sphere\n\n";
  for (std::size_t k = 0; k < atoms.size(); ++k) {
    const LammpsAtom& a = atoms[k];
    s += std::to_string(k + 1) + " " + std::to_string(a.type) + " " + format_exact(2.0 * a.radius) + " " +
         format_exact(density) + " " + format_exact(a.position.x) + " " + format_exact(a.position.y) + " 0\n";
  }
  s += "\nVelocities\n\n";
  for (std::size_t k = 0; k < atoms.size(); ++k) {
    const LammpsAtom& a = atoms[k];
    s += std::to_string(k + 1) + " " + format_exact(a.velocity.x) + " " + format_exact(a.velocity.y) + " 0 0 0 " +
         format_exact(a.omega) + "\n";
  }
  return s;
}

}  // namespace debrisbox
