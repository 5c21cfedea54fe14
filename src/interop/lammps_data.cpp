#include "interop/lammps_data.h"

#include "common/format.h"

namespace debrisbox {

std::string lammps_data_text(const std::vector<LammpsAtom>& atoms, int types, const Domain& box, double density,
                             const std::string& title) {
  const auto g = [](double v) { return format_double(v, "%.17g"); };
  std::string s = title + "\n\n";
  s += std::to_string(atoms.size()) + " atoms\n" + std::to_string(types) + " atom types\n\n";
  s += g(box.min.x) + " " + g(box.max.x) + " xlo xhi\n";
  s += g(box.min.y) + " " + g(box.max.y) + " ylo yhi\n";
  s += "-0.5 0.5 zlo zhi\n\nAtoms # sphere\n\n";
  for (std::size_t k = 0; k < atoms.size(); ++k) {
    const LammpsAtom& a = atoms[k];
    s += std::to_string(k + 1) + " " + std::to_string(a.type) + " " + g(2.0 * a.radius) + " " + g(density) + " " +
         g(a.position.x) + " " + g(a.position.y) + " 0\n";
  }
  s += "\nVelocities\n\n";
  for (std::size_t k = 0; k < atoms.size(); ++k) {
    const LammpsAtom& a = atoms[k];
    s += std::to_string(k + 1) + " " + g(a.velocity.x) + " " + g(a.velocity.y) + " 0 0 0 " + g(a.omega) + "\n";
  }
  return s;
}

}  // namespace debrisbox
