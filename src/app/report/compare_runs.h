// `debrisbox compare RUN_A RUN_B`: two finished runs side by side (e.g. the dry avalanche and the debris
// flow): mean velocity curves (Fig. 12), front position, scattering, velocity-field smoothness and the
// radius-by-rank regression lines (Fig. 31). Reads only the runs' output files.
#pragma once

#include <string>

namespace debrisbox {

int compare_command(const std::string& run_a, const std::string& run_b, double every);

}  // namespace debrisbox
